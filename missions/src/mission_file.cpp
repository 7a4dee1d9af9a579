#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <type_traits>
#include <utility>

#include <auvnav/missions/mission.hpp>

#include "yaml_reader.hpp"

namespace auvnav::missions {
namespace {

using detail::join;
using detail::YamlReader;
using sim::deg_to_rad;

void read_start(YamlReader& r, const YAML::Node& n, VehicleStart& start) {
  if (!n.IsDefined()) return;
  if (!r.expect_map(n, "start", {"position", "heading_deg", "pitch_deg", "speed"})) return;
  if (auto p = r.vec3(n, "position", "start", false)) start.position = *p;
  if (auto h = r.number(n, "heading_deg", "start", false, -360, 360))
    start.heading = deg_to_rad(*h);
  if (auto p = r.number(n, "pitch_deg", "start", false, -45, 45)) start.pitch = deg_to_rad(*p);
  if (auto s = r.number(n, "speed", "start", false, 0, 2.5)) start.speed = *s;
}

void read_targets(YamlReader& r, const YAML::Node& n, std::vector<MissionTarget>& targets) {
  if (!n.IsDefined()) {
    r.problem(n, "targets", "missing (expected a list of targets, each with a position)");
    return;
  }
  if (!n.IsSequence() || n.size() == 0) {
    r.problem(n, "targets", "expected a non-empty list of targets");
    return;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string path = "targets[" + std::to_string(i) + "]";
    const YAML::Node t = n[i];
    if (!r.expect_map(t, path, {"position", "capture_radius", "speed", "timeout"})) continue;
    MissionTarget mt;
    if (auto p = r.vec3(t, "position", path, true)) mt.target.position = *p;
    if (auto c = r.number(t, "capture_radius", path, false, 0.1, 100))
      mt.target.capture_radius = *c;
    if (auto s = r.number(t, "speed", path, false, 0.5, 2.5)) mt.target.speed = *s;
    if (auto to = r.number(t, "timeout", path, false, 0.1, 1e6)) mt.timeout = *to;
    targets.push_back(mt);
  }
}

void read_shape(YamlReader& r, const YAML::Node& n, const std::string& path,
                std::vector<maps::Shape>& shapes) {
  if (!r.expect_map(n, path, {"sphere", "box", "cylinder"})) return;
  if (n.size() != 1) {
    r.problem(n, path, "expected exactly one of sphere, box, cylinder");
    return;
  }
  const std::string kind = n.begin()->first.as<std::string>("");
  const YAML::Node s = n.begin()->second;
  const std::string p = join(path, kind);
  if (kind == "sphere" && r.expect_map(s, p, {"center", "radius"})) {
    const auto c = r.vec3(s, "center", p, true);
    const auto rad = r.number(s, "radius", p, true, 1e-6, 1e4);
    if (c && rad) shapes.push_back(maps::Sphere{*c, *rad});
  } else if (kind == "box" && r.expect_map(s, p, {"center", "half_extents", "yaw_deg"})) {
    const auto c = r.vec3(s, "center", p, true);
    const auto h = r.vec3(s, "half_extents", p, true);
    const double yaw = r.number(s, "yaw_deg", p, false, -360, 360).value_or(0.0);
    if (h && (h->array() <= 0).any())
      r.problem(s["half_extents"], join(p, "half_extents"), "expected values > 0 m");
    else if (c && h)
      shapes.push_back(maps::Box{*c, *h, deg_to_rad(yaw)});
  } else if (kind == "cylinder" &&
             r.expect_map(s, p, {"center", "axis", "radius", "half_length"})) {
    const auto c = r.vec3(s, "center", p, true);
    const Vec3 axis = r.vec3(s, "axis", p, false).value_or(Vec3::UnitZ());
    const auto rad = r.number(s, "radius", p, true, 1e-6, 1e4);
    const auto hl = r.number(s, "half_length", p, true, 1e-6, 1e5);
    if (axis.norm() < 1e-9)
      r.problem(s["axis"], join(p, "axis"), "expected a non-zero vector");
    else if (c && rad && hl)
      shapes.push_back(maps::Cylinder{*c, axis.normalized(), *rad, *hl});
  }
}

void read_moving(YamlReader& r, const YAML::Node& n, const std::string& path,
                 const maps::Bounds& bounds, std::vector<maps::MovingSphere>& moving) {
  if (!r.expect_map(n, path, {"radius", "speed", "phase", "start", "direction", "from", "to"}))
    return;
  const auto radius = r.number(n, "radius", path, true, 1e-6, 1e4);
  const auto speed = r.number(n, "speed", path, true, 1e-6, 20);
  const double phase = r.number(n, "phase", path, false, 0, 0.999999).value_or(0.0);
  if (!radius || !speed) return;
  try {
    if (n["from"].IsDefined() || n["to"].IsDefined()) {
      const auto a = r.vec3(n, "from", path, true), b = r.vec3(n, "to", path, true);
      if (a && b)
        moving.push_back({*radius, std::make_shared<maps::BackAndForth>(*a, *b, *speed, phase)});
    } else {
      const auto start = r.vec3(n, "start", path, true), dir = r.vec3(n, "direction", path, true);
      if (start && dir) {
        moving.push_back({*radius, std::make_shared<maps::BackAndForth>(maps::back_and_forth_within(
                                       bounds, *start, *dir, *radius, *speed, phase))});
      }
    }
  } catch (const std::invalid_argument& e) {
    r.problem(n, path, e.what());
  }
}

// One ridge or mound of a seabed: its place (`place_keys`, each two numbers), height and width.
template <class Term>
std::optional<Term> read_seabed_term(YamlReader& r, const YAML::Node& n, const std::string& path,
                                     const std::vector<std::string>& place_keys) {
  std::set<std::string> known{"height", "width"};
  known.insert(place_keys.begin(), place_keys.end());
  if (!r.expect_map(n, path, known)) return std::nullopt;
  std::vector<std::optional<std::vector<double>>> places;
  for (const std::string& key : place_keys)
    places.push_back(r.numbers(n, key, path, 2, true));
  const auto height = r.number(n, "height", path, true, 0, 1e4);
  const auto width = r.number(n, "width", path, true, 0.01, 1e4);
  if (!height || !width) return std::nullopt;
  for (const auto& p : places)
    if (!p) return std::nullopt;
  Term t;
  t.height = *height;
  t.width = *width;
  if constexpr (std::is_same_v<Term, maps::SeabedRidge>) {
    t.from = {(*places[0])[0], (*places[0])[1]};
    t.to = {(*places[1])[0], (*places[1])[1]};
  } else {
    t.at = {(*places[0])[0], (*places[0])[1]};
  }
  return t;
}

void read_seabed(YamlReader& r, const YAML::Node& n, maps::WorldSpec& w) {
  if (!n.IsDefined() || !r.expect_map(n, "world.seabed", {"depth", "ridges", "mounds"})) return;
  maps::Seabed bed;
  if (auto d = r.number(n, "depth", "world.seabed", true, -1e4, 1e4)) bed.depth = *d;
  const auto terms = [&](const char* key, const std::vector<std::string>& place, auto& out) {
    const YAML::Node list = n[key];
    if (!list.IsDefined()) return;
    if (!list.IsSequence()) {
      r.problem(list, std::string("world.seabed.") + key, "expected a list");
      return;
    }
    using Term = typename std::decay_t<decltype(out)>::value_type;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = std::string("world.seabed.") + key + "[" + std::to_string(i) + "]";
      if (auto t = read_seabed_term<Term>(r, list[i], path, place)) out.push_back(*t);
    }
  };
  terms("ridges", {"from", "to"}, bed.ridges);
  terms("mounds", {"at"}, bed.mounds);
  w.seabed = bed;
}

void read_world(YamlReader& r, const YAML::Node& n, const std::string& base_dir,
                maps::WorldSpec& w) {
  if (!n.IsDefined()) return;
  if (!r.expect_map(n, "world",
                    {"bounds", "resolution", "obstacles", "moving", "map_files",
                     "distance_field_range", "seabed"})) {
    return;
  }
  read_seabed(r, n["seabed"], w);
  if (const YAML::Node b = n["bounds"];
      b.IsDefined() && r.expect_map(b, "world.bounds", {"min", "max"})) {
    const auto lo = r.vec3(b, "min", "world.bounds", true),
               hi = r.vec3(b, "max", "world.bounds", true);
    if (lo && hi) {
      if ((hi->array() <= lo->array()).any())
        r.problem(b, "world.bounds", "expected max > min on every axis");
      else
        w.bounds = {*lo, *hi};
    }
  }
  if (auto res = r.number(n, "resolution", "world", false, 0.01, 10)) w.resolution = *res;
  if (auto d = r.number(n, "distance_field_range", "world", false, 0.1, 1000))
    w.distance_field_range = *d;
  if (const YAML::Node o = n["obstacles"]; o.IsDefined()) {
    if (!o.IsSequence())
      r.problem(o, "world.obstacles", "expected a list");
    else
      for (std::size_t i = 0; i < o.size(); ++i)
        read_shape(r, o[i], "world.obstacles[" + std::to_string(i) + "]", w.shapes);
  }
  if (const YAML::Node m = n["moving"]; m.IsDefined()) {
    if (!m.IsSequence())
      r.problem(m, "world.moving", "expected a list");
    else
      for (std::size_t i = 0; i < m.size(); ++i)
        read_moving(r, m[i], "world.moving[" + std::to_string(i) + "]", w.bounds, w.moving);
  }
  if (const YAML::Node f = n["map_files"]; f.IsDefined()) {
    if (!f.IsSequence()) {
      r.problem(f, "world.map_files", "expected a list of .bt or .ot paths");
    } else {
      for (std::size_t i = 0; i < f.size(); ++i) {
        if (!f[i].IsScalar()) {
          r.problem(f[i], "world.map_files[" + std::to_string(i) + "]", "expected a path");
          continue;
        }
        const std::filesystem::path p(f[i].Scalar());
        w.map_files.push_back(p.is_absolute() ? p : std::filesystem::path(base_dir) / p);
      }
    }
  }
}

void read_ocean(YamlReader& r, const YAML::Node& n, sim::OceanParameters& o) {
  if (!n.IsDefined()) return;
  if (!r.expect_map(n, "ocean",
                    {"current", "current_sigma", "current_time_constant", "disturbance_sigma"}))
    return;
  if (auto c = r.vec3(n, "current", "ocean", false)) o.current_mean = *c;
  if (auto c = r.vec3(n, "current_sigma", "ocean", false)) {
    if ((c->array() < 0).any())
      r.problem(n["current_sigma"], "ocean.current_sigma", "expected values >= 0");
    else
      o.current_sigma = *c;
  }
  if (auto t = r.number(n, "current_time_constant", "ocean", false, 1e-3, 1e7))
    o.current_time_constant = *t;
  if (auto d = r.numbers(n, "disturbance_sigma", "ocean", 5, false)) {
    for (int i = 0; i < 5; ++i)
      o.disturbance_sigma[i] = (*d)[static_cast<std::size_t>(i)];
    if ((o.disturbance_sigma.array() < 0).any())
      r.problem(n["disturbance_sigma"], "ocean.disturbance_sigma", "expected values >= 0");
  }
}

void read_controller(YamlReader& r, const YAML::Node& n, const std::string& base_dir,
                     ControllerChoice& c) {
  if (!n.IsDefined()) return;
  if (!r.expect_map(n, "controller", {"name", "plugin", "parameters"})) return;
  if (auto name = r.text(n, "name", "controller", true)) c.name = *name;
  if (auto plugin = r.text(n, "plugin", "controller", false)) {
    const std::filesystem::path p(*plugin);
    c.plugin = (p.is_absolute() ? p : std::filesystem::path(base_dir) / p).string();
  }
  const YAML::Node params = n["parameters"];
  if (!params.IsDefined()) return;
  if (!params.IsMap()) {
    r.problem(params, "controller.parameters", "expected a mapping of parameter names to values");
    return;
  }
  for (const auto& kv : params) {
    const std::string key = kv.first.as<std::string>("");
    const YAML::Node v = kv.second;
    const std::string path = "controller.parameters." + key;
    double d = 0;
    bool b = false;
    if (v.IsScalar() && YAML::convert<double>::decode(v, d))
      c.parameters.set(key, d);
    else if (v.IsScalar() && YAML::convert<bool>::decode(v, b))
      c.parameters.set(key, b);
    else if (v.IsScalar())
      c.parameters.set(key, v.Scalar());
    else if (auto list = r.numbers(params, key, "controller.parameters", 0, true))
      c.parameters.set(key, *list);
    else
      r.problem(v, path, "expected a number, true/false, a string or a list of numbers");
  }
}

}  // namespace

