// ompl_los: plans a global path through every mission target on the static map with OMPL, then
// follows it with 3-D LOS path-following guidance (a lookahead point on the path, segments
// switched by along-track progress, so no waypoint is orbited); each leg runs on past its
// target, so that the vehicle flies through it rather than toward it. Each leg's plan is checked
// before it is flown: the vehicle's own model, flown by the same guidance and autopilot from the
// state it will have, must capture the target keeping `rollout_margin` of water; the first plan of
// a ladder of safety margins that does is kept. Moving obstacles near the vehicle are avoided by
// the APF local layer, static ones guard its corners. It replans from where the vehicle is when it
// strays from the path or passes a target. With `local` set, another controller (a learned
// policy, say) steers instead of LOS and PID: toward the path's lookahead point as its target,
// doing the local avoidance of what the plan does not know; it takes the target itself on the
// handover.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <auvnav/controllers/apf_tracker.hpp>
#include <auvnav/controllers/registry.hpp>
#include <auvnav/planners/planner.hpp>

namespace auvnav::controllers {
namespace {

// A Dubins radius parameter: 0 (straight segments) or one the planner takes.
double turning_radius(const Parameters& p, const char* key, double fallback) {
  const double r = p.number_in(key, fallback, 0.0, 100.0);
  if (r > 0 && r < planners::kMinTurningRadius)
    throw ConfigError(std::string("parameter '") + key + "' = " + std::to_string(r) +
                      ": expected 0 (straight segments) or 0.1 to 100 m");
  return r;
}

class OmplLos final : public Controller {
 public:
  explicit OmplLos(const Parameters& p)
      : tracker_(p),
        plan_time_(p.number_in("plan_time", 10.0, 0.001, 600.0)),
        plan_iterations_(static_cast<unsigned>(p.number_in("plan_iterations", 20000, 0, 1e9))),
        lookahead_(p.number_in("path_lookahead", 8.0, 0.5, 100.0)),
        stray_(p.number_in("stray_distance", 6.0, 1.0, 1000.0)),
        rollout_margin_(p.number_in("rollout_margin", 0.3, 0.0, 20.0)),
        handover_(p.number_in("handover_distance", 15.0, 0.0, 1000.0)),
        recheck_every_(static_cast<int>(p.number_in("recheck_every", 50, 1, 1e6))),
        spiral_angle_(p.number_in("spiral_angle", 0.45, 0.05, 1.2)),
        local_(local_controller(p)) {
    settings_.planner = p.text("planner", settings_.planner);
    const double margin = p.number_in("plan_margin", 1.5, 0.0, 50.0);
    const double lowest = p.number_in("min_plan_margin", 0.0, 0.0, 50.0);
    if (lowest > margin)
      throw ConfigError("parameter 'min_plan_margin' = " + std::to_string(lowest) +
                        ": expected at most plan_margin (" + std::to_string(margin) + ")");
    // The ladder: the preferred margin, one wider, then narrower ones down to the lowest.
    std::vector<double> margins = {margin, margin + 0.5};
    for (double m = margin - 0.5; m > lowest - 1e-9; m -= 0.5)
      margins.push_back(m);
    if (margins.back() > lowest + 1e-9) margins.push_back(lowest);
    settings_.max_flight_path_angle =
        p.number_in("max_flight_path_angle", settings_.max_flight_path_angle, 0.05, 1.4);
    settings_.waypoint_spacing =
        p.number_in("waypoint_spacing", settings_.waypoint_spacing, 0.1, 100.0);
    // 5.5 m: the full-rudder turning circle is 9.0 m across at 1.5 m/s (auvnav trial turn), and
    // the autopilot turns at less than full rudder.
    settings_.turning_radius = turning_radius(p, "turning_radius", 5.5);
    // Then the same margins with wider curves, followed more tightly.
    const double wide = turning_radius(p, "wide_turning_radius", 7.5);
    const double tight = p.number_in("tight_lookahead", 5.0, 0.5, 100.0);
    for (const auto& [radius, lookahead] :
         {std::pair{settings_.turning_radius, lookahead_}, std::pair{wide, tight}}) {
      for (const double m : margins)
        styles_.push_back({m, radius, lookahead});
    }
    settings_.attempts = static_cast<int>(p.number_in("plan_attempts", 8, 1, 1000));
    settings_.seed = static_cast<std::uint64_t>(p.number_in("plan_seed", 1, 0, 1e15));
    settings_.parameters = p.passthrough("ompl.");
    const auto names = planners::ompl_planner_names();
    if (std::find(names.begin(), names.end(), settings_.planner) == names.end()) {
      std::string known;
      for (const auto& n : names)
        known += (known.empty() ? "" : ", ") + n;
      throw ConfigError("parameter 'planner' = \"" + settings_.planner + "\": expected one of " +
                        known);
    }
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.map_access = true;
    c.global_plan = true;
    c.nearest_obstacles = tracker_.neighbours();
    if (local_) {
      const Capabilities l = local_->capabilities();
      c.nearest_obstacles = std::max(c.nearest_obstacles, l.nearest_obstacles);
      c.observation = l.observation;
      c.sonar = l.sonar;
    }
    return c;
  }

