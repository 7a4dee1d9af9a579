// Files written whole or not at all (sim/files.hpp), and never over something that is not a file.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <auvnav/sim/files.hpp>

#include "error_of.hpp"

namespace auvnav::sim {
namespace {

namespace fs = std::filesystem;

// A folder of its own for each test: ctest runs them in parallel.
fs::path scratch(const std::string& test) {
  const fs::path dir = fs::temp_directory_path() / ("auvnav_test_files_" + test);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Files, AWriteReplacesTheFileAndLeavesNoTemporary) {
  const fs::path dir = scratch("replace");
  write_file_atomically(dir / "a.txt", "first");
  write_file_atomically(dir / "a.txt", "second");
  EXPECT_EQ(read(dir / "a.txt"), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

// `collect --out /dev/full` renamed its result over the device node.
// An input that is no regular file is refused before reading: a FIFO waited for ever, /dev/zero
// filled memory.
TEST(Files, AnInputThatIsNoRegularFileOrTooLargeIsRefused) {
  const fs::path dir = scratch("input");
  const fs::path file = dir / "mission.yaml";
  write_file_atomically(file, "name: x\n");
  EXPECT_NO_THROW(check_input_file(file, "a mission file"));
  const fs::path fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const fs::path& p : {fifo, fs::path("/dev/zero"), dir})
    EXPECT_NE(test_support::error_of([&] {
                check_input_file(p, "a mission file");
              }).find(p.string() + ": is not a regular file (expected a mission file"),
              std::string::npos)
        << p;
  EXPECT_NE(test_support::error_of([&] {
              check_input_file(dir / "none", "a mission file");
            }).find("none: no such file (expected a mission file)"),
            std::string::npos);
  EXPECT_NE(test_support::error_of([&] {
              check_input_file(file, "a mission file", 4);
            }).find("8 bytes, more than 4 for a mission file"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Files, AFolderOrADeviceIsNeverReplaced) {
  const fs::path dir = scratch("never");
  fs::create_directories(dir / "results");
  EXPECT_PRED_FORMAT2(testing::IsSubstring, (dir / "results").string() + ": is there and is not",
                      test_support::error_of([&] { write_file_atomically(dir / "results", "x"); }));
  EXPECT_TRUE(fs::is_directory(dir / "results"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  if (fs::is_character_file("/dev/full")) {
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "/dev/full: is there and is not a regular file",
                        test_support::error_of([] { check_replaceable("/dev/full"); }));
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
  EXPECT_NO_THROW(check_replaceable(dir / "new.txt"));  // nothing there yet
}

}  // namespace
}  // namespace auvnav::sim
