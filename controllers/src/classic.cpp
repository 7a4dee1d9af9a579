// The classical controllers: los_pid (LOS guidance straight at the target, no avoidance) and
// pid_apf (the paper's baseline: a local APF path recomputed every few steps, tracked by LOS +
// PID).
#include <algorithm>
#include <cmath>
#include <memory>

#include <auvnav/controllers/apf_tracker.hpp>
#include <auvnav/controllers/registry.hpp>

namespace auvnav::controllers {
namespace {

double leg_speed(const Perception& p, double fallback) {
  return p.target && p.target->speed ? *p.target->speed : fallback;
}

}  // namespace

std::unique_ptr<Controller> make_ompl_los(const Parameters& p);

namespace {

class LosPid final : public Controller {
 public:
  explicit LosPid(const Parameters& p)
      : autopilot_(AutopilotSettings::from(p)),
        steep_(autopilot_.settings().max_pitch),
        cruise_speed_(p.number_in("speed", 1.5, 0.5, 2.5)) {}

  void reset(const MissionContext& context) override {
    autopilot_.reset();
    steep_.reset();
    dt_ = context.vehicle ? context.vehicle->control_step() : 0.1;
  }

  void on_target(int) override { steep_.reset(); }

  sim::ActuatorCommand act(const Perception& p) override {
    const LosAngles los =
        los_angles(*p.vehicle, steep_.aim(*p.vehicle, p.target->position), p.ground_velocity);
    return autopilot_.command(*p.vehicle, {los.heading, los.elevation, leg_speed(p, cruise_speed_)},
                              dt_);
  }