namespace detail {

void read_sonar(YamlReader& r, const YAML::Node& n, const std::string& path,
                std::optional<maps::SonarSpec>& sonar) {
  using maps::SonarSpec;
  if (!n.IsDefined()) return;
  SonarSpec spec;
  if (n.IsScalar() && n.Scalar() == "default") {
    sonar = spec;
    return;
  }
  if (!n.IsMap()) {
    r.problem(n, path, "expected default or a mapping of sonar settings");
    return;
  }
  const std::pair<const char*, int SonarSpec::*> counts[] = {
      {"horizontal_beams", &SonarSpec::horizontal_beams},
      {"vertical_beams", &SonarSpec::vertical_beams}};
  const std::pair<const char*, double SonarSpec::*> values[] = {
      {"horizontal_fov_deg", &SonarSpec::horizontal_fov_deg},
      {"vertical_fov_deg", &SonarSpec::vertical_fov_deg},
      {"max_range", &SonarSpec::max_range},
      {"range_noise", &SonarSpec::range_noise},
      {"update_rate", &SonarSpec::update_rate}};
  std::set<std::string> known;
  for (const auto& c : counts)
    known.insert(c.first);
  for (const auto& v : values)
    known.insert(v.first);
  r.expect_map(n, path, known);
  // A field is checked with the others at their defaults and one beam a side, so that each bad
  // one is reported at its own line; the good ones go into the spec, whose beams' product is
  // checked below.
  const auto set_and_check = [&](const char* key, const auto& set) {
    SonarSpec alone;
    alone.horizontal_beams = alone.vertical_beams = 1;
    set(alone);
    try {
      maps::validate_sonar(alone, path);
      set(spec);
    } catch (const std::invalid_argument& e) {
      r.problem_naming_key(n[key], e.what());
    }
  };
  for (const auto& [key, field] : counts) {
    const auto v = r.number(n, key, path, false);
    if (!v) continue;
    if (*v != std::floor(*v)) {
      r.problem(n[key], join(path, key), "expected a whole number of beams");
      continue;
    }
    const int count = static_cast<int>(std::clamp(*v, -1e9, 1e9));  // refused alike beyond
    set_and_check(key, [&, f = field](SonarSpec& s) { s.*f = count; });
  }
  for (const auto& [key, field] : values) {
    if (const auto v = r.number(n, key, path, false))
      set_and_check(key, [&, f = field](SonarSpec& s) { s.*f = *v; });
  }
  try {
    maps::validate_sonar(spec, path);
  } catch (const std::invalid_argument& e) {
    r.problem_naming_key(n, e.what());
  }
  sonar = spec;
}

}  // namespace detail

