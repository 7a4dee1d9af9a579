// Planners compared with OMPL's own benchmarking tools: logs that ompl_benchmark_statistics
// (Debian package ompl-demos) turns into a Planner Arena database without changes.
#pragma once

#include <string>
#include <vector>

#include <auvnav/maps/world_map.hpp>

namespace auvnav::planners {

struct BenchmarkExperiment {
  std::string name;  // without spaces (benchmark_experiment_name), e.g. "fig08-six-static_leg0"
  const maps::WorldMap* world = nullptr;
  sim::Vec3 start = sim::Vec3::Zero(), goal = sim::Vec3::Zero();
};

// The experiment name of leg `leg` of a mission: the mission's name with spaces as hyphens, then
// "_legK" (ompl_benchmark_statistics keeps a name's last word: two scenes' "leg 0" became one).
std::string benchmark_experiment_name(const std::string& mission, std::size_t leg);

struct BenchmarkSettings {
  std::vector<std::string> planners;
  double time_budget = 1.0;
  int runs = 20;
  double safety_margin = 1.0;
  double max_flight_path_angle = 0.65;
};

// Runs every planner `runs` times on every experiment; writes one OMPL log per experiment into
// `out_dir` and returns their paths. Throws std::invalid_argument for an unknown planner.
std::vector<std::string> run_ompl_benchmark(const std::vector<BenchmarkExperiment>& experiments,
                                            const BenchmarkSettings& settings,
                                            const std::string& out_dir);

}  // namespace auvnav::planners
