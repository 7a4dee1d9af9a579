// `auvnav run`: fly one mission file with one controller and write what happened.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct RunOptions {
  std::string mission;
  std::string controller;            // overrides the mission's
  std::vector<std::string> plugins;  // shared libraries that register controllers
  std::string out;                   // folder; default out/run/<mission name>
  bool quiet = false;
};

void add_run_command(CLI::App& app, RunOptions& options);
int run_mission_command(const RunOptions& options);

}  // namespace auvnav::apps
