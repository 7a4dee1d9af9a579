// `auvnav map build` (a mission's static world as an OctoMap file), `auvnav map import` (survey
// points or a bathymetry grid as one) and `auvnav map info` (what an OctoMap file holds).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct MapOptions {
  std::string mission;       // build: mission file, or SUITE.yaml#K
  std::string out;           // build, import: .bt or .ot
  std::string file;          // info: .bt or .ot; import: the survey file
  bool json = false;         // info: one JSON object instead of key: value lines
  double resolution = 0.25;  // import: m
  bool up = false;           // import: z is elevation (up), not depth
  bool grid = false;         // import: the points are a bathymetry grid
  double thickness = 2.0;    // import --grid: m of seabed below the surface
};

void add_map_commands(CLI::App& app, MapOptions& options);
// Runs whichever of map build, map import, map info was parsed; -1 if neither was.
int run_map_commands(const CLI::App& app, const MapOptions& options);

}  // namespace auvnav::apps