  void reset(const MissionContext& context) override {
    context_ = context;
    tracker_.reset(context.vehicle ? context.vehicle->control_step() : 0.1);
    planners_.clear();
    legs_.clear();
    segment_ = 0;
    plans_ = 0;
    unchecked_legs_ = 0;
    fresh_plan_wanted_ = false;
    mode_ = "path";
    if (local_) local_->reset(context);
  }

  std::string episode_note() const override {
    std::string note = std::to_string(plans_) + " plans";
    if (unchecked_legs_ > 0)
      note += ", " + std::to_string(unchecked_legs_) + " legs without a plan that flies";
    note += std::string(", last step ") + mode_;
    if (local_) note += "; local: " + local_->episode_note();
    return note;
  }

  void on_target(int index) override {
    tracker_.new_goal();
    if (local_) local_->on_target(index);
    segment_ = 0;
    // A leg no plan flew from the predicted arrival is planned again from the real one.
    const std::size_t i = static_cast<std::size_t>(index);
    fresh_plan_wanted_ = i < legs_.size() && !legs_[i].checked;
  }

  sim::ActuatorCommand act(const Perception& p) override {
    const Vec3& here = p.vehicle->position;
    if (legs_.empty() || fresh_plan_wanted_ || (p.step % recheck_every_ == 0 && !still_flies(p)))
      plan_from(p);
    // A leg that flies is flown as it was checked: the moving obstacles' known tracks were part
    // of the check. A leg no plan flew has the local layer's guards: static obstacles within
    // `static_influence` of its path, and what moves.
    const bool checked = legs_[static_cast<std::size_t>(p.target_index)].checked;
    // Close to a target in open water on a leg that flies, the path has done its work: the local
    // layer takes the vehicle in, as pid_apf does (its guards against orbiting a target hold
    // under a current).
    if (checked && handing_over(here, *p.target)) {
      mode_ = "handover";
      if (local_) return local_->act(p);
      Perception q = p;
      q.nearest = &nothing_;
      return tracker_.track(q, p.target->position, true, p.target->speed);
    }
    PathFollowing f = follow(here, p.target_index);
    if (f.cross_track > stray_ || passed(here, p.target_index)) {
      plan_from(p);
      f = follow(here, p.target_index);
    }
    if (local_) return steer_locally(p, f.aim);
    if (legs_[static_cast<std::size_t>(p.target_index)].checked) {
      mode_ = "path";
      return tracker_.steer(p, f.aim, p.target->speed);
    }
    mode_ = "path, guarded";
    return tracker_.track(p, f.aim, false, p.target->speed, ApfTracker::Avoid::static_close);
  }

 private:
  // `local` (a registered name) with the parameters given as local.KEY=VALUE, or none.
  static std::unique_ptr<Controller> local_controller(const Parameters& p) {
    const std::string name = p.text("local", "");
    std::string spec = name;
    for (const auto& [key, value] : p.passthrough("local."))
      spec += ":" + key + "=" + value;
    if (name.empty()) {
      if (spec.empty()) return nullptr;
      throw ConfigError("parameters '" + spec.substr(1) + "': local.KEY needs local=NAME");
    }
    if (name == "ompl_los")
      throw ConfigError("parameter 'local' = \"ompl_los\": expected another controller");
    return Registry::creating().create_from_spec(spec);
  }

  // The local controller's command toward the path's lookahead point, as its target (with the
  // leg's capture radius and speed), the leg's target as the one after it.
  sim::ActuatorCommand steer_locally(const Perception& p, const Vec3& aim) {
    mode_ = "path, local";
    aim_ = *p.target;
    aim_.position = aim;
    Perception q = p;
    q.target = &aim_;
    q.next_target = p.target;
    return local_->act(q);
  }

