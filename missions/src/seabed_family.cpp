// The seabed family of the suite generator: a ridge across every leg, mounds beside the legs,
// rocks on the ridges' crests, and the targets a drawn altitude above the bottom.
#include <algorithm>
#include <cmath>

#include "world_families_impl.hpp"

namespace auvnav::missions::detail {
namespace {

struct RidgeDraw {
  Vec3 crossing;      // where the straight leg crosses the crest (fraction 0.4-0.6 of the leg)
  maps::Vec2 along;   // unit, the crest's direction
  double length = 0;  // m
  double climb = 0;   // m the crest rises above the straight line
  double slope = 0;   // steepest flank, sets the width from the height
};

// The ridge through the crossing, `height` above the flat bottom.
void set_ridge(maps::SeabedRidge& r, const RidgeDraw& d, double height) {
  const maps::Vec2 c = d.crossing.head<2>();
  r.from = c - 0.5 * d.length * d.along;
  r.to = c + 0.5 * d.length * d.along;
  r.height = std::max(height, 0.1);
}

// The targets `altitude` above the bottom below them.
void float_targets(Mission& m, const maps::Seabed& bed, const std::vector<double>& altitude) {
  for (std::size_t i = 0; i < m.targets.size(); ++i) {
    Vec3& p = m.targets[i].target.position;
    p.z() = bed.depth_at(p.x(), p.y()) - altitude[i];
  }
}

bool try_seabed(const ScenarioFamily& f, sim::Rng& rng, Mission& m) {
  const SeabedFamily& sf = f.families.seabed;
  maps::Seabed bed;
  bed.depth = sf.depth.draw(rng);
  std::vector<double> altitude;
  for (std::size_t i = 0; i < m.targets.size(); ++i)
    altitude.push_back(sf.target_altitude.draw(rng));
  float_targets(m, bed, altitude);
  std::vector<RidgeDraw> draws;
  for (std::size_t leg = 0; leg < m.targets.size(); ++leg) {
    const Vec3 a = leg_start(m, leg), b = m.targets[leg].target.position;
    RidgeDraw d;
    d.crossing = a + rng.uniform(0.4, 0.6) * (b - a);
    const double yaw = std::atan2(b.y() - a.y(), b.x() - a.x()) + 0.5 * sim::kPi +
                       sim::deg_to_rad(sf.ridge_yaw_deg.draw(rng));
    d.along = {std::cos(yaw), std::sin(yaw)};
    d.length = sf.ridge_length.draw(rng);
    d.climb = sf.ridge_climb.draw(rng);
    d.slope = sf.ridge_slope.draw(rng);
    draws.push_back(d);
    bed.ridges.emplace_back();
    set_ridge(bed.ridges.back(), d, bed.depth - d.crossing.z() + d.climb);
    // The width gives the first height its drawn slope and then stays: a width that grew with
    // the height would raise the targets as fast as the crest and never settle.
    bed.ridges.back().width = bed.ridges.back().height * std::exp(-0.5) / d.slope;
  }
  for (int i = 0; i < sf.mounds; ++i) {
    const Vec3 p = point_on_a_leg(m, rng, 0.15, 0.85);
    const double side = rng.uniform(2.0, 10.0) * (rng.uniform() < 0.5 ? -1.0 : 1.0);
    const double heading = rng.uniform(-sim::kPi, sim::kPi);
    bed.mounds.push_back({{p.x() + side * std::cos(heading), p.y() + side * std::sin(heading)},
                          sf.mound_height.draw(rng),
                          sf.mound_width.draw(rng)});
  }
  // A ridge (or mound) raises the targets beside it, and with them the line over its crest: a
  // few rounds bring every crest back to its climb above the line (each round shrinks the error
  // by the ridge's height fraction at the leg's ends). Where the other terms already lift the
  // bottom there higher, the ridge shrinks to nothing and the crest stands higher.
  for (int round = 0; round < 12; ++round) {
    float_targets(m, bed, altitude);
    for (std::size_t leg = 0; leg < draws.size(); ++leg) {
      RidgeDraw& d = draws[leg];
      const Vec3 a = leg_start(m, leg), b = m.targets[leg].target.position;
      const maps::Vec2 ab = (b - a).head<2>();
      const double t =
          ab.squaredNorm() > 1e-9
              ? std::clamp((d.crossing - a).head<2>().dot(ab) / ab.squaredNorm(), 0.0, 1.0)
              : 0.5;
      d.crossing = a + t * (b - a);
      const double crest = bed.depth_at(d.crossing.x(), d.crossing.y());
      const double wanted = d.crossing.z() - d.climb;
      set_ridge(bed.ridges[leg], d, bed.ridges[leg].height + (crest - wanted));
    }
  }
  float_targets(m, bed, altitude);
  for (std::size_t leg = 0; leg < draws.size(); ++leg) {  // settled?
    const RidgeDraw& d = draws[leg];
    const double crest = bed.depth_at(d.crossing.x(), d.crossing.y());
    if (crest > d.crossing.z() - d.climb + 0.05) return false;
  }
  const maps::Bounds& bounds = m.world.bounds;
  for (const MissionTarget& t : m.targets)
    if (t.target.position.z() - t.target.capture_radius < bounds.min.z()) return false;
  if (maps::signed_distance(bed, m.start.position) < f.keep_clear + 1.0) return false;
  // Rocks on the crests, near where the legs cross them, half sunk in the bottom.
  std::vector<maps::Shape> rocks;
  for (int i = 0; i < sf.rocks; ++i) {
    const RidgeDraw& d = draws[static_cast<std::size_t>(i) % draws.size()];
    const double r = sf.rock_radius.draw(rng);
    const maps::Vec2 c = d.crossing.head<2>() + rng.uniform(-8.0, 8.0) * d.along;
    maps::Sphere rock{Vec3(c.x(), c.y(), bed.depth_at(c.x(), c.y())), r};
    if (!bounds.contains(rock.center)) continue;
    bool clear = (rock.center - m.start.position).norm() >= r + f.keep_clear + 1.0;
    for (const MissionTarget& t : m.targets)
      clear = clear && (rock.center - t.target.position).norm() >=
                           r + f.keep_clear + t.target.capture_radius;
    if (clear) rocks.push_back(rock);
  }
  // Every straight leg must dip into the bottom: the vehicle has to climb.
  for (std::size_t leg = 0; leg < m.targets.size(); ++leg) {
    if (maps::holds_along(leg_start(m, leg), m.targets[leg].target.position, 0.25,
                          [&](const Vec3& q) { return maps::signed_distance(bed, q) >= 0.1; }))
      return false;
  }
  m.world.seabed = bed;
  m.world.shapes.insert(m.world.shapes.end(), rocks.begin(), rocks.end());
  return true;
}

}  // namespace

void add_seabed(const ScenarioFamily& f, int index, Mission& m) {
  sim::Rng rng(sim::mix_seed(sim::salted(f.seed, sim::RngStream::kSeabedFamily),
                             static_cast<std::uint64_t>(index)));
  for (int tries = 0; tries < 100; ++tries) {
    Mission trial = m;
    if (try_seabed(f, rng, trial)) {
      m = std::move(trial);
      return;
    }
  }
  throw MissionError(
      {f.source + ": generate.seabed: task " + std::to_string(index) +
       ": no seabed in 100 draws keeps the start " + std::to_string(f.keep_clear + 1.0) +
       " m off the bottom, the targets in the workspace and every straight leg "
       "blocked (a shallower bottom, a deeper start or a larger ridge_climb helps)"});
}

}  // namespace auvnav::missions::detail
