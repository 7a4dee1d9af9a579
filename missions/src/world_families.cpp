// The world families of the suite generator (walls, pillars and pipes, boxes, harbours). Every
// family draws from its own stream of the task, after the paper's spheres have drawn theirs.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "world_families_impl.hpp"

namespace auvnav::missions::detail {
namespace {

using maps::Box;
using maps::Cylinder;
using maps::Shape;

[[noreturn]] void cannot(const ScenarioFamily& f, int index, const std::string& key,
                         const std::string& why) {
  throw MissionError({f.source + ": " + key + ": task " + std::to_string(index) + ": " + why});
}

// Unit horizontal direction of a leg, or of the start heading for a (nearly) vertical leg.
Vec3 horizontal_direction(const Vec3& a, const Vec3& b, double fallback_heading) {
  const Vec3 d(b.x() - a.x(), b.y() - a.y(), 0.0);
  if (d.norm() > 1.0) return d.normalized();
  return {std::cos(fallback_heading), std::sin(fallback_heading), 0.0};
}

// Parameters t along the horizontal line p + t d (d unit, horizontal) where it leaves the
// workspace's horizontal rectangle.
std::pair<double, double> span_in_bounds(const maps::Bounds& b, const Vec3& p, const Vec3& d) {
  double lo = -1e18, hi = 1e18;
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) continue;
    const double t0 = (b.min[axis] - p[axis]) / d[axis], t1 = (b.max[axis] - p[axis]) / d[axis];
    lo = std::max(lo, std::min(t0, t1));
    hi = std::min(hi, std::max(t0, t1));
  }
  return {lo, hi};
}

// A vertical slab of the wall through `p` with tangent `t` (horizontal), from t0 to t1 along it
// and from z0 to z1 in depth.
Box slab(const Vec3& p, const Vec3& t, double yaw, double thickness, double t0, double t1,
         double z0, double z1) {
  Box b;
  b.center = p + 0.5 * (t0 + t1) * t;
  b.center.z() = 0.5 * (z0 + z1);
  b.half_extents = Vec3(0.5 * thickness, 0.5 * (t1 - t0), 0.5 * (z1 - z0));
  b.yaw = yaw;
  return b;
}

bool clear_of(const Mission& m, const Shape& s, double keep_clear) {
  if (maps::signed_distance(s, m.start.position) < keep_clear + 1.0) return false;
  for (const MissionTarget& t : m.targets) {
    if (maps::signed_distance(s, t.target.position) < keep_clear + t.target.capture_radius)
      return false;
  }
  return true;
}

// The pieces of one wall across the leg at `p` (normal n, tangent t): a door (full height) or a
// window (an opening bounded above and below), at lateral offset `offset` from p.
std::vector<Shape> wall_pieces(const maps::Bounds& bounds, const Vec3& p, const Vec3& n,
                               double thickness, double offset, double width, double height,
                               double window_z, bool window) {
  const Vec3 t(-n.y(), n.x(), 0.0);
  const double yaw = std::atan2(n.y(), n.x());
  const auto [lo, hi] = span_in_bounds(bounds, p, t);
  // One metre beyond the workspace on every side, so that nothing flies around the ends.
  const double z0 = bounds.min.z() - 1.0, z1 = bounds.max.z() + 1.0;
  const double a = offset - 0.5 * width, b = offset + 0.5 * width;
  std::vector<Shape> out{slab(p, t, yaw, thickness, lo - 1.0, a, z0, z1),
                         slab(p, t, yaw, thickness, b, hi + 1.0, z0, z1)};
  if (window) {
    out.push_back(slab(p, t, yaw, thickness, a, b, z0, window_z - 0.5 * height));
    out.push_back(slab(p, t, yaw, thickness, a, b, window_z + 0.5 * height, z1));
  }
  return out;
}