MissionError::MissionError(std::vector<std::string> problems)
    : std::runtime_error([&] {
        std::string msg =
            problems.size() == 1 ? "" : std::to_string(problems.size()) + " problems:\n";
        for (std::size_t i = 0; i < problems.size(); ++i)
          msg += (i ? "\n" : "") + problems[i];
        return msg;
      }()),
      problems_(std::move(problems)) {}

std::vector<controllers::Target> Mission::target_list() const {
  std::vector<controllers::Target> out;
  for (const MissionTarget& t : targets)
    out.push_back(t.target);
  return out;
}

Mission parse_mission(const std::string& yaml_text, const std::string& source_name,
                      const std::string& base_dir) {
  YamlReader r(source_name);
  const YAML::Node root = detail::parse_yaml(yaml_text, source_name);
  Mission m;
  m.source = source_name;
  if (!r.expect_map(root, "",
                    {"name", "seed", "start", "targets", "world", "ocean", "controller", "sonar",
                     "limits"})) {
    throw MissionError(r.problems());
  }
  m.name =
      r.plain_name(root, "name", "").value_or(std::filesystem::path(source_name).stem().string());
  if (auto s = r.number(root, "seed", "", false, 0, 1.8e19))
    m.seed = static_cast<std::uint64_t>(*s);
  read_start(r, root["start"], m.start);
  read_targets(r, root["targets"], m.targets);
  read_world(r, root["world"], base_dir, m.world);
  read_ocean(r, root["ocean"], m.ocean);
  read_controller(r, root["controller"], base_dir, m.controller);
  detail::read_sonar(r, root["sonar"], "sonar", m.sonar);
  if (const YAML::Node l = root["limits"];
      l.IsDefined() && r.expect_map(l, "limits", {"max_steps"})) {
    if (auto s = r.whole_number(l, "max_steps", "limits", false, 1, 1e8)) m.limits.max_steps = *s;
  }
  auto mark = [&](const YAML::Node& n) {
    return source_name + (n.IsDefined() ? ":" + std::to_string(n.Mark().line + 1) + ":" +
                                              std::to_string(n.Mark().column + 1)
                                        : std::string());
  };
  m.start_at = mark(root["start"]);
  for (std::size_t i = 0; i < m.targets.size(); ++i)
    m.targets_at.push_back(mark(root["targets"][i]));
  for (std::size_t i = 0; i < m.targets.size(); ++i) {
    if (!m.world.bounds.contains(m.targets[i].target.position)) {
      r.problem(root["targets"][i], "targets[" + std::to_string(i) + "].position",
                "lies outside the world bounds");
    }
  }
  if (!m.world.bounds.contains(m.start.position)) {
    r.problem(root["start"], "start.position", "lies outside the world bounds");
  }
  if (!r.problems().empty()) throw MissionError(r.problems());
  return m;
}

Mission load_mission(const std::string& path) {
  return parse_mission(detail::read_text_file(path, "mission file"), path,
                       std::filesystem::path(path).parent_path().string());
}

void check_mission_geometry(const Mission& mission, const maps::WorldMap& world,
                            const sim::Remus100Parameters& vehicle) {
  std::vector<std::string> problems;
  for (std::size_t i = 0; i < mission.targets.size(); ++i) {
    const Vec3& p = mission.targets[i].target.position;
    if (world.static_clearance(p) < 0) {
      const std::string at = i < mission.targets_at.size() ? mission.targets_at[i] : mission.source;
      problems.push_back(at + ": targets[" + std::to_string(i) +
                         "].position lies inside a static obstacle");
    }
  }
  const maps::Capsule hull =
      maps::hull_capsule(mission.start.position, mission.start.pitch, mission.start.heading,
                         vehicle.length, vehicle.diameter);
  if (world.in_collision(hull)) {
    problems.push_back(mission.source +
                       ": start: the hull at the start position touches an obstacle");
  }
  if (!problems.empty()) throw MissionError(problems);
}

}  // namespace auvnav::missions
