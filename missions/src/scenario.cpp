#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <auvnav/maps/geometry.hpp>
#include <auvnav/missions/scenario.hpp>
#include <auvnav/sim/remus100.hpp>
#include <auvnav/sim/rng.hpp>

#include "world_families_impl.hpp"
#include "yaml_reader.hpp"

namespace auvnav::missions {
namespace {

std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

using detail::uniform_in;
using detail::YamlReader;

Vec3 random_unit(sim::Rng& rng) {
  Vec3 v(rng.normal(), rng.normal(), rng.normal());
  return v.norm() > 1e-9 ? Vec3(v.normalized()) : Vec3::UnitX();
}

double segment_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  return (maps::closest_point_on_segment(a, b, p) - p).norm();
}

// The water kept around the start, for static spheres and (start_clear) moving ones at t = 0.
bool clear_of_start(const Mission& m, const Vec3& c, double r, double keep_clear) {
  return (c - m.start.position).norm() >= r + keep_clear + 1.0;
}

// Whether a sphere overlaps the REMUS 100's hull at the start: the check every mission passes
// before it is flown (check_mission_geometry), so such a task could not begin.
bool touches_start_hull(const Mission& m, const Vec3& c, double r) {
  const sim::Remus100Parameters p;
  const maps::Capsule hull =
      maps::hull_capsule(m.start.position, m.start.pitch, m.start.heading, p.length, p.diameter);
  return maps::signed_distance(hull, maps::Sphere{c, r}) <= 0;
}

// Keeps obstacles off the start and the targets, and inside the workspace.
bool placeable(const Mission& m, const Vec3& c, double r, double keep_clear) {
  const maps::Bounds& b = m.world.bounds;
  if (!(c.array() - r >= b.min.array()).all() || !(c.array() + r <= b.max.array()).all())
    return false;
  if (!clear_of_start(m, c, r, keep_clear)) return false;
  for (const MissionTarget& t : m.targets) {
    if ((c - t.target.position).norm() < r + keep_clear + t.target.capture_radius) return false;
  }
  return true;
}

double structure_distance(const Mission& m, const Vec3& p) {
  const double d = maps::structure_distance(m.world.shapes, p);
  return m.world.seabed ? std::min(d, maps::signed_distance(*m.world.seabed, p)) : d;
}

// Shortens a moving sphere's track to the water around its start point that keeps it 0.5 m off
// every structure (it turns around there, as at the workspace's walls). False when too little
// is left.
bool clip_to_structures(const Mission& m, double r, std::shared_ptr<maps::BackAndForth>& track) {
  const Vec3 c = track->position(0.0);
  if (structure_distance(m, c) < r + 0.5) return false;
  const auto reach = [&](const Vec3& end) {
    const Vec3 d = end - c;
    const double len = d.norm();
    double t = 0.0;
    while (t + 0.25 <= len && structure_distance(m, c + (t + 0.25) / len * d) >= r + 0.5)
      t += 0.25;
    return len > 1e-12 ? Vec3(c + t / len * d) : c;
  };
  const Vec3 a = reach(track->a()), b = reach(track->b());
  if ((b - a).norm() < 2.0) return false;
  // The phase is re-measured so that the sphere still begins at c, heading the same way.
  const double along = (c - a).norm() / (b - a).norm();
  const bool outward = track->velocity(0.0).dot(b - a) >= 0;
  track = std::make_shared<maps::BackAndForth>(
      a, b, track->speed(), std::fmod(outward ? 0.5 * along : 1.0 - 0.5 * along, 1.0));
  return true;
}

// A point on one of the straight legs, between 35 % and 65 % of its length, plus a small offset.
Vec3 point_on_legs(const Mission& m, sim::Rng& rng, double offset) {
  const int leg = static_cast<int>(rng.uniform() * static_cast<double>(m.targets.size()));
  const Vec3 a =
      leg == 0 ? m.start.position : m.targets[static_cast<std::size_t>(leg - 1)].target.position;
  const Vec3 b = m.targets[static_cast<std::size_t>(leg)].target.position;
  return a + rng.uniform(0.35, 0.65) * (b - a) + offset * random_unit(rng);
}

}  // namespace

namespace {

Mission draw_task(const ScenarioFamily& f, int index);

}  // namespace

