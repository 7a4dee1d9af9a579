// `auvnav sweep CONFIG`: several seeds and hyperparameter sets of SAC or CQL, one run per MPI
// rank at a time (or one after another in a single process), gathered into one table.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "process_group.hpp"

namespace auvnav::apps {

struct SweepOptions {
  std::string config;
  std::string out = "out/sweep";
  bool resume = false;  // keep finished runs, continue unfinished ones from their checkpoints
};

void add_sweep_command(CLI::App& app, SweepOptions& options);
int run_sweep_command(const SweepOptions& options, const std::string& command_line,
                      const ProcessGroup& group);

}  // namespace auvnav::apps
