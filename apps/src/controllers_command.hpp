// `auvnav controllers`: every controller the command line can fly, by name, with what it is; for
// the shipped learned policies also the model folder they fly and their measured figures
// (models/figures.csv).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct ControllersOptions {
  std::vector<std::string> plugins;  // shared libraries that register more controllers
};

void add_controllers_command(CLI::App& app, ControllersOptions& options);
int run_controllers_command(const ControllersOptions& options);

}  // namespace auvnav::apps
