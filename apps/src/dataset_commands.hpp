// `auvnav collect` (offline datasets from any controllers) and `auvnav dataset info|merge`.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "process_group.hpp"

namespace auvnav::apps {

struct CollectOptions {
  std::string suite;
  std::vector<std::string> controllers{"pid_apf"};
  std::vector<std::string> plugins;
  int episodes = 0;     // 0: the suite's own count
  long long seed = -1;  // -1: the suite's own seed
  int threads = 2;
  std::string shard = "0/1";
  int parts = 0;        // > 0, or under MPI: fly in parts (OUT.parts/), merged when all are done
  bool resume = false;  // keep the parts a previous run completed
  std::string reward;   // a config file with a reward: section; empty: the defaults
  std::string observation = "auvnav-paper";  // the transitions' layout
  std::string out;
};

struct DatasetOptions {
  std::vector<std::string> inputs;
  std::string out;
};

void add_dataset_commands(CLI::App& app, CollectOptions& collect, DatasetOptions& dataset);
// Runs whichever of collect, dataset info, dataset merge was parsed; -1 if none was.
// collect runs its parts across the ranks of `group`.
int run_dataset_commands(const CLI::App& app, const CollectOptions& collect,
                         const DatasetOptions& dataset, const std::string& command_line,
                         const ProcessGroup& group);

}  // namespace auvnav::apps