// Task k as drawn from stream k of the seed; when its structures find no place (legs too short
// for a wall clear of the targets, say), it is drawn again from a redraw stream of that seed,
// up to kTaskRedraws times, so that every index of a suite whose settings can be met is a task.
// A draw that succeeds the first time is never redrawn: suites' tasks stay what they were.
Mission generate_mission(const ScenarioFamily& f, int index) {
  if (!f.missions.empty()) return f.missions.at(static_cast<std::size_t>(index));
  if (!f.mix.empty()) return draw_task(f, index);
  constexpr int kTaskRedraws = 20;
  try {
    return draw_task(f, index);
  } catch (const MissionError& first) {
    ScenarioFamily again = f;
    for (int redraw = 1; redraw <= kTaskRedraws; ++redraw) {
      again.seed =
          sim::stream_seed(f.seed, sim::RngStream::kTaskRedraw, static_cast<std::uint64_t>(redraw));
      try {
        return draw_task(again, index);
      } catch (const MissionError&) {
        // this redraw did not fit either: the next one
      }
    }
    throw MissionError({first.problems().front() + " (and in " + std::to_string(kTaskRedraws) +
                        " redraws of the task)"});
  }
}

namespace {

Mission draw_task(const ScenarioFamily& f, int index) {
  if (!f.mix.empty()) {
    const auto n = static_cast<int>(f.mix.size());
    ScenarioFamily member = f.mix[static_cast<std::size_t>(index % n)];
    member.seed = sim::mix_seed(f.seed, static_cast<std::uint64_t>(index % n));
    Mission m = generate_mission(member, index / n);
    m.name = f.name + "/" + std::to_string(index) + " (" + member.name + ")";
    m.source = f.source + "#" + std::to_string(index);
    return m;
  }
  sim::Rng rng(sim::mix_seed(f.seed, static_cast<std::uint64_t>(index)));
  Mission m = f.base;
  m.name = f.name + "/" + std::to_string(index);
  m.source = f.source + "#" + std::to_string(index);
  m.seed = sim::mix_seed(sim::salted(f.seed, sim::RngStream::kMissionSeed),
                         static_cast<std::uint64_t>(index));
  m.start.position = f.start_position;
  m.start.heading = sim::deg_to_rad(f.start_heading_deg.draw(rng));
  m.start.speed = f.start_speed;
  m.targets.clear();
  m.world.shapes.clear();
  m.world.moving.clear();
  if (f.families.harbour.enabled) detail::add_harbour(f, index, m);
  Vec3 from = f.start_position;
  for (int i = 0; i < f.target_count && !f.families.harbour.enabled; ++i) {
    Vec3 p = uniform_in(f.target_box, rng);
    for (int tries = 0; tries < 100 && (p - from).norm() < f.min_leg_length; ++tries) {
      p = uniform_in(f.target_box, rng);
    }
    MissionTarget t;
    t.target.position = p;
    t.target.capture_radius = f.capture_radius;
    m.targets.push_back(t);
    from = p;
  }
  // The seabed first: it sets the targets' depths, which the other families' legs then follow.
  if (f.families.seabed.enabled) detail::add_seabed(f, index, m);
  detail::add_world_families(f, index, m);
  for (int i = 0; i < f.static_spheres; ++i) {
    const double r = f.static_radius.draw(rng);
    Vec3 c;
    for (int tries = 0; tries < 200; ++tries) {
      c = i < f.static_on_path ? point_on_legs(m, rng, 0.0) : uniform_in(m.world.bounds, rng);
      if (placeable(m, c, r, f.keep_clear)) break;
    }
    if (placeable(m, c, r, f.keep_clear)) m.world.shapes.push_back(maps::Sphere{c, r});
  }
  for (int i = 0; i < f.moving_spheres; ++i) {
    const double r = f.moving_radius.draw(rng);
    const double speed = f.moving_speed.draw(rng);
    for (int tries = 0; tries < 200; ++tries) {
      const Vec3 c =
          i < f.moving_across_path ? point_on_legs(m, rng, 0.0) : uniform_in(m.world.bounds, rng);
      if (!placeable(m, c, r, f.keep_clear)) continue;
      try {
        auto track = std::make_shared<maps::BackAndForth>(maps::back_and_forth_within(
            m.world.bounds, c, random_unit(rng), r, speed, rng.uniform()));
        if (f.families.any() && !clip_to_structures(m, r, track)) continue;
        if (f.moving_start_clear && !clear_of_start(m, track->position(0.0), r, f.keep_clear))
          continue;
        // Without start_clear a sphere may start near the vehicle, never on its hull.
        if (touches_start_hull(m, track->position(0.0), r)) continue;
        m.world.moving.push_back({r, track});
        break;
      } catch (const std::invalid_argument&) {
        // the sphere does not fit at this point; draw another
      }
    }
  }
  const double current = f.current_speed.draw(rng);
  const double direction = rng.uniform(-sim::kPi, sim::kPi);
  m.ocean.current_mean += Vec3(current * std::cos(direction), current * std::sin(direction), 0.0);
  return m;
}

}  // namespace

