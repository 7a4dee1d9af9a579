// Every scene of the paper in examples/missions, flown with its own controller (pid_apf): every
// target reached, no contact, as the baseline must manage before learners are compared with it.
#include <filesystem>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>

namespace auvnav::missions {
namespace {

std::vector<std::string> scene_files() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(AUVNAV_EXAMPLES_DIR "/missions")) {
    if (e.path().extension() == ".yaml") out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class PaperScene : public ::testing::TestWithParam<std::string> {};

TEST_P(PaperScene, PidApfReachesEveryTargetWithoutContact) {
  const Mission m = load_mission(AUVNAV_EXAMPLES_DIR "/missions/" + GetParam());
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  auto controller = registry.create(m.controller.name, m.controller.parameters);
  auto vehicle = std::make_shared<const sim::Remus100>();
  const maps::WorldMap world(m.world);
  check_mission_geometry(m, world, vehicle->parameters());
  const EpisodeResult r = run_episode(m, *controller, vehicle, world, {false});
  EXPECT_EQ(r.summary.status, EpisodeStatus::success) << r.summary.detail;
  EXPECT_EQ(r.summary.targets_reached, r.summary.target_count);
  EXPECT_GT(r.summary.min_clearance, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Examples, PaperScene, ::testing::ValuesIn(scene_files()),
                         [](const auto& param_info) {
                           std::string name =
                               param_info.param.substr(0, param_info.param.size() - 5);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace auvnav::missions