  // How a leg may be planned and followed, in the order tried.
  struct Style {
    double margin, turning_radius, lookahead;
  };
  struct Leg {
    std::vector<Vec3> points;
    double lookahead = 0;  // m, of the LOS guidance that follows it
    bool checked = false;  // flown in advance to its target
  };
  // Where the vehicle will be, as the plan check flies it: its state, its guidance's state and
  // the path segment it follows.
  struct Prediction {
    sim::VehicleState state;
    ApfTracker tracker;
    std::size_t segment = 0;
    int step = 0;  // of the mission
  };

  struct Outcome {
    explicit Outcome(Prediction from) : end(std::move(from)) {}
    bool captured = false;
    double clearance = std::numeric_limits<double>::infinity();  // the hull's, static world, m
    Prediction end;
    bool flies(double margin) const { return captured && clearance >= margin; }
    bool better_than(const Outcome& o) const {
      return captured != o.captured ? captured : clearance > o.clearance;
    }
  };

  // Plans the remaining legs (from the vehicle through targets[first..]), leg by leg from the
  // predicted state at the previous target's capture. A leg no plan flies is flown by the best
  // one (or straight, when none was found), with the APF layer avoiding what moves.
  void plan_from(const Perception& p) {
    ++plans_;
    fresh_plan_wanted_ = false;
    const int first = p.target_index;
    const std::vector<Target>& targets = *context_.targets;
    current_ = p.ground_velocity - sim::ground_velocity(*p.vehicle, Vec3::Zero());
    legs_.assign(targets.size(), {});
    Prediction at{*p.vehicle, tracker_, 0, p.step};
    Vec3 from = p.vehicle->position;
    double heading = p.vehicle->yaw;
    for (std::size_t i = static_cast<std::size_t>(first); i < targets.size(); ++i) {
      const Vec3 goal = targets[i].position;
      Leg leg{run_on({from, goal}, lookahead_), lookahead_};  // straight, if nothing flies
      double end_heading = std::atan2(goal.y() - from.y(), goal.x() - from.x());
      std::optional<Outcome> best;
      // Keeps the candidate if it is the best so far; whether it flies.
      const auto consider = [&](std::vector<Vec3> points, double lookahead,
                                double arrival_heading) {
        Leg candidate{run_on(std::move(points), lookahead), lookahead};
        const Outcome o = predict(candidate, at, i);
        if (!best || o.better_than(*best))
          best = o, leg = std::move(candidate), end_heading = arrival_heading;
        return o.flies(rollout_margin_);
      };
      bool flies = false;
      for (const Style& style : context_.map ? styles_ : std::vector<Style>{}) {
        const planners::PlanResult r =
            planner(style).plan({from, goal, plan_time_, heading, plan_iterations_});
        if (!r.ok() || r.waypoints.size() < 2) continue;
        if ((flies = consider(r.waypoints, style.lookahead, r.end_heading))) break;
      }
      // A leg steeper than the vehicle climbs: first a helix at the start, then a plan from it.
      for (const double side : {1.0, -1.0}) {
        if (flies || !context_.map) break;
        const std::vector<Vec3> helix = spiral(from, heading, goal, side);
        if (helix.size() < 2) break;  // not steep
        const Vec3 d = helix.back() - helix[helix.size() - 2];
        const planners::PlanResult r =
            planner(styles_.front())
                .plan({helix.back(), goal, plan_time_, std::atan2(d.y(), d.x()), plan_iterations_});
        if (!r.ok()) continue;
        std::vector<Vec3> points = helix;
        points.insert(points.end(), r.waypoints.begin() + 1, r.waypoints.end());
        flies = consider(points, styles_.back().lookahead, r.end_heading);
      }
      if (!best) best = predict(leg, at, i);
      leg.checked = best->flies(rollout_margin_);
      if (!leg.checked) ++unchecked_legs_;
      legs_[i] = std::move(leg);
      at = best->captured ? best->end : arrival(goal, end_heading, best->end.step);
      at.segment = 0;
      at.tracker.new_goal();  // as on_target() does
      from = goal;
      heading = end_heading;
    }
    segment_ = 0;
  }

