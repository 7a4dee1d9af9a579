// The suite generator's world families (walls, pillars, boxes, harbours, their mix), suites of
// mission files, and ompl_los flying the families' example missions.
#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::missions {
namespace {

const std::string kSuites = AUVNAV_EXAMPLES_DIR "/suites/";
const std::string kMissions = AUVNAV_EXAMPLES_DIR "/missions/";

int count_of(const Mission& m, const char* kind) {
  return static_cast<int>(std::count_if(
      m.world.shapes.begin(), m.world.shapes.end(),
      [&](const maps::Shape& s) { return std::string(maps::shape_kind(s)) == kind; }));
}

bool same_shapes(const Mission& a, const Mission& b) {
  if (a.world.shapes.size() != b.world.shapes.size()) return false;
  for (std::size_t i = 0; i < a.world.shapes.size(); ++i) {
    const maps::Bounds x = maps::bounding_box(a.world.shapes[i]),
                       y = maps::bounding_box(b.world.shapes[i]);
    if (x.min != y.min || x.max != y.max) return false;
  }
  return true;
}

class ShippedFamily : public ::testing::TestWithParam<const char*> {};

// Task k is the same whenever it is drawn, its start and targets are clear of every structure,
// the targets lie inside the workspace, and the straight line to a target is blocked.
TEST_P(ShippedFamily, IsDeterministicClearAndBlocked) {
  const ScenarioFamily f = load_suite(kSuites + GetParam() + ".yaml");
  EXPECT_EQ(f.episodes, 100);
  int blocked = 0;
  for (int k = 0; k < 20; ++k) {
    const Mission m = generate_mission(f, k);
    EXPECT_TRUE(same_shapes(m, generate_mission(f, k))) << "task " << k;
    EXPECT_GT(m.world.shapes.size(), 0u);
    for (const maps::Shape& s : m.world.shapes) {
      EXPECT_GE(maps::signed_distance(s, m.start.position), 3.0) << "task " << k;
      for (const MissionTarget& t : m.targets)
        EXPECT_GE(maps::signed_distance(s, t.target.position), 2.0) << "task " << k;
    }
    for (const MissionTarget& t : m.targets)
      EXPECT_TRUE(m.world.bounds.contains(t.target.position)) << "task " << k;
    blocked += straight_line_blocked(m);
    EXPECT_NO_THROW(maps::WorldMap{m.world}) << "task " << k;
  }
  EXPECT_GE(blocked, 18) << GetParam() << ": the straight line must be blocked";
}

INSTANTIATE_TEST_SUITE_P(Suites, ShippedFamily,
                         ::testing::Values("walls100", "pillars100", "boxes100", "seabed100",
                                           "harbour100", "mixed100"));

TEST(WorldFamilies, WallsBlockEveryTaskAndLeaveAnOpening) {
  const ScenarioFamily f = load_suite(kSuites + "walls100.yaml");
  for (int k = 0; k < 100; ++k) {
    const Mission m = generate_mission(f, k);
    ASSERT_TRUE(straight_line_blocked(m)) << "task " << k;
    const int pieces = count_of(m, "box");
    EXPECT_TRUE(pieces == 2 || pieces == 4) << "task " << k << ": a door or a window";
  }
}

TEST(WorldFamilies, PillarsKeepTheirGapAndCount) {
  const ScenarioFamily f = load_suite(kSuites + "pillars100.yaml");
  const Mission m = generate_mission(f, 7);
  EXPECT_EQ(count_of(m, "cylinder"), 15);  // 14 piles and a pipe
  std::vector<maps::Cylinder> piles;
  for (const maps::Shape& s : m.world.shapes)
    if (const auto* c = std::get_if<maps::Cylinder>(&s); c && c->axis.z() > 0.99)
      piles.push_back(*c);
  ASSERT_EQ(piles.size(), 14u);
  for (std::size_t i = 0; i < piles.size(); ++i)
    for (std::size_t j = i + 1; j < piles.size(); ++j) {
      const double d = std::hypot(piles[i].center.x() - piles[j].center.x(),
                                  piles[i].center.y() - piles[j].center.y());
      EXPECT_GE(d - piles[i].radius - piles[j].radius, 4.0 - 1e-9);
    }
}

TEST(WorldFamilies, AddingAFamilyLeavesTheSpheresDrawsAlone) {
  const ScenarioFamily plain = load_suite(kSuites + "dynamic100.yaml");
  ScenarioFamily with_boxes = plain;
  with_boxes.families.boxes.count = 2;
  for (int k = 0; k < 5; ++k) {
    const Mission a = generate_mission(plain, k), b = generate_mission(with_boxes, k);
    EXPECT_EQ(a.targets[0].target.position, b.targets[0].target.position);
    EXPECT_EQ(a.start.heading, b.start.heading);
    EXPECT_EQ(count_of(b, "box"), 2);
  }
}

std::string suite_with(const std::string& generate) {
  return "suite: t\nepisodes: 3\ntemplate:\n  world: {bounds: {min: [-36, -36, -36], max: [36, "
         "36, 36]}}\ngenerate:\n  targets: {count: 1, min: [-30, -30, -5], max: [30, 30, 5], "
         "min_leg_length: 25}\n" +
         generate;
}

void expect_refused(const std::string& generate, const std::string& key,
                    const std::string& reason) {
  try {
    parse_suite(suite_with(generate), "bad.yaml");
    ADD_FAILURE() << "accepted: " << generate;
  } catch (const MissionError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find(key), std::string::npos) << all;
    EXPECT_NE(all.find(reason), std::string::npos) << all;
  }
}

