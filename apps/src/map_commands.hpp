// `auvnav map build` (a mission's static world as an OctoMap file) and `auvnav map info` (what
// an OctoMap file holds).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct MapOptions {
  std::string mission;  // build: mission file, or SUITE.yaml#K
  std::string out;      // build: .bt or .ot
  std::string file;     // info: .bt or .ot
  bool json = false;    // info: one JSON object instead of key: value lines
};

void add_map_commands(CLI::App& app, MapOptions& options);
// Runs whichever of map build, map info was parsed; -1 if neither was.
int run_map_commands(const CLI::App& app, const MapOptions& options);

}  // namespace auvnav::apps
