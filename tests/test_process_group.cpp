// The process group of a build without MPI (or a process no launcher started): a group of one
// that runs every part itself, keeps complete parts on resume and reports a failing part
// without stopping the others.
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "process_group.hpp"

namespace auvnav::apps {
namespace {

ProcessGroup& single() {
  static int argc = 1;
  static char name[] = "test";
  static char* args[] = {name, nullptr};
  static char** argv = args;
  static ProcessGroup group(argc, argv);
  return group;
}

TEST(ProcessGroup, WithoutALauncherIsOneProcess) {
  const ProcessGroup& g = single();
  EXPECT_EQ(g.rank(), 0);
  EXPECT_EQ(g.size(), 1);
  EXPECT_FALSE(g.uses_mpi());
  EXPECT_TRUE(g.all(true));
  EXPECT_FALSE(g.all(false));
  EXPECT_EQ(g.max(2.5), 2.5);
}

TEST(ProcessGroup, RunsEveryPartAndSkipsCompleteOnesOnResume) {
  std::vector<int> ran;
  const auto complete = [](int k) { return k % 2 == 0; };
  EXPECT_TRUE(run_parts(
      single(), 5, false, complete, [&](int k) { ran.push_back(k); }, "t", "here"));
  EXPECT_EQ(ran, (std::vector<int>{0, 1, 2, 3, 4}));
  ran.clear();
  EXPECT_TRUE(run_parts(
      single(), 5, true, complete, [&](int k) { ran.push_back(k); }, "t", "here"));
  EXPECT_EQ(ran, (std::vector<int>{1, 3}));
}

TEST(ProcessGroup, AFailingPartIsReportedAndTheOthersStillRun) {
  std::vector<int> ran;
  const bool ok = run_parts(
      single(), 4, false, [](int) { return false; },
      [&](int k) {
        if (k == 1) throw std::runtime_error("disk full");
        ran.push_back(k);
      },
      "t", "here");
  EXPECT_FALSE(ok);
  EXPECT_EQ(ran, (std::vector<int>{0, 2, 3}));
}

TEST(ProcessGroup, NamesPartsSoThatTheySortInOrder) {
  EXPECT_EQ(part_name(3, 12), "part-0003-of-0012");
}

}  // namespace
}  // namespace auvnav::apps