namespace {

// Whether the segment passes within 0.1 m of the shape, sampled every 5 cm: thinner than any
// shape the generator or a mission file makes.
bool segment_touches(const maps::Shape& s, const Vec3& a, const Vec3& b) {
  return !maps::holds_along(a, b, 0.05,
                            [&](const Vec3& q) { return maps::signed_distance(s, q) >= 0.1; });
}

}  // namespace

bool straight_line_blocked(const Mission& m) {
  Vec3 a = m.start.position;
  for (const MissionTarget& t : m.targets) {
    const Vec3 b = t.target.position;
    for (const maps::Shape& s : m.world.shapes) {
      if (const auto* sp = std::get_if<maps::Sphere>(&s)) {
        if (segment_distance(a, b, sp->center) < sp->radius + 0.1) return true;
      } else if (segment_touches(s, a, b)) {
        return true;
      }
    }
    for (const maps::MovingSphere& ms : m.world.moving) {
      if (segment_distance(a, b, ms.motion->position(0.0)) < ms.radius + 0.1) return true;
    }
    if (m.world.seabed && !maps::holds_along(a, b, 0.05, [&](const Vec3& q) {
          return maps::signed_distance(*m.world.seabed, q) >= 0.1;
        }))
      return true;
    a = b;
  }
  return false;
}

int count_blocked_lines(const ScenarioFamily& family) {
  int n = 0;
  for (int i = 0; i < family.episodes; ++i)
    n += straight_line_blocked(generate_mission(family, i));
  return n;
}

namespace {

// Settings a generator cannot meet, refused rather than generated anyway: a target box upside
// down, legs longer than the box allows (min_leg_length 1000 in a 60 m box gave 16 m legs), more
// spheres on the path than there are.
void check_targets_and_counts(detail::YamlReader& r, const YAML::Node& g, const ScenarioFamily& f) {
  const YAML::Node t = g["targets"];
  const Vec3 lo = f.target_box.min, hi = f.target_box.max;
  if ((lo.array() > hi.array()).any())
    r.problem(t, "generate.targets", "min must not exceed max on any axis");
  const Vec3 far = (f.start_position - lo).cwiseAbs().cwiseMax((f.start_position - hi).cwiseAbs());
  const double reach = f.target_count > 1 ? std::min(far.norm(), (hi - lo).norm()) : far.norm();
  if (!f.families.harbour.enabled && f.min_leg_length > reach)
    r.problem(t["min_leg_length"], "generate.targets.min_leg_length",
              number_text(f.min_leg_length) + " m cannot be met: no two points of the legs are " +
                  "farther apart than " + number_text(reach) + " m (the target box and the start)");
  if (f.static_on_path > f.static_spheres)
    r.problem(g["static_spheres"], "generate.static_spheres.on_path",
              "more on the path than count (" + std::to_string(f.static_spheres) + ")");
  if (f.moving_across_path > f.moving_spheres)
    r.problem(g["moving_spheres"], "generate.moving_spheres.across_path",
              "more across the path than count (" + std::to_string(f.moving_spheres) + ")");
}

}  // namespace

namespace {

// A suite file of suites: name, episodes, seed and the member files (relative to the file).
ScenarioFamily parse_mix(YamlReader& r, const YAML::Node& root, ScenarioFamily f,
                         const std::string& base_dir) {
  f.name =
      r.plain_name(root, "suite", "").value_or(std::filesystem::path(f.source).stem().string());
  if (auto n = r.whole_number(root, "episodes", "", true, 1, 1e7)) f.episodes = *n;
  if (auto s = r.number(root, "seed", "", false, 0, 1.8e19))
    f.seed = static_cast<std::uint64_t>(*s);
  for (const char* k : {"template", "generate"})
    if (root[k].IsDefined())
      r.problem(root[k], k, "a mix takes its missions from its member suites: remove it");
  // Members are plain suites: a mix within a mix (or a mix that names itself) is refused here
  // before it is read.
  thread_local bool reading_members = false;
  const YAML::Node list = root["mix"];
  if (reading_members) {
    r.problem(list, "mix", "a member of a mix is itself a mix; list its members instead");
  } else if (!list.IsSequence() || list.size() == 0) {
    r.problem(list, "mix", "expected a list of suite files");
  } else {
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string key = "mix[" + std::to_string(i) + "]";
      if (!list[i].IsScalar()) {
        r.problem(list[i], key, "expected a suite file");
        continue;
      }
      const std::string file = (std::filesystem::path(base_dir) / list[i].Scalar()).string();
      reading_members = true;
      try {
        f.mix.push_back(load_suite(file));
      } catch (const std::exception& e) {
        r.problem(list[i], key, e.what());
      }
      reading_members = false;
    }
  }
  if (!r.problems().empty()) throw MissionError(r.problems());
  return f;
}

}  // namespace