void add_walls(const ScenarioFamily& f, int index, Mission& m) {
  const WallsFamily& w = f.families.walls;
  if (w.count <= 0) return;
  sim::Rng rng(sim::mix_seed(sim::salted(f.seed, sim::RngStream::kWallsFamily),
                             static_cast<std::uint64_t>(index)));
  // Every wall crosses the first leg, parallel to the others: crossing walls could close a region.
  const Vec3 a = leg_start(m, 0), b = m.targets[0].target.position;
  const Vec3 n = horizontal_direction(a, b, m.start.heading);
  const maps::Bounds& bounds = m.world.bounds;
  for (int i = 0; i < w.count; ++i) {
    bool placed = false;
    for (int tries = 0; tries < 100 && !placed; ++tries) {
      const double slot = (i + rng.uniform(0.6, 1.4)) / (w.count + 1);
      const Vec3 p = a + std::clamp(slot, 0.2, 0.8) * (b - a);
      const Vec3 t(-n.y(), n.x(), 0.0);
      const auto [lo, hi] = span_in_bounds(bounds, p, t);
      const double width = w.opening_width.draw(rng), height = w.opening_height.draw(rng);
      double offset = (rng.uniform() < 0.5 ? -1.0 : 1.0) * w.opening_offset.draw(rng);
      if (offset - 0.5 * width < lo + 1.0 || offset + 0.5 * width > hi - 1.0) offset = -offset;
      if (offset - 0.5 * width < lo + 1.0 || offset + 0.5 * width > hi - 1.0) continue;
      const bool window = w.opening == WallsFamily::Opening::window ||
                          (w.opening == WallsFamily::Opening::either && rng.uniform() < 0.5);
      const double zmin = bounds.min.z() + 0.5 * height + 1.0,
                   zmax = bounds.max.z() - 0.5 * height - 1.0;
      if (window && zmax < zmin) continue;
      const double dz = (rng.uniform() < 0.5 ? -1.0 : 1.0) * w.window_depth_offset.draw(rng);
      const double window_z = window ? std::clamp(p.z() + dz, zmin, zmax) : 0.0;
      const std::vector<Shape> pieces =
          wall_pieces(bounds, p, n, w.thickness.draw(rng), offset, width, height, window_z, window);
      if (!std::all_of(pieces.begin(), pieces.end(),
                       [&](const Shape& s) { return clear_of(m, s, f.keep_clear); }))
        continue;
      m.world.shapes.insert(m.world.shapes.end(), pieces.begin(), pieces.end());
      placed = true;
    }
    if (!placed)
      cannot(f, index, "generate.walls",
             "no place for wall " + std::to_string(i) +
                 " clear of the start and the targets (longer legs, "
                 "a smaller keep_clear or fewer walls)");
  }
}

double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

Cylinder pillar_at(const maps::Bounds& bounds, double x, double y, double radius) {
  Cylinder c;
  c.center = Vec3(x, y, 0.5 * (bounds.min.z() + bounds.max.z()));
  c.axis = Vec3::UnitZ();
  c.radius = radius;
  c.half_length = 0.5 * (bounds.max.z() - bounds.min.z()) + 1.0;
  return c;
}

void add_pillars(const ScenarioFamily& f, int index, Mission& m) {
  const PillarsFamily& pf = f.families.pillars;
  if (pf.count <= 0 && pf.pipes <= 0) return;
  sim::Rng rng(sim::mix_seed(sim::salted(f.seed, sim::RngStream::kPillarsFamily),
                             static_cast<std::uint64_t>(index)));
  const maps::Bounds& bounds = m.world.bounds;
  std::vector<Cylinder> placed;
  for (int i = 0; i < pf.count; ++i) {
    const double r = pf.radius.draw(rng);
    bool ok = false;
    for (int tries = 0; tries < 1000 && !ok; ++tries) {
      // A pile that finds no room on a leg in 500 draws goes anywhere (a nearly vertical leg
      // has no room for a full-height pile clear of its ends).
      Vec3 c = i < pf.on_path && tries < 500
                   ? point_on_a_leg(m, rng, 0.2, 0.8)
                   : Vec3(rng.uniform(bounds.min.x() + r, bounds.max.x() - r),
                          rng.uniform(bounds.min.y() + r, bounds.max.y() - r), 0.0);
      const Cylinder pillar = pillar_at(bounds, c.x(), c.y(), r);
      ok = clear_of(m, pillar, f.keep_clear) &&
           std::all_of(placed.begin(), placed.end(), [&](const Cylinder& o) {
             return horizontal_distance(o.center, pillar.center) >= o.radius + r + pf.min_gap;
           });
      if (ok) placed.push_back(pillar);
    }
    if (!ok)
      cannot(f, index, "generate.pillars.count",
             "pillar " + std::to_string(i) + " does not fit " + std::to_string(pf.min_gap) +
                 " m from the others and clear of the start and targets: fewer pillars, a "
                 "smaller min_gap or radius");
  }
  m.world.shapes.insert(m.world.shapes.end(), placed.begin(), placed.end());
  for (int i = 0; i < pf.pipes; ++i) {
    const double r = pf.pipe_radius.draw(rng);
    bool ok = false;
    for (int tries = 0; tries < 200 && !ok; ++tries) {
      const auto leg =
          static_cast<std::size_t>(rng.uniform() * static_cast<double>(m.targets.size()));
      const Vec3 a = leg_start(m, leg), b = m.targets[leg].target.position;
      const Vec3 p = a + rng.uniform(0.3, 0.7) * (b - a);
      const Vec3 n = horizontal_direction(a, b, m.start.heading);
      const Vec3 t(-n.y(), n.x(), 0.0);
      const auto [lo, hi] = span_in_bounds(bounds, p, t);
      Cylinder pipe;
      pipe.center = p + 0.5 * (lo + hi) * t;
      pipe.axis = t;
      pipe.radius = r;
      pipe.half_length = 0.5 * (hi - lo) + 1.0;
      ok = clear_of(m, pipe, f.keep_clear);
      if (ok) m.world.shapes.push_back(pipe);
    }
    if (!ok)
      cannot(f, index, "generate.pillars.pipes",
             "no place for pipe " + std::to_string(i) + " clear of the start and the targets");
  }
}