 private:
  Autopilot autopilot_;
  SteepTargetGuard steep_;
  double cruise_speed_;
  double dt_ = 0.1;
};

}  // namespace

ApfTracker::ApfTracker(const Parameters& p)
    : autopilot_(AutopilotSettings::from(p)),
      steep_(autopilot_.settings().max_pitch),
      cruise_speed_(p.number_in("speed", 1.6, 0.5, 2.5)),
      avoid_speed_(p.number_in("avoid_speed", 1.4, 0.5, 2.5)),
      replan_every_(static_cast<int>(p.number_in("replan_every", 5, 1, 1000))),
      lookahead_(p.number_in("lookahead", 4.0, 0.5, 50.0)),
      neighbours_(static_cast<int>(p.number_in("obstacles", 8, 1, 64))),
      safety_margin_(p.number_in("safety_margin", 1.0, 0.0, 20.0)),
      surface_scale_(p.number_in("surface_scale", 3.0, 0.1, 50.0)),
      static_influence_(p.number_in("static_influence", 3.0, 0.1, 100.0)),
      seabed_influence_(p.number_in("seabed_influence", 3.0, 0.1, 100.0)),
      gap_seek_(p.flag("gap_seek", true)),
      gap_range_(p.number_in("gap_range", 40.0, 5.0, 200.0)),
      gap_clearance_(p.number_in("gap_clearance", 1.5, 0.1, 20.0)) {
  field_.attraction = p.number_in("attraction", field_.attraction, 0.0, 1e3);
  field_.repulsion = p.number_in("repulsion", field_.repulsion, 0.0, 1e4);
  field_.influence = p.number_in("influence", field_.influence, 0.1, 100.0);
  field_.vortex = p.number_in("vortex", field_.vortex, 0.0, 100.0);
  field_.goal_exponent = p.number_in("goal_exponent", field_.goal_exponent, 0.0, 5.0);
  path_.step = p.number_in("path_step", path_.step, 0.1, 10.0);
  path_.points = static_cast<int>(p.number_in("path_points", path_.points, 2, 200));
  path_.smoothing = p.number_in("path_smoothing", path_.smoothing, 0.0, 0.95);
  path_.max_climb = autopilot_.settings().max_pitch;
}

void ApfTracker::reset(double dt) {
  autopilot_.reset();
  steep_.reset();
  orbit_.reset();
  dt_ = dt;
  path_points_.clear();
  subgoal_.reset();
  gap_side_ = 0.0;
}

void ApfTracker::new_goal() {
  subgoal_.reset();
  path_points_.clear();
  steep_.reset();
  orbit_.reset();
}

std::vector<FieldObstacle> ApfTracker::field_obstacles(const Perception& p, Avoid avoid) const {
  // Obstacles grow by the hull's half length and a margin: the field keeps the whole body away.
  const double grow = 0.8 + safety_margin_;
  std::vector<FieldObstacle> obstacles;
  for (const maps::NearbyObstacle& o : *p.nearest) {
    const bool moving = o.source == maps::NearbyObstacle::Source::moving;
    double influence = avoid == Avoid::static_close && !moving ? static_influence_ : 0.0;
    // The bottom pushes only from close by: a target a few metres above it stays reachable.
    if (o.source == maps::NearbyObstacle::Source::seabed)
      influence = influence > 0 ? std::min(influence, seabed_influence_) : seabed_influence_;
    const maps::Shape* shape = o.source == maps::NearbyObstacle::Source::shape && p.map
                                   ? &p.map->shapes()[static_cast<std::size_t>(o.index)]
                                   : nullptr;
    if (shape && !std::holds_alternative<maps::Sphere>(*shape)) {
      obstacles.push_back({o.center, surface_scale_, Vec3::Zero(), shape, grow, influence});
    } else {
      obstacles.push_back({o.center, o.radius + grow, o.velocity, nullptr, 0.0, influence});
    }
  }
  return obstacles;
}

sim::ActuatorCommand ApfTracker::track(const Perception& p, const Vec3& target, bool is_target,
                                       std::optional<double> speed, Avoid avoid) {
  const sim::VehicleState& s = *p.vehicle;
  // A path point from a planner is flyable already; the guards are for the targets themselves.
  Vec3 goal = is_target ? steep_.aim(s, orbit_.aim(s, target)) : target;
  if (path_points_.empty() || p.step % replan_every_ == 0) {
    if (avoid == Avoid::everything && gap_seek_ && p.map) goal = seek_gap(p, goal);
    path_.speed = std::max(s.u(), 0.5);
    path_points_ = apf_local_path(s.position, sim::body_to_earth(s.pitch, s.yaw).col(0), goal,
                                  field_obstacles(p, avoid), field_, path_);
  }
  double nearest = 1e9;
  for (const maps::NearbyObstacle& o : *p.nearest)
    nearest = std::min(nearest, o.distance);
  const LosAngles los = los_angles(s, lookahead_point(s.position), p.ground_velocity);
  const double v = nearest < field_.influence ? avoid_speed_ : speed.value_or(cruise_speed_);
  return autopilot_.command(s, {los.heading, los.elevation, v}, dt_);
}

sim::ActuatorCommand ApfTracker::steer(const Perception& p, const Vec3& aim,
                                       std::optional<double> speed) {
  path_points_.clear();
  const LosAngles los = los_angles(*p.vehicle, aim, p.ground_velocity);
  return autopilot_.command(*p.vehicle, {los.heading, los.elevation, speed.value_or(cruise_speed_)},
                            dt_);
}

bool ApfTracker::moving_near(const Perception& p) const {
  return std::any_of(p.nearest->begin(), p.nearest->end(), [&](const maps::NearbyObstacle& o) {
    return o.source == maps::NearbyObstacle::Source::moving && o.distance < field_.influence;
  });
}

namespace {

// Distance from p to the nearest structure: the paper's spheres are the field's business alone.
double structure_clearance(const maps::WorldMap& map, const Vec3& p) {
  return map.structure_clearance(p);
}

// Whether the segment keeps `clearance` from every structure, sampled every half metre. Its
// start is not asked: the vehicle passing a door frame closer than that still sees through it.
// The samples within reach of a clear one by its bound's excess are clear without asking (the
// same answer as asking each, at a fraction of the cost in open water).
bool segment_clear(const maps::WorldMap& map, const Vec3& a, const Vec3& b, double clearance) {
  const int n = 1 + static_cast<int>((b - a).norm() / 0.5);
  const double spacing = (b - a).norm() / n;
  for (int i = 0; i <= n;) {
    const Vec3 q = a + (b - a) * (static_cast<double>(i) / n);
    if (q == a) {
      ++i;
      continue;
    }
    const double bound = clearance > 0 ? map.structure_clearance_bound(q) : 0.0;
    if (bound < clearance && structure_clearance(map, q) < clearance) return false;
    // 1e-9 m short of the reach, so that rounding never lets a sample through unasked.
    const double reach = bound - clearance - 1e-9;
    i += 1 + (reach > spacing ? static_cast<int>(reach / spacing) : 0);
  }
  return true;
}

// How far along the unit `d` from `a` the structures leave `clearance`, up to `range`, in steps
// of a metre.
double free_run(const maps::WorldMap& map, const Vec3& a, const Vec3& d, double range,
                double clearance) {
  double run = 0.0;
  while (run + 1.0 <= range) {
    const Vec3 q = a + (run + 1.0) * d;
    if (!map.bounds().contains(q)) break;
    const double c = structure_clearance(map, q);
    if (c < clearance) break;
    // A distance changes by at most the way moved: the whole metres within c - clearance of q
    // keep the clearance too (the workspace is a box: clear at both ends, clear between).
    const double skip = std::min(std::floor(c - clearance), std::floor(range - run - 1.0));
    if (skip >= 1.0 && map.bounds().contains(q + skip * d)) {
      run += 1.0 + skip;
      continue;
    }
    run += 1.0;
  }
  return run;
}

}  // namespace

Vec3 ApfTracker::seek_gap(const Perception& p, const Vec3& goal) {
  const Vec3 here = p.vehicle->position;
  if (subgoal_ && (*subgoal_ - here).norm() < 4.0) subgoal_.reset();  // reached: look again
  if (segment_clear(*p.map, here, goal, gap_clearance_)) {
    subgoal_.reset();
    return goal;
  }
  // A fan of rays (every 5 deg around; 0, +-15 and +-30 deg of climb), each as far as the
  // structures leave the clearance (up to gap_range). Of the ends that see the goal, the one on
  // the shortest way to it (a ray through an opening runs on past the wall and sees it); if none
  // does, the longest ray, which follows the wall. Switching sides costs 5 m, so that the
  // vehicle does not dither in front of a wall.
  const Vec3 to_goal = goal - here;
  const double bearing = std::atan2(to_goal.y(), to_goal.x());
  double best = 1e18;
  std::optional<Vec3> choice;
  double side = 0.0;
  for (int k = 0; k < 72; ++k) {
    const double yaw = bearing + sim::deg_to_rad(5.0 * k);
    const double this_side = k == 0 || k == 36 ? 0.0 : (k < 36 ? 1.0 : -1.0);
    for (const double climb : {0.0, 15.0, -15.0, 30.0, -30.0}) {
      const double c = sim::deg_to_rad(climb);
      const Vec3 d(std::cos(c) * std::cos(yaw), std::cos(c) * std::sin(yaw), -std::sin(c));
      const double run = free_run(*p.map, here, d, gap_range_, gap_clearance_);
      if (run < 3.0) continue;
      const Vec3 end = here + run * d;
      const bool switching = gap_side_ != 0.0 && this_side != 0.0 && this_side != gap_side_;
      const bool sees = run >= 8.0 && segment_clear(*p.map, end, goal, gap_clearance_);
      // Seeing ends score their way's length; blind ones 1e6 less their run (the longest wins).
      const double score = (sees ? run + (goal - end).norm() : 1e6 - run) + (switching ? 5.0 : 0.0);
      if (score < best) best = score, choice = end, side = this_side;
    }
  }
  if (!choice) return subgoal_.value_or(goal);
  subgoal_ = choice;
  if (side != 0.0) gap_side_ = side;
  return *subgoal_;
}

Vec3 ApfTracker::lookahead_point(const Vec3& position) const {
  for (const Vec3& q : path_points_) {
    if ((q - position).norm() >= lookahead_) return q;
  }
  return path_points_.back();
}

namespace {

class PidApf final : public Controller {
 public:
  explicit PidApf(const Parameters& p) : tracker_(p) {}