ScenarioFamily parse_suite(const std::string& yaml_text, const std::string& source_name,
                           const std::string& base_dir) {
  YamlReader r(source_name);
  const YAML::Node root = detail::parse_yaml(yaml_text, source_name);
  ScenarioFamily f;
  f.source = source_name;
  if (!r.expect_map(root, "", {"suite", "episodes", "seed", "template", "generate", "mix"})) {
    throw MissionError(r.problems());
  }
  if (root["mix"].IsDefined()) return parse_mix(r, root, f, base_dir);
  f.name =
      r.plain_name(root, "suite", "").value_or(std::filesystem::path(source_name).stem().string());
  if (auto n = r.whole_number(root, "episodes", "", true, 1, 1e7)) f.episodes = *n;
  if (auto s = r.number(root, "seed", "", false, 0, 1.8e19))
    f.seed = static_cast<std::uint64_t>(*s);
  // The template is a mission without targets: reuse the mission reader with a placeholder.
  YAML::Node tmpl = root["template"].IsDefined() ? YAML::Clone(root["template"])
                                                 : YAML::Node(YAML::NodeType::Map);
  if (!tmpl.IsMap()) {
    r.problem(root["template"], "template", "expected a mission without start and targets");
  } else {
    for (const char* k : {"start", "targets", "name", "seed"}) {
      if (tmpl[k].IsDefined())
        r.problem(tmpl[k], std::string("template.") + k, "set by the generator: remove it");
    }
    // The sonar is read from the file's own nodes, so that its problems name the file's lines
    // (the re-emitted template has lines of its own); it goes to every task with the template.
    std::optional<maps::SonarSpec> sonar;
    if (root["template"].IsDefined())
      detail::read_sonar(r, root["template"]["sonar"], "template.sonar", sonar);
    tmpl.remove("sonar");
    YAML::Node placeholder;
    placeholder["position"] = std::vector<double>{0, 0, 0};
    tmpl["targets"].push_back(placeholder);
    try {
      YAML::Emitter e;
      e << tmpl;
      f.base = parse_mission(e.c_str(), source_name + " (template)", base_dir);
      f.base.sonar = sonar;
    } catch (const MissionError& e) {
      for (const std::string& p : e.problems())
        r.problems().push_back(p);
    }
  }
  const YAML::Node g = root["generate"];
  if (!g.IsDefined()) r.problem(root, "generate", "missing");
  if (g.IsDefined() &&
      r.expect_map(g, "generate",
                   {"start", "targets", "static_spheres", "moving_spheres", "current", "walls",
                    "pillars", "boxes", "harbour", "seabed"})) {
    auto range = [&](const YAML::Node& n, const char* key, const std::string& path, Range& out) {
      if (auto v = r.numbers(n, key, path, 2, false)) {
        if ((*v)[1] < (*v)[0])
          r.problem(n[key], detail::join(path, key), "expected [low, high] with low <= high");
        else
          out = {(*v)[0], (*v)[1]};
      }
    };
    if (const YAML::Node s = g["start"];
        s.IsDefined() && r.expect_map(s, "generate.start", {"position", "heading_deg", "speed"})) {
      if (auto p = r.vec3(s, "position", "generate.start", false)) f.start_position = *p;
      range(s, "heading_deg", "generate.start", f.start_heading_deg);
      if (auto v = r.number(s, "speed", "generate.start", false, 0, 2.5)) f.start_speed = *v;
    }
    if (const YAML::Node t = g["targets"];
        t.IsDefined() &&
        r.expect_map(t, "generate.targets",
                     {"count", "min", "max", "min_leg_length", "capture_radius"})) {
      if (auto n = r.whole_number(t, "count", "generate.targets", false, 1, 1000))
        f.target_count = *n;
      const auto lo = r.vec3(t, "min", "generate.targets", false),
                 hi = r.vec3(t, "max", "generate.targets", false);
      if (lo && hi) f.target_box = {*lo, *hi};
      if (auto v = r.number(t, "min_leg_length", "generate.targets", false, 0, 1e4))
        f.min_leg_length = *v;
      if (auto v = r.number(t, "capture_radius", "generate.targets", false, 0.1, 100))
        f.capture_radius = *v;
    }
    if (const YAML::Node s = g["static_spheres"];
        s.IsDefined() &&
        r.expect_map(s, "generate.static_spheres", {"count", "on_path", "radius", "keep_clear"})) {
      if (auto n = r.whole_number(s, "count", "generate.static_spheres", false, 0, 1e4))
        f.static_spheres = *n;
      if (auto n = r.whole_number(s, "on_path", "generate.static_spheres", false, 0, 1e4))
        f.static_on_path = *n;
      range(s, "radius", "generate.static_spheres", f.static_radius);
      if (auto v = r.number(s, "keep_clear", "generate.static_spheres", false, 0, 100))
        f.keep_clear = *v;
    }
    if (const YAML::Node s = g["moving_spheres"];
        s.IsDefined() && r.expect_map(s, "generate.moving_spheres",
                                      {"count", "across_path", "radius", "speed", "start_clear"})) {
      if (auto n = r.whole_number(s, "count", "generate.moving_spheres", false, 0, 1e4))
        f.moving_spheres = *n;
      if (auto n = r.whole_number(s, "across_path", "generate.moving_spheres", false, 0, 1e4))
        f.moving_across_path = *n;
      range(s, "radius", "generate.moving_spheres", f.moving_radius);
      range(s, "speed", "generate.moving_spheres", f.moving_speed);
      if (auto v = r.flag(s, "start_clear", "generate.moving_spheres")) f.moving_start_clear = *v;
    }
    if (const YAML::Node c = g["current"];
        c.IsDefined() && r.expect_map(c, "generate.current", {"speed"})) {
      range(c, "speed", "generate.current", f.current_speed);
    }
    detail::parse_world_families(r, g, f.base.world.bounds, f.families);
    check_targets_and_counts(r, g, f);
    const SeabedFamily& bed = f.families.seabed;
    if (bed.enabled && bed.target_altitude.lo < f.capture_radius + 0.5) {
      r.problem(g["seabed"], "generate.seabed.target_altitude",
                "its low end must be at least the capture radius plus 0.5 m (" +
                    number_text(f.capture_radius + 0.5) +
                    " m), or a target's capture sphere reaches into the bottom");
    }
  }
  if (!r.problems().empty()) throw MissionError(r.problems());
  return f;
}