void add_boxes(const ScenarioFamily& f, int index, Mission& m) {
  const BoxesFamily& bf = f.families.boxes;
  if (bf.count <= 0) return;
  sim::Rng rng(sim::mix_seed(sim::salted(f.seed, sim::RngStream::kBoxesFamily),
                             static_cast<std::uint64_t>(index)));
  for (int i = 0; i < bf.count; ++i) {
    Box box;
    box.half_extents = 0.5 * Vec3(bf.length.draw(rng), bf.width.draw(rng), bf.height.draw(rng));
    box.yaw = rng.uniform(-sim::kPi, sim::kPi);
    bool ok = false;
    for (int tries = 0; tries < 500 && !ok; ++tries) {
      box.center =
          i < bf.on_path ? point_on_a_leg(m, rng, 0.3, 0.7) : uniform_in(m.world.bounds, rng);
      const maps::Bounds bb = maps::bounding_box(box);
      ok = (bb.min.array() >= m.world.bounds.min.array()).all() &&
           (bb.max.array() <= m.world.bounds.max.array()).all() && clear_of(m, box, f.keep_clear);
    }
    if (!ok)
      cannot(f, index, "generate.boxes.count",
             "box " + std::to_string(i) + " does not fit clear of the start and the targets");
    m.world.shapes.push_back(box);
  }
}

}  // namespace

Vec3 uniform_in(const maps::Bounds& b, sim::Rng& rng) {
  return {rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()),
          rng.uniform(b.min.z(), b.max.z())};
}

Vec3 point_on_a_leg(const Mission& m, sim::Rng& rng, double from, double to) {
  const auto leg = static_cast<std::size_t>(rng.uniform() * static_cast<double>(m.targets.size()));
  const Vec3 a = leg_start(m, leg), b = m.targets[leg].target.position;
  return a + rng.uniform(from, to) * (b - a);
}

void add_world_families(const ScenarioFamily& f, int index, Mission& m) {
  add_walls(f, index, m);
  add_pillars(f, index, m);
  add_boxes(f, index, m);
}

// The harbour's structures, then its targets inside the basin (they replace the target box).
void add_harbour(const ScenarioFamily& f, int index, Mission& m) {
  sim::Rng rng(sim::mix_seed(sim::salted(f.seed, sim::RngStream::kHarbourFamily),
                             static_cast<std::uint64_t>(index)));
  // A layout whose basin cannot take the targets is drawn again.
  for (int layout = 0; layout < 20; ++layout) {
    if (try_harbour(f, index, rng, m)) return;
  }
  cannot(f, index, "generate.harbour",
         "no layout in 20 has room for " + std::to_string(f.target_count) +
             " targets inside the basin, clear of its structures and min_leg_length apart");
}