TEST(WorldFamilies, ImpossibleSettingsAreRefusedByKey) {
  expect_refused("  walls: {count: 1, opening_width: [1, 1.5]}\n", "generate.walls.opening_width",
                 "2 <= low");
  expect_refused("  walls: {count: 1, opening_width: [6, 8], opening_offset: [2, 10]}\n",
                 "generate.walls.opening_offset", "straight line");
  expect_refused("  pillars: {count: 400, radius: [1, 2], min_gap: 4}\n", "generate.pillars.count",
                 "fit");
  expect_refused("  pillars: {count: 2.5}\n", "generate.pillars.count", "whole number");
  expect_refused("  walls: {count: 1, opening: arch}\n", "generate.walls.opening",
                 "door, window or either");
  expect_refused("  harbour: {piers: 1, hulls: 2}\n", "generate.harbour.hulls", "more hulls");
}

TEST(WorldFamilies, SettingsThatCannotBeMetNameTheTask) {
  // Four pillars pass the area check, but none can keep 61 m of water off the start in a 72 m
  // cube: generation names the key and the task.
  ScenarioFamily f = parse_suite(
      suite_with("  pillars: {count: 4, radius: [1, 1]}\n  static_spheres: {keep_clear: 60}\n"),
      "tight.yaml");
  try {
    for (int k = 0; k < 3; ++k)
      generate_mission(f, k);
    ADD_FAILURE() << "a pillar kept 61 m off the start in a 72 m cube";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("generate.pillars.count: task"), std::string::npos)
        << e.what();
  }
}

TEST(MissionsSuite, AFolderOfMissionFilesIsASuite) {
  const auto dir = std::filesystem::temp_directory_path() / "auvnav_missions_suite";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::filesystem::copy_file(kMissions + "window_wall.yaml", dir / "b.yaml");
  std::filesystem::copy_file(kMissions + "pillar_field.yaml", dir / "a.yaml");
  std::ofstream(dir / "notes.txt") << "not a mission\n";
  const ScenarioFamily f = suite_of_missions({dir.string()});
  ASSERT_EQ(f.episodes, 2);
  EXPECT_EQ(generate_mission(f, 0).name, "pillar-field");  // name order
  EXPECT_EQ(generate_mission(f, 1).name, "window-wall");
  EXPECT_EQ(f.name, "auvnav_missions_suite");
  std::ofstream(dir / "c.yaml") << "name: broken\ntargets: 3\n";
  try {
    suite_of_missions({dir.string()});
    ADD_FAILURE() << "a broken mission file was accepted";
  } catch (const MissionError& e) {
    EXPECT_NE(std::string(e.what()).find("c.yaml"), std::string::npos) << e.what();
  }
  EXPECT_THROW(suite_of_missions({(dir / "none").string()}), MissionError);
  std::filesystem::remove_all(dir);
}

// A wall 15 m ahead across the whole workspace, with a 7 m door 11-18 m to one side (east for
// side = 1, west for -1): pid_apf's gap seeking turns toward the door, whichever side it is on,
// and flies through it; without it the vehicle runs into the wall.
Mission door_mission(double side, int max_steps) {
  const auto y = [&](double v) { return std::to_string(side * v); };
  return parse_mission(
      "name: door\nseed: 5\nstart: {position: [0, 0, 0], heading_deg: 0, speed: 1.4}\n"
      "targets:\n  - {position: [30, 0, 0]}\nworld:\n  bounds: {min: [-36, -36, -36], max: "
      "[36, 36, 36]}\n  obstacles:\n    - box: {center: [15, " +
          y(-13) + ", 0], half_extents: [0.5, 24, 37]}\n    - box: {center: [15, " + y(27.5) +
          ", 0], half_extents: [0.5, 9.5, 37]}\nlimits: {max_steps: " + std::to_string(max_steps) +
          "}\n",
      "door.yaml");
}

EpisodeResult fly(const Mission& m, const std::string& spec) {
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  auto c = registry.create_from_spec(spec);
  const maps::WorldMap world(m.world);
  return run_episode(m, *c, std::make_shared<const sim::Remus100>(), world);
}

TEST(PidApfGapSeeking, TurnsTowardTheDoorAndFliesThroughIt) {
  for (const double side : {1.0, -1.0}) {
    const EpisodeResult start = fly(door_mission(side, 40), "pid_apf");
    EXPECT_GT(side * start.trajectory.back().state.yaw, 0.5) << "side " << side;
    EXPECT_EQ(fly(door_mission(side, 1200), "pid_apf").summary.status, EpisodeStatus::success);
    EXPECT_EQ(fly(door_mission(side, 1200), "pid_apf:gap_seek=false").summary.status,
              EpisodeStatus::collision);
  }
}

class ExampleMission : public ::testing::TestWithParam<const char*> {};

// The hand-written missions of every family fly to success with ompl_los.
TEST_P(ExampleMission, OmplLosFliesIt) {
  const Mission m = load_mission(kMissions + GetParam() + ".yaml");
  const EpisodeResult r = fly(m, "ompl_los");
  EXPECT_EQ(r.summary.status, EpisodeStatus::success)
      << GetParam() << ": " << to_string(r.summary.status) << ", " << r.summary.targets_reached
      << " targets, " << r.summary.detail;
}

INSTANTIATE_TEST_SUITE_P(Families, ExampleMission,
                         ::testing::Values("harbour", "window_wall", "pillar_field", "survey",
                                           "seabed"));

}  // namespace
}  // namespace auvnav::missions