  // From `from` on `heading`, a helix of the wide turning radius toward `side` (+1 starboard)
  // climbing or diving toward the goal's depth at `spiral_angle`, until the rest of the leg is
  // flyable within the flight-path limit (with a fifth to spare): `from` and the helix's points
  // a metre apart. Only `from` when the leg is not too steep or the helix leaves the workspace.
  std::vector<Vec3> spiral(const Vec3& from, double heading, const Vec3& goal, double side) const {
    const auto horizontal = [](const Vec3& a, const Vec3& b) {
      return std::hypot(b.x() - a.x(), b.y() - a.y());
    };
    const double limit = 0.8 * std::tan(settings_.max_flight_path_angle);
    std::vector<Vec3> out{from};
    if (std::abs(goal.z() - from.z()) <= limit * horizontal(from, goal)) return out;
    const double radius = styles_.back().turning_radius;
    const Vec3 centre = from + side * radius * Vec3(-std::sin(heading), std::cos(heading), 0.0);
    const double start = std::atan2(from.y() - centre.y(), from.x() - centre.x());
    const double rate = std::copysign(std::tan(spiral_angle_), goal.z() - from.z());
    const maps::Bounds& b = context_.map->bounds();
    for (double s = 1.0; s < 4 * 2 * sim::kPi * radius; s += 1.0) {
      const double phi = start + side * s / radius;
      const Vec3 p(centre.x() + radius * std::cos(phi), centre.y() + radius * std::sin(phi),
                   from.z() + rate * s);
      if (!((p.array() > b.min.array() + 2.0).all() && (p.array() < b.max.array() - 2.0).all()))
        return {from};
      out.push_back(p);
      if (std::abs(goal.z() - p.z()) <= limit * horizontal(p, goal)) return out;
    }
    return {from};
  }

  // Flies `leg` from `at` with the vehicle's model, the guidance and the autopilot, in the
  // current measured at planning time, as act() will fly it, until target i is captured, passed,
  // strayed from (act() would replan there), or the hull comes within the rollout margin of a
  // static obstacle.
  Outcome predict(const Leg& leg, const Prediction& at, std::size_t i) const {
    const std::vector<Vec3>& path = leg.points;
    Outcome out(at);
    if (!context_.vehicle) return out.captured = true, out;  // no model: nothing to check
    const Target& target = (*context_.targets)[i];
    Prediction& s = out.end;
    double length = 0.0;
    for (std::size_t k = 0; k + 1 < path.size(); ++k)
      length += (path[k + 1] - path[k]).norm();
    const sim::Remus100& model = *context_.vehicle;
    const int steps = static_cast<int>((length / 0.8 + 60.0) / model.control_step());
    const std::vector<maps::NearbyObstacle> none;  // the static world is the map's business
    Perception q;
    q.nearest = &none;
    q.map = context_.map;
    q.target = &target;
    q.target_index = static_cast<int>(i);
    for (int k = 0; k < steps; ++k) {
      q.vehicle = &s.state;
      q.ground_velocity = sim::ground_velocity(s.state, current_);
      q.step = s.step;
      sim::ActuatorCommand command;
      if (handing_over(s.state.position, target)) {
        command = s.tracker.track(q, target.position, true, target.speed);
      } else {
        const PathFollowing f =
            follow_path(path, s.segment, path.size() - 2, s.state.position, leg.lookahead);
        if (f.cross_track > stray_) return out;  // act() would replan here
        command = s.tracker.steer(q, f.aim, target.speed);
      }
      ++s.step;
      sim::StepInputs inputs;
      inputs.current_ned = current_;
      const sim::StepResult r = model.step(s.state, command, inputs);
      if (r.status != sim::StepStatus::ok) return out;
      s.state = r.state;
      out.clearance = std::min(out.clearance, hull_clearance(s.state));
      if (out.clearance < rollout_margin_) return out;
      if ((target.position - s.state.position).norm() <= target.capture_radius)
        return out.captured = true, out;
      if (passed(leg, s.segment, target, s.state.position)) return out;
    }
    return out;
  }

  // The state of a vehicle at `where`, cruising on `heading`: where the plan check starts a leg
  // whose previous one no plan flew.
  Prediction arrival(const Vec3& where, double heading, int step) const {
    Prediction p{sim::VehicleState{}, tracker_, 0, step};
    p.state.position = where;
    p.state.yaw = heading;
    p.state.velocity[0] = 1.5;
    return p;
  }

  // The path with a point `lookahead` past its end along its last segment: the aim runs on
  // through the target.
  static std::vector<Vec3> run_on(std::vector<Vec3> path, double lookahead) {
    const Vec3 d = path.back() - path[path.size() - 2];
    path.push_back(path.back() +
                   lookahead * (d.norm() > 1e-9 ? Vec3(d.normalized()) : Vec3::UnitX()));
    return path;
  }