bool try_harbour(const ScenarioFamily& f, int index, sim::Rng& rng, Mission& m) {
  const HarbourFamily& h = f.families.harbour;
  const maps::Bounds& bounds = m.world.bounds;
  const Vec3 start = m.start.position;
  // The harbour's axis: a horizontal direction along which the basin fits in the workspace.
  Vec3 n = Vec3::UnitX();
  double d_break = 0, d_quay = 0;
  bool fits = false;
  for (int tries = 0; tries < 200 && !fits; ++tries) {
    const double yaw = rng.uniform(-sim::kPi, sim::kPi);
    n = Vec3(std::cos(yaw), std::sin(yaw), 0.0);
    d_break = h.breakwater_distance.draw(rng);
    d_quay = d_break + h.basin_depth.draw(rng);
    fits = span_in_bounds(bounds, start, n).second > d_quay + 3.0;
  }
  if (!fits)
    cannot(f, index, "generate.harbour.basin_depth",
           "the breakwater and the basin do not fit in the workspace in any direction from the "
           "start: a larger workspace or a shallower basin");
  const Vec3 t(-n.y(), n.x(), 0.0);
  const double yaw = std::atan2(n.y(), n.x());
  const Vec3 breakwater = start + d_break * n;
  const auto [lo, hi] = span_in_bounds(bounds, breakwater, t);
  const double width = h.entrance_width.draw(rng);
  double offset = (rng.uniform() < 0.5 ? -1.0 : 1.0) * h.entrance_offset.draw(rng);
  if (offset - 0.5 * width < lo + 2.0 || offset + 0.5 * width > hi - 2.0) offset = -offset;
  std::vector<Shape> shapes =
      wall_pieces(bounds, breakwater, n, 2.0, offset, width, 0.0, 0.0, /*window=*/false);
  const Vec3 quay = start + (d_quay + 1.5) * n;
  const auto [qlo, qhi] = span_in_bounds(bounds, quay, t);
  shapes.push_back(
      slab(quay, t, yaw, 3.0, qlo - 1.0, qhi + 1.0, bounds.min.z() - 1.0, bounds.max.z() + 1.0));
  // Piers: rows of pillars from the quay toward the breakwater, spread across the basin; a hull
  // moored beside each of the first `hulls` piers, its keel 3 m below the top of the workspace.
  const double span = std::min(hi, qhi) - std::max(lo, qlo);
  for (int p = 0; p < h.piers; ++p) {
    const double lateral = std::max(lo, qlo) + span * (p + rng.uniform(0.7, 1.3)) / (h.piers + 1);
    for (int k = 0; k < h.pillars_per_pier; ++k) {
      const Vec3 c = start + (d_quay - 2.0 - 4.0 * k) * n + lateral * t;
      shapes.push_back(pillar_at(bounds, c.x(), c.y(), h.pillar_radius));
    }
    if (p < h.hulls) {
      Box hull;
      const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
      hull.center =
          start + (d_quay - 2.0 - 2.0 * h.pillars_per_pier) * n + (lateral + 3.5 * side) * t;
      hull.half_extents = Vec3(0.5 * rng.uniform(8, 12), 1.5, 1.5);
      hull.center.z() = bounds.min.z() + hull.half_extents.z();
      hull.yaw = yaw;
      shapes.push_back(hull);
    }
  }
  // Targets inside the basin, clear of every structure.
  m.targets.clear();
  Vec3 from = start;
  for (int i = 0; i < f.target_count; ++i) {
    bool ok = false;
    Vec3 p;
    for (int tries = 0; tries < 500 && !ok; ++tries) {
      const double along = rng.uniform(d_break + 5.0, d_quay - 4.0);
      const double across = rng.uniform(std::max(lo, qlo) + 4.0, std::min(hi, qhi) - 4.0);
      p = start + along * n + across * t;
      p.z() = rng.uniform(f.target_box.min.z(), f.target_box.max.z());
      ok = (p - from).norm() >= f.min_leg_length &&
           std::all_of(shapes.begin(), shapes.end(), [&](const Shape& s) {
             return maps::signed_distance(s, p) >= f.keep_clear + f.capture_radius;
           });
    }
    if (!ok) return false;
    MissionTarget target;
    target.target.position = p;
    target.target.capture_radius = f.capture_radius;
    m.targets.push_back(target);
    from = p;
  }
  m.world.shapes.insert(m.world.shapes.end(), shapes.begin(), shapes.end());
  return true;
}

}  // namespace auvnav::missions::detail

namespace auvnav::missions::detail {
namespace {

struct FamilyReader {
  YamlReader& r;
  const YAML::Node& node;
  std::string path;

