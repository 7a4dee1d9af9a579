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
      static_influence_(p.number_in("static_influence", 3.0, 0.1, 100.0)) {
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
}

void ApfTracker::new_goal() {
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
    const double influence = avoid == Avoid::static_close && !moving ? static_influence_ : 0.0;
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
  const Vec3 goal = is_target ? steep_.aim(s, orbit_.aim(s, target)) : target;
  if (path_points_.empty() || p.step % replan_every_ == 0) {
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