Mission load_mission_or_task(const std::string& spec) {
  const std::size_t hash = spec.rfind('#');
  if (hash == std::string::npos || hash + 1 == spec.size() ||
      spec.find_first_not_of("0123456789", hash + 1) != std::string::npos)
    return load_mission(spec);
  const std::string file = spec.substr(0, hash);
  const ScenarioFamily f = load_suite(file);
  const std::string digits = spec.substr(hash + 1);
  const long long k = digits.size() <= 9 ? std::stoll(digits) : -1;
  if (k < 0 || k >= f.episodes)
    throw MissionError({spec + ": task " + digits + " is not one of the suite's " +
                        std::to_string(f.episodes) + " (0 to " + std::to_string(f.episodes - 1) +
                        ")"});
  return generate_mission(f, static_cast<int>(k));
}

ScenarioFamily suite_of_missions(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const std::string& p : paths) {
    if (!std::filesystem::is_directory(p)) {
      files.push_back(p);  // a mission file or SUITE.yaml#K
      continue;
    }
    std::vector<std::string> in_folder;
    for (const auto& entry : std::filesystem::directory_iterator(p)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml"))
        in_folder.push_back(entry.path().string());
    }
    if (in_folder.empty()) throw MissionError({p + ": no mission files (*.yaml) in this folder"});
    std::sort(in_folder.begin(), in_folder.end());
    files.insert(files.end(), in_folder.begin(), in_folder.end());
  }
  if (files.empty()) throw MissionError({"--missions: no mission files given"});
  ScenarioFamily f;
  std::vector<std::string> problems;
  for (const std::string& file : files) {
    try {
      f.missions.push_back(load_mission_or_task(file));
    } catch (const MissionError& e) {
      problems.insert(problems.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!problems.empty()) throw MissionError(problems);
  const std::filesystem::path first(paths.front());
  f.name = paths.size() == 1 ? (first.has_filename() ? first : first.parent_path()).stem().string()
                             : "missions";
  f.source = paths.size() == 1 ? paths.front() : std::to_string(paths.size()) + " paths";
  f.episodes = static_cast<int>(f.missions.size());
  f.seed = 0;
  return f;
}

ScenarioFamily load_suite(const std::string& path) {
  return parse_suite(detail::read_text_file(path, "suite file"), path,
                     std::filesystem::path(path).parent_path().string());
}

}  // namespace auvnav::missions
