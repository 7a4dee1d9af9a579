#include "map_commands.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/maps/survey_import.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/missions/scenario.hpp>

#include "cli_checks.hpp"

namespace auvnav::apps {

using sim::Vec3;

void add_map_commands(CLI::App& app, MapOptions& o) {
  auto* map = app.add_subcommand(
      "map", "Write a mission's static world as an OctoMap file, or describe an OctoMap file");
  map->require_subcommand(1);
  auto* build = map->add_subcommand(
      "build", "Rasterize a mission's static obstacles and map files into one OcTree and write it");
  build
      ->add_option(
          "mission", o.mission,
          "Mission file (YAML, docs/mission-format.md), or SUITE.yaml#K for task K of a suite")
      ->required();
  build->add_option("--out", o.out, "OctoMap file: .bt (binary occupancy) or .ot (full tree)")
      ->required();
  auto* import = map->add_subcommand(
      "import", "Survey points (x y z or CSV a line, m) or a bathymetry grid as an OctoMap file");
  import->add_option("file", o.file, "Survey file: one point a line, x north, y east, z (m)")
      ->required();
  import->add_option("--out", o.out, "OctoMap file: .bt (binary occupancy) or .ot (full tree)")
      ->required();
  import
      ->add_option("--resolution", o.resolution,
                   "Cell size, m (0.01 to 10, as a mission's world.resolution)")
      ->capture_default_str()
      ->check(finite_in(maps::kMinMapResolution, maps::kMaxMapResolution));
  import->add_flag("--up", o.up, "z is elevation (positive up), not depth (NED, the default)");
  import->add_flag("--grid", o.grid,
                   "The points are a bathymetry grid (one depth a node of an even x-y lattice): "
                   "a solid seabed, interpolated between nodes");
  import->add_option("--thickness", o.thickness, "With --grid: seabed cells below the surface, m")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  auto* info = map->add_subcommand(
      "info", "Resolution, depth, occupied bounds, leaves, cells and memory of an OctoMap file");
  info->add_option("file", o.file, "OctoMap file (.bt or .ot)")->required();
  info->add_flag("--json", o.json, "Print one JSON object instead of key: value lines");
}

namespace {

std::string number(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

std::string point(const Vec3& v) {
  return "(" + number(v.x()) + ", " + number(v.y()) + ", " + number(v.z()) + ")";
}

std::string mebibytes(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return text;
}

nlohmann::json json_point(const Vec3& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

void print_written(const std::string& path, const octomap::OcTree& tree) {
  const maps::OctreeSummary s = maps::summarize_octree(tree);
  const std::string where =
      s.occupied ? "occupied " + point(s.occupied->min) + " to " + point(s.occupied->max) + " m NED"
                 : std::string("nothing occupied");
  std::printf("wrote %s: resolution %s m, %llu occupied cells, %s\n", path.c_str(),
              number(s.resolution).c_str(), static_cast<unsigned long long>(s.occupied_cells),
              where.c_str());
}

void create_parent(const std::string& path) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
}

int run_map_build(const MapOptions& o) {
  maps::check_octree_extension(o.out);  // before the world is built: a typo costs nothing
  const missions::Mission mission = missions::load_mission_or_task(o.mission);
  const maps::WorldMap world(mission.world);
  create_parent(o.out);
  world.save(o.out);
  print_written(o.out, world.octree());
  return 0;
}

int run_map_import(const MapOptions& o) {
  maps::check_octree_extension(o.out);
  const maps::SurveyPoints survey =
      maps::read_survey_points(o.file, o.up ? maps::VerticalAxis::up : maps::VerticalAxis::down);
  const std::unique_ptr<octomap::OcTree> tree =
      o.grid ? maps::octree_from_grid(survey, o.resolution, o.thickness)
             : maps::octree_from_points(survey, o.resolution);
  create_parent(o.out);
  maps::save_octree(*tree, o.out);
  std::printf("read %zu points from %s\n", survey.points.size(), o.file.c_str());
  print_written(o.out, *tree);
  return 0;
}

int run_map_info(const MapOptions& o) {
  const std::unique_ptr<octomap::OcTree> tree = maps::load_octree(o.file);
  const maps::OctreeSummary s = maps::summarize_octree(*tree);
  if (o.json) {
    nlohmann::json j;
    j["file"] = o.file;
    j["resolution_m"] = s.resolution;
    j["tree_depth"] = s.depth;
    j["occupied_min_m"] = s.occupied ? json_point(s.occupied->min) : nlohmann::json();
    j["occupied_max_m"] = s.occupied ? json_point(s.occupied->max) : nlohmann::json();
    j["occupied_leaves"] = s.occupied_leaves;
    j["leaf_nodes"] = s.leaves;
    j["occupied_cells"] = s.occupied_cells;
    j["memory_bytes"] = s.memory_bytes;
    j["metric_size_m"] = json_point(s.metric_size);
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const std::vector<std::pair<std::string, std::string>> lines{
      {"file", o.file},
      {"resolution", number(s.resolution) + " m"},
      {"tree depth", std::to_string(s.depth)},
      {"occupied min", s.occupied ? point(s.occupied->min) + " m NED" : "none"},
      {"occupied max", s.occupied ? point(s.occupied->max) + " m NED" : "none"},
      {"occupied leaves", std::to_string(s.occupied_leaves)},
      {"leaf nodes", std::to_string(s.leaves)},
      {"occupied cells", std::to_string(s.occupied_cells) + " of " + number(s.resolution) + " m"},
      {"memory", std::to_string(s.memory_bytes) + " bytes (" + mebibytes(s.memory_bytes) + ")"},
      {"metric size", number(s.metric_size.x()) + " x " + number(s.metric_size.y()) + " x " +
                          number(s.metric_size.z()) + " m"},
  };
  std::size_t width = 0;
  for (const auto& line : lines)
    width = std::max(width, line.first.size() + 1);  // the key and its colon
  for (const auto& [key, value] : lines)
    std::printf("%-*s %s\n", static_cast<int>(width), (key + ":").c_str(), value.c_str());
  return 0;
}

}  // namespace

int run_map_commands(const CLI::App& app, const MapOptions& o) {
  const CLI::App* map = app.get_subcommand("map");
  if (!map->parsed()) return -1;
  if (map->got_subcommand("build")) return run_map_build(o);
  if (map->got_subcommand("import")) return run_map_import(o);
  return run_map_info(o);
}

}  // namespace auvnav::apps