  Capabilities capabilities() const override {
    Capabilities c;
    c.map_access = true;  // for the exact surfaces of walls, boxes and cylinders
    c.nearest_obstacles = tracker_.neighbours();
    return c;
  }

  void reset(const MissionContext& context) override {
    tracker_.reset(context.vehicle ? context.vehicle->control_step() : 0.1);
  }

  void on_target(int) override { tracker_.new_goal(); }

  sim::ActuatorCommand act(const Perception& p) override {
    return tracker_.track(p, p.target->position, true, p.target->speed);
  }

 private:
  ApfTracker tracker_;
};

}  // namespace

void register_builtin_controllers(Registry& registry) {
  registry.add("los_pid", "LOS guidance straight at each target with PID autopilots; no avoidance",
               [](const Parameters& p) { return std::make_unique<LosPid>(p); });
  registry.add("pid_apf",
               "the paper's baseline: an APF local path recomputed every few steps, tracked by "
               "LOS and speed-scheduled PID",
               [](const Parameters& p) { return std::make_unique<PidApf>(p); });
  registry.add("ompl_los",
               "an OMPL global path through every target on the static map, tracked by LOS and "
               "PID with the APF layer for moving obstacles; replans when the vehicle strays",
               [](const Parameters& p) { return make_ompl_los(p); });
}

}  // namespace auvnav::controllers