  void range(const char* key, Range& out, double lo, double hi) {
    if (auto v = r.numbers(node, key, path, 2, false)) {
      if ((*v)[1] < (*v)[0] || (*v)[0] < lo || (*v)[1] > hi)
        r.problem(node[key], join(path, key),
                  "expected [low, high] with " + number_text(lo) +
                      " <= low <= high <= " + number_text(hi));
      else
        out = {(*v)[0], (*v)[1]};
    }
  }
  void count(const char* key, int& out, double hi) {
    if (auto n = r.whole_number(node, key, path, false, 0, hi)) out = *n;
  }
  void value(const char* key, double& out, double lo, double hi) {
    if (auto v = r.number(node, key, path, false, lo, hi)) out = *v;
  }
  static std::string number_text(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }
};

// The smallest opening a REMUS 100 passes with a margin: its 1.6 m hull turned across it.
constexpr double kMinOpening = 2.0;

void parse_walls(YamlReader& r, const YAML::Node& n, WallsFamily& w) {
  FamilyReader fr{r, n, "generate.walls"};
  if (!r.expect_map(n, fr.path,
                    {"count", "thickness", "opening", "opening_width", "opening_height",
                     "opening_offset", "window_depth_offset"}))
    return;
  fr.count("count", w.count, 20);
  fr.range("thickness", w.thickness, 0.1, 20);
  fr.range("opening_width", w.opening_width, kMinOpening, 100);
  fr.range("opening_height", w.opening_height, kMinOpening, 100);
  fr.range("opening_offset", w.opening_offset, 0, 1000);
  fr.range("window_depth_offset", w.window_depth_offset, 0, 1000);
  if (auto o = r.text(n, "opening", fr.path, false)) {
    if (*o == "door")
      w.opening = WallsFamily::Opening::door;
    else if (*o == "window")
      w.opening = WallsFamily::Opening::window;
    else if (*o == "either")
      w.opening = WallsFamily::Opening::either;
    else
      r.problem(n["opening"], "generate.walls.opening", "expected door, window or either");
  }
  // The straight line must stay blocked: the opening may not reach it.
  if (w.opening_offset.lo < 0.5 * w.opening_width.hi + 1.0)
    r.problem(n, "generate.walls.opening_offset",
              "its low end (" + FamilyReader::number_text(w.opening_offset.lo) +
                  " m) must be at least half the widest opening plus 1 m (" +
                  FamilyReader::number_text(0.5 * w.opening_width.hi + 1.0) +
                  " m), or the opening may lie on the straight line");
}

void parse_pillars(YamlReader& r, const YAML::Node& n, PillarsFamily& p,
                   const maps::Bounds& bounds) {
  FamilyReader fr{r, n, "generate.pillars"};
  if (!r.expect_map(n, fr.path, {"count", "on_path", "radius", "pipes", "pipe_radius", "min_gap"}))
    return;
  fr.count("count", p.count, 1e4);
  fr.count("on_path", p.on_path, 1e4);
  fr.range("radius", p.radius, 0.05, 50);
  fr.count("pipes", p.pipes, 100);
  fr.range("pipe_radius", p.pipe_radius, 0.05, 20);
  fr.value("min_gap", p.min_gap, kMinOpening, 100);
  if (p.on_path > p.count) r.problem(n, "generate.pillars.on_path", "more than count");
  // Each pillar keeps a disc of radius r + min_gap / 2 to itself; random placement fills at
  // most about half the plane (random sequential adsorption jams near 55 %).
  const double disc = sim::kPi * std::pow(p.radius.hi + 0.5 * p.min_gap, 2);
  const double area = (bounds.max.x() - bounds.min.x()) * (bounds.max.y() - bounds.min.y());
  if (p.count * disc > 0.5 * area)
    r.problem(n["count"], "generate.pillars.count",
              std::to_string(p.count) + " pillars of radius up to " +
                  FamilyReader::number_text(p.radius.hi) + " m, " +
                  FamilyReader::number_text(p.min_gap) + " m apart, need " +
                  FamilyReader::number_text(std::round(p.count * disc)) +
                  " m2, more than half of the workspace's " +
                  FamilyReader::number_text(std::round(area)) + " m2: at most " +
                  std::to_string(static_cast<int>(0.5 * area / disc)) + " fit");
}

void parse_boxes(YamlReader& r, const YAML::Node& n, BoxesFamily& b) {
  FamilyReader fr{r, n, "generate.boxes"};
  if (!r.expect_map(n, fr.path, {"count", "on_path", "length", "width", "height"})) return;
  fr.count("count", b.count, 1e4);
  fr.count("on_path", b.on_path, 1e4);
  fr.range("length", b.length, 0.1, 200);
  fr.range("width", b.width, 0.1, 200);
  fr.range("height", b.height, 0.1, 200);
  if (b.on_path > b.count) r.problem(n, "generate.boxes.on_path", "more than count");
}

void parse_harbour(YamlReader& r, const YAML::Node& n, HarbourFamily& h) {
  FamilyReader fr{r, n, "generate.harbour"};
  if (!r.expect_map(n, fr.path,
                    {"breakwater_distance", "basin_depth", "entrance_width", "entrance_offset",
                     "piers", "pillars_per_pier", "pillar_radius", "hulls"}))
    return;
  h.enabled = true;
  fr.range("breakwater_distance", h.breakwater_distance, 5, 1000);
  fr.range("basin_depth", h.basin_depth, 15, 1000);
  fr.range("entrance_width", h.entrance_width, kMinOpening, 100);
  fr.range("entrance_offset", h.entrance_offset, 0, 1000);
  fr.count("piers", h.piers, 20);
  fr.count("pillars_per_pier", h.pillars_per_pier, 10);
  fr.value("pillar_radius", h.pillar_radius, 0.05, 5);
  fr.count("hulls", h.hulls, 20);
  if (h.hulls > h.piers) r.problem(n, "generate.harbour.hulls", "more hulls than piers");
  if (h.entrance_offset.lo < 0.5 * h.entrance_width.hi + 1.0)
    r.problem(n, "generate.harbour.entrance_offset",
              "its low end must be at least half the widest entrance plus 1 m (" +
                  FamilyReader::number_text(0.5 * h.entrance_width.hi + 1.0) +
                  " m), or the entrance may lie on the straight line");
}

void parse_seabed(YamlReader& r, const YAML::Node& n, SeabedFamily& b, const maps::Bounds& bounds) {
  FamilyReader fr{r, n, "generate.seabed"};
  if (!r.expect_map(
          n, fr.path,
          {"depth", "target_altitude", "ridge_climb", "ridge_slope", "ridge_length",
           "ridge_yaw_deg", "mounds", "mound_height", "mound_width", "rocks", "rock_radius"}))
    return;
  b.enabled = true;
  fr.range("depth", b.depth, -1e4, 1e4);
  fr.range("target_altitude", b.target_altitude, 0.5, 1000);
  fr.range("ridge_climb", b.ridge_climb, 0, 1000);
  fr.range("ridge_slope", b.ridge_slope, 0.01, 3);
  fr.range("ridge_length", b.ridge_length, 1, 1e4);
  fr.range("ridge_yaw_deg", b.ridge_yaw_deg, -80, 80);
  fr.count("mounds", b.mounds, 1000);
  fr.range("mound_height", b.mound_height, 0, 100);
  fr.range("mound_width", b.mound_width, 0.1, 100);
  fr.count("rocks", b.rocks, 1000);
  fr.range("rock_radius", b.rock_radius, 0.1, 50);
  // The targets float above the bottom inside the workspace: the bottom must lie in it with room.
  if (b.depth.hi > bounds.max.z() || b.depth.lo - b.target_altitude.hi < bounds.min.z() + 1.0)
    r.problem(n["depth"].IsDefined() ? n["depth"] : n, "generate.seabed.depth",
              "expected a bottom inside the workspace (z " +
                  FamilyReader::number_text(bounds.min.z()) + " to " +
                  FamilyReader::number_text(bounds.max.z()) +
                  ") with room for the targets' altitude above it");
}

}  // namespace

void parse_world_families(YamlReader& r, const YAML::Node& g, const maps::Bounds& bounds,
                          WorldFamilies& f) {
  if (const YAML::Node n = g["walls"]; n.IsDefined()) parse_walls(r, n, f.walls);
  if (const YAML::Node n = g["pillars"]; n.IsDefined()) parse_pillars(r, n, f.pillars, bounds);
  if (const YAML::Node n = g["boxes"]; n.IsDefined()) parse_boxes(r, n, f.boxes);
  if (const YAML::Node n = g["harbour"]; n.IsDefined()) parse_harbour(r, n, f.harbour);
  if (const YAML::Node n = g["seabed"]; n.IsDefined()) parse_seabed(r, n, f.seabed, bounds);
}

}  // namespace auvnav::missions::detail