  // The hull's distance to the world at the state's time (the moving spheres where their known
  // tracks put them): its capsule's axis sampled every 0.35 m or closer (5 points on the REMUS
  // 100's 1.6 m), the nearest surface from each, less the hull's radius.
  double hull_clearance(const sim::VehicleState& s) const {
    if (!context_.map) return std::numeric_limits<double>::infinity();
    const maps::Capsule hull = maps::hull_capsule(s, context_.vehicle->parameters());
    moving_now_.clear();  // each moving sphere where it is at the state's time, once
    for (const maps::MovingSphere& m : context_.map->moving())
      moving_now_.push_back(m.at(s.time));
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 4; ++k) {
      const Vec3 q = hull.a + 0.25 * k * (hull.b - hull.a);
      least = std::min(least, context_.map->static_clearance(q));
      for (const maps::Sphere& now : moving_now_)
        least = std::min(least, (q - now.center).norm() - now.radius);
    }
    return least - hull.radius;
  }

  planners::Planner& planner(const Style& style) {
    std::unique_ptr<planners::Planner>& slot = planners_[{style.margin, style.turning_radius}];
    if (!slot) {
      planners::OmplPlannerSettings s = settings_;
      s.safety_margin = style.margin;
      s.turning_radius = style.turning_radius;
      slot = planners::make_ompl_planner(*context_.map, s);
    }
    return *slot;
  }

  // Whether the current leg, flown in advance from here, still captures its target: the current
  // and the moving obstacles may have changed the prediction.
  bool still_flies(const Perception& p) const {
    const std::size_t i = static_cast<std::size_t>(p.target_index);
    if (!legs_[i].checked) return true;  // nothing better was found; replanning is for strays
    return predict(legs_[i], {*p.vehicle, tracker_, segment_, p.step}, i).flies(rollout_margin_);
  }

  // Whether the target is within `handover_distance` with open water (the planning clearance of
  // the preferred margin from every static obstacle) on the straight way to it.
  bool handing_over(const Vec3& here, const Target& target) const {
    if ((target.position - here).norm() >= handover_) return false;
    if (!context_.map) return true;
    const double keep = planners::planning_radius(styles_.front().margin);
    return maps::holds_along(here, target.position, 0.5, [&](const Vec3& q) {
      return context_.map->static_clearance(q) >= keep;
    });
  }

  // Whether the vehicle went on past target `index` without capturing it (the path's projection
  // is beyond the target's point and the target falls behind).
  bool passed(const Vec3& here, int index) const {
    const std::size_t i = static_cast<std::size_t>(index);
    return passed(legs_[i], segment_, (*context_.targets)[i], here);
  }
  static bool passed(const Leg& leg, std::size_t segment, const Target& t, const Vec3& here) {
    return segment + 2 >= leg.points.size() &&
           (t.position - here).norm() > 2 * t.capture_radius + 1;
  }

  PathFollowing follow(const Vec3& here, int target) {
    const Leg& leg = legs_[static_cast<std::size_t>(target)];
    return follow_path(leg.points, segment_, leg.points.size() - 2, here, leg.lookahead);
  }

  ApfTracker tracker_;
  planners::OmplPlannerSettings settings_;
  std::vector<Style> styles_;
  double plan_time_;
  unsigned plan_iterations_;
  double lookahead_, stray_, rollout_margin_, handover_;
  int recheck_every_;
  double spiral_angle_;  // rad: the helix's flight-path angle
  MissionContext context_;
  std::map<std::pair<double, double>, std::unique_ptr<planners::Planner>> planners_;
  Vec3 current_ = Vec3::Zero();  // the water's velocity, measured when the plan was made
  // Each target's leg: from the previous target (or where the plan was made) through the target
  // and on past it; the legs of targets already reached are empty.
  std::vector<Leg> legs_;
  const std::vector<maps::NearbyObstacle> nothing_;  // the local layer's view on a checked leg
  mutable std::vector<maps::Sphere> moving_now_;     // hull_clearance's scratch
  std::size_t segment_ = 0;                          // into the current target's leg
  int plans_ = 0;
  int unchecked_legs_ = 0;
  bool fresh_plan_wanted_ = false;
  const char* mode_ = "path";
  std::unique_ptr<Controller> local_;  // steers instead of LOS and PID when set
  Target aim_;                         // the local controller's target: the lookahead point
};

}  // namespace

std::unique_ptr<Controller> make_ompl_los(const Parameters& p) {
  return std::make_unique<OmplLos>(p);
}

}  // namespace auvnav::controllers
