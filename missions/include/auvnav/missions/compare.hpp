// Planner-vs-learner comparisons: every controller over the same seeded missions of a suite, in
// parallel, with results identical to a serial run (each job owns its mission, world, controller
// and random streams; results are stored by job index, not by finishing order).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::missions {

struct Shard {
  int index = 0, count = 1;  // this process flies tasks t with t % count == index
};
// Every (task, controller) pair of this shard, ordered by task then controller: the jobs of
// compare and collect.
struct Job {
  int task = 0;
  std::size_t controller = 0;
};
std::vector<Job> shard_jobs(int episodes, std::size_t controllers, const Shard& shard);

// "K/N" with 0 <= K < N; throws std::runtime_error naming `what` (e.g. "--shard") otherwise.
Shard parse_shard(const std::string& text, const std::string& what);

struct CompareSettings {
  std::vector<std::string> controllers;
  int episodes = 100;  // tasks 0..episodes-1 of the suite
  int threads = 2;
  Shard shard;
  bool progress = true;  // a progress line on a terminal (never when piped)
};

struct EpisodeRecord {
  int task = 0;
  std::string controller;
  EpisodeSummary summary;
};

// Builds a configured controller by name; called once per job, from any thread.
using ControllerMaker = std::function<std::unique_ptr<controllers::Controller>(const std::string&)>;

std::vector<EpisodeRecord> run_comparison(const ScenarioFamily& suite,
                                          const CompareSettings& settings,
                                          const ControllerMaker& make);

struct Spread {
  double median = 0, q25 = 0, q75 = 0;
};

struct ControllerStats {
  std::string controller;
  int episodes = 0, successes = 0, collisions = 0, timeouts = 0, diverged = 0, errors = 0;
  double success_rate = 0, success_ci_low = 0, success_ci_high = 0;  // Wilson 95 %
  Spread min_clearance, path_length, path_ratio, steps, sim_time, us_per_step;
};

std::vector<ControllerStats> summarize(const std::vector<EpisodeRecord>& records,
                                       const std::vector<std::string>& controllers);

// paired[a][b]: tasks on which controller a succeeded and controller b did not.
std::vector<std::vector<int>> paired_wins(const std::vector<EpisodeRecord>& records,
                                          const std::vector<std::string>& controllers);

// The comparison as an OMPL benchmark log (controllers as planners, tasks as runs, an
// episode_status enum numbered as EpisodeStatus), which ompl_benchmark_statistics turns into a
// Planner Arena database.
std::string ompl_benchmark_log(const std::vector<EpisodeRecord>& records,
                               const std::vector<std::string>& controllers,
                               const nlohmann::json& about);

// Writes episodes.csv, summary.csv, summary.json and comparison.log into `dir` (atomically, each).
void write_comparison(const std::string& dir, const std::vector<EpisodeRecord>& records,
                      const std::vector<std::string>& controllers, const nlohmann::json& about);

// What the rows of one results folder's episodes.csv may hold, as its summary.json says.
struct EpisodesExpected {
  std::vector<std::string> controllers;  // empty: any name
  int episodes = 0;                      // tasks 0..episodes-1; 0: any task >= 0
  Shard shard;                           // and only those with task % count == index
};

// Reads back an episodes.csv of write_comparison: the header, a row per (task, controller) once,
// each cell of its column's kind and range (a whole number, a finite number, never NaN; a task
// and controller of `expected`). Throws std::runtime_error naming the file, the line and the
// column, and what was expected there.
std::vector<EpisodeRecord> read_episodes_csv(const std::string& path,
                                             const EpisodesExpected& expected = {});

// The shards of one comparison (their results folders) as the records of one run, in the
// unsharded order (task, then controller as listed); throws if a task appears twice, if a row
// holds a task, a controller or a value that its folder's summary.json does not allow
// (read_episodes_csv), or if a shard or an episode of the run is missing.
std::vector<EpisodeRecord> merge_comparisons(const std::vector<std::string>& dirs,
                                             std::vector<std::string>& controllers,
                                             nlohmann::json& about);

// The terminal tables, within 120 columns for ten controllers: the statistics and the paired view
// (paired_wins), each controller labelled A, B, ... (the paired view's columns), a name too long
// for its column shortened, and a legend giving every label's full spec.
std::string comparison_table(const std::vector<ControllerStats>& stats,
                             const std::vector<std::vector<int>>& paired,
                             const std::vector<std::string>& controllers);

}  // namespace auvnav::missions
