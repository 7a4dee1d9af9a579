#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::apps {
namespace {

using nlohmann::json;

json xyz(const sim::Vec3& v) {
  return json{v.x(), v.y(), v.z()};
}

// Millimetres: sampled positions need no more, and the file stays readable.
double mm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}

void add_start_and_targets(json& j, const missions::Mission& m) {
  j["start"] = xyz(m.start.position);
  j["targets"] = json::array();  // [x, y, z, capture radius]
  for (const auto& t : m.targets) {
    const sim::Vec3& p = t.target.position;
    j["targets"].push_back({p.x(), p.y(), p.z(), t.target.capture_radius});
  }
  j["bounds"] = {xyz(m.world.bounds.min), xyz(m.world.bounds.max)};
}

void add_shapes(json& j, const missions::Mission& m) {
  j["spheres"] = json::array();
  j["boxes"] = json::array();
  j["cylinders"] = json::array();
  for (const maps::Shape& s : m.world.shapes) {
    if (const auto* sp = std::get_if<maps::Sphere>(&s)) {
      j["spheres"].push_back({sp->center.x(), sp->center.y(), sp->center.z(), sp->radius});
    } else if (const auto* b = std::get_if<maps::Box>(&s)) {
      j["boxes"].push_back(
          {{"center", xyz(b->center)}, {"half_extents", xyz(b->half_extents)}, {"yaw", b->yaw}});
    } else if (const auto* c = std::get_if<maps::Cylinder>(&s)) {
      j["cylinders"].push_back({{"center", xyz(c->center)},
                                {"axis", xyz(c->axis)},
                                {"radius", c->radius},
                                {"half_length", c->half_length}});
    }
  }
}

// Every moving sphere with its track sampled every half second (coarser beyond 1000 samples)
// until `duration` is covered; a back-and-forth one also with its end points.
void add_moving(json& j, const missions::Mission& m, double duration) {
  j["moving"] = json::array();
  const double span = std::max(duration, 1.0);
  const double step = std::max(0.5, span / 1000.0);
  const int n = static_cast<int>(std::ceil(span / step - 1e-9));
  for (const maps::MovingSphere& ms : m.world.moving) {
    json e{{"radius", ms.radius}, {"start", xyz(ms.motion->position(0))}};
    if (const auto* tr = dynamic_cast<const maps::BackAndForth*>(ms.motion.get())) {
      e["a"] = xyz(tr->a());
      e["b"] = xyz(tr->b());
    }
    json t = json::array(), p = json::array();
    for (int i = 0; i <= n; ++i) {
      const double time = i * step;
      const sim::Vec3 q = ms.motion->position(time);
      t.push_back(mm(time));
      p.push_back({mm(q.x()), mm(q.y()), mm(q.z())});
    }
    e["track"] = {{"t", t}, {"xyz", p}};
    j["moving"].push_back(std::move(e));
  }
}

// The map files' occupied cells as cubes [x, y, z, size], the cap shared evenly among the files.
void add_map_files(json& j, const missions::Mission& m, std::size_t max_voxels) {
  j["map_files"] = json::array();
  j["voxels"] = json::array();
  std::uint64_t cells = 0;
  const std::size_t files = m.world.map_files.size();
  for (const auto& file : m.world.map_files) {
    const maps::OccupiedCubes c =
        maps::occupied_cubes(file, std::max<std::size_t>(1, max_voxels / files));
    j["map_files"].push_back(file.string());
    cells += c.occupied_cells;
    for (const maps::OccupiedCube& v : c.cubes)
      j["voxels"].push_back({v.center.x(), v.center.y(), v.center.z(), v.size});
  }
  j["voxel_cells"] = cells;  // occupied cells of the files' resolution the voxels stand for
  j["voxel_resolution"] = m.world.resolution;
}

}  // namespace

json seabed_json(const maps::Bounds& bounds, const std::function<double(double, double)>& depth_at,
                 int max_nodes) {
  const double wx = bounds.max.x() - bounds.min.x(), wy = bounds.max.y() - bounds.min.y();
  double cell = std::max(wx, wy) / std::max(1, max_nodes - 1);
  if (!(cell > 0)) cell = 1.0;
  const int nx = 1 + static_cast<int>(std::floor(wx / cell + 1e-9));
  const int ny = 1 + static_cast<int>(std::floor(wy / cell + 1e-9));
  json rows = json::array();
  for (int i = 0; i < nx; ++i) {
    json row = json::array();
    for (int k = 0; k < ny; ++k) {
      const double d = depth_at(bounds.min.x() + i * cell, bounds.min.y() + k * cell);
      row.push_back(std::isfinite(d) ? json(mm(d)) : json(nullptr));
    }
    rows.push_back(std::move(row));
  }
  return {{"x0", bounds.min.x()}, {"y0", bounds.min.y()}, {"cell", cell}, {"depth", rows}};
}

json scene_json(const missions::Mission& m, double duration, std::size_t max_voxels,
                int seabed_nodes) {
  json j;
  add_start_and_targets(j, m);
  add_shapes(j, m);
  add_moving(j, m, duration);
  add_map_files(j, m, max_voxels);
  if (const auto& bed = m.world.seabed)  // scene_drawing.py draws it as a surface
    j["seabed"] = seabed_json(
        m.world.bounds, [&](double x, double y) { return bed->depth_at(x, y); }, seabed_nodes);
  if (const auto& sonar = m.sonar)  // the fan that trajectory.csv's sonar_* ranges were cast in
    j["sonar"] = {{"horizontal_beams", sonar->horizontal_beams},
                  {"vertical_beams", sonar->vertical_beams},
                  {"horizontal_fov_deg", sonar->horizontal_fov_deg},
                  {"vertical_fov_deg", sonar->vertical_fov_deg},
                  {"max_range", sonar->max_range},
                  {"range_noise", sonar->range_noise},
                  {"update_rate", sonar->update_rate}};
  return j;
}

std::string scene_text(const json& scene) {
  // One key a line, one element of a list a line, each compact: readable, and small with many
  // voxels or a long track.
  std::string out = "{";
  const char* sep = "\n";
  for (const auto& [key, value] : scene.items()) {
    out += sep + std::string(" ") + json(key).dump() + ": ";
    if (value.is_array() && !value.empty() && !value.front().is_number()) {
      out += "[";
      const char* inner = "\n";
      for (const json& e : value) {
        out += inner + std::string("  ") + e.dump();
        inner = ",\n";
      }
      out += "\n ]";
    } else {
      out += value.dump();
    }
    sep = ",\n";
  }
  return out + "\n}\n";
}

void write_scene(const std::filesystem::path& path, const missions::Mission& m, double duration) {
  sim::write_file_atomically(path, scene_text(scene_json(m, duration)));
}

}  // namespace auvnav::apps
