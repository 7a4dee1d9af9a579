// Scenario families: one file describes N random missions (counts and ranges of obstacles,
// moving obstacles and speeds, targets, currents) and a seed; mission k is drawn from its own
// stream, so it does not depend on how many missions are drawn or in which order.
#pragma once

#include <array>
#include <string>

#include <auvnav/missions/mission.hpp>
#include <auvnav/missions/world_families.hpp>

namespace auvnav::missions {

struct ScenarioFamily {
  std::string name = "suite";
  std::string source;
  int episodes = 100;
  std::uint64_t seed = 1;
  Mission base;  // bounds, resolution, ocean, limits, controller: shared by every mission

  Vec3 start_position = Vec3::Zero();
  Range start_heading_deg{-180, 180};
  double start_speed = 1.36;

  int target_count = 1;
  maps::Bounds target_box{Vec3(-30, -30, -30), Vec3(30, 30, 30)};
  double min_leg_length = 15.0;  // m between consecutive targets (and from the start)
  double capture_radius = 2.0;

  int static_spheres = 0;
  int static_on_path = 0;  // how many of them sit on the straight legs
  Range static_radius{2, 4};
  int moving_spheres = 0;
  int moving_across_path = 0;  // how many of them cross the straight legs
  Range moving_radius{2, 4};
  Range moving_speed{0.3, 1.2};
  // Moving spheres begin (t = 0) keep_clear + 1 m off the start, as static ones are placed.
  // Without it (the suites that models/ were trained and chosen on) a track's phase may put one
  // on the start: 39 of dynamic100's first 1000 tasks, 8 of them in contact at the first step.
  bool moving_start_clear = false;
  double keep_clear = 3.0;  // m of water kept around the start and every target

  Range current_speed{0, 0};  // m/s, horizontal, random direction
  // The ocean's Gauss-Markov sigma and disturbances come from base.ocean.

  WorldFamilies families;  // walls, pillars, boxes, harbour (world_families.hpp)

  // A suite of mission files (compare --missions): task k is missions[k], flown as written.
  std::vector<Mission> missions;
  // A mix of suites (a suite file's `mix:`): task k is task k / n of mix[k % n], drawn with
  // seed mix_seed(seed, k % n) in place of the member's own, so that a mix of the benchmark
  // suites holds new tasks of the same families.
  std::vector<ScenarioFamily> mix;
};

// A mission file, or task K of a suite written SUITE.yaml#K (the name a generated mission
// carries as its source), so that one task of a benchmark can be flown, planned or drawn alone.
// Throws MissionError naming the file, or K when it is not a task of the suite.
Mission load_mission_or_task(const std::string& spec);

// The mission files as one suite, named after the folder (or the single file); a folder's
// *.yaml files are taken in name order; SUITE.yaml#K names one task. Throws MissionError naming a
// bad file.
ScenarioFamily suite_of_missions(const std::vector<std::string>& paths);

// Mission `index` of the family (0 <= index < episodes).
Mission generate_mission(const ScenarioFamily& family, int index);

// How many missions of the family have an obstacle (static, or moving at t = 0) on the straight
// line between consecutive targets: the suite's difficulty, reported by `auvnav suite`.
int count_blocked_lines(const ScenarioFamily& family);
bool straight_line_blocked(const Mission& mission);

// Reads a suite file (docs/mission-format.md). Throws MissionError.
ScenarioFamily load_suite(const std::string& path);
ScenarioFamily parse_suite(const std::string& yaml_text, const std::string& source_name,
                           const std::string& base_dir = ".");

}  // namespace auvnav::missions
