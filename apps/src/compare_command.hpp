// `auvnav compare`: controllers over the same seeded suite, tables and results files.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "process_group.hpp"

namespace auvnav::apps {

struct CompareOptions {
  std::string suite;
  std::vector<std::string> missions;  // mission files or folders, each file one task
  std::vector<std::string> controllers{"pid_apf", "ompl_los", "los_pid"};
  std::vector<std::string> plugins;
  int episodes = 0;     // 0: the suite's own count
  long long seed = -1;  // -1: the suite's own seed
  int threads = 2;
  std::string shard = "0/1";
  int parts = 0;        // > 0, or under MPI: fly in parts (OUT/parts/), merged when all are done
  bool resume = false;  // keep the parts a previous run completed
  std::string out = "out/compare";
  int trajectory_task = -1;  // also record this task's flights (trajectories/) for the figures
  bool all_tracks = false;   // --trajectories all: every task's flights, compactly (tracks/)
  bool plots = false;        // draw the figures (apps/plot/plot_compare.py) when done
  bool report = false;       // write OUT/report.html (auvnav report) when done
};

void add_compare_command(CLI::App& app, CompareOptions& options);
// Runs its parts across the ranks of `group` (one process: everything here).
int run_compare_command(const CompareOptions& options, const std::string& command_line,
                        const ProcessGroup& group);

// `auvnav compare-merge DIR... --out DIR`: the shards of one comparison as one run's tables.
struct MergeOptions {
  std::vector<std::string> parts;
  std::string out = "out/compare";
};
void add_merge_command(CLI::App& app, MergeOptions& options);
int run_merge_command(const MergeOptions& options, const std::string& command_line);

// `auvnav plot DIR`: the figures (PNG and SVG) of a run folder, a compare results folder or a
// training run, through Debian's matplotlib. Returns 0, or 6 when the plotting script failed.
void add_plot_command(CLI::App& app, std::string& dir);
int run_plot_command(const std::string& dir);

}  // namespace auvnav::apps
