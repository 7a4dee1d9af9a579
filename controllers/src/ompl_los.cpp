// ompl_los: plans a global path through every mission target on the static map with OMPL, then
// follows it with 3-D LOS path-following guidance (a lookahead point on the path, segments
// switched by along-track progress, so no waypoint is orbited), through the same local layer as
// pid_apf, in which static obstacles push only when close (the plan has dealt with them; they
// guard its corners). Replans from where the vehicle is when it strays from the path.
#include <algorithm>
#include <cmath>
#include <memory>

#include <auvnav/controllers/apf_tracker.hpp>
#include <auvnav/controllers/registry.hpp>
#include <auvnav/planners/planner.hpp>

namespace auvnav::controllers {
namespace {

class OmplLos final : public Controller {
 public:
  explicit OmplLos(const Parameters& p)
      : tracker_(p),
        plan_time_(p.number_in("plan_time", 0.5, 0.001, 600.0)),
        lookahead_(p.number_in("path_lookahead", 8.0, 0.5, 100.0)),
        stray_(p.number_in("stray_distance", 6.0, 1.0, 1000.0)),
        handover_(p.number_in("handover_distance", 15.0, 0.0, 1000.0)) {
    settings_.planner = p.text("planner", settings_.planner);
    settings_.safety_margin = p.number_in("plan_margin", settings_.safety_margin, 0.0, 50.0);
    settings_.max_flight_path_angle =
        p.number_in("max_flight_path_angle", settings_.max_flight_path_angle, 0.05, 1.4);
    settings_.waypoint_spacing =
        p.number_in("waypoint_spacing", settings_.waypoint_spacing, 0.1, 100.0);
    // 5.5 m: the full-rudder turning circle is 9.0 m across at 1.5 m/s (auvnav trial turn), and
    // the autopilot turns at less than full rudder.
    settings_.turning_radius = p.number_in("turning_radius", 5.5, 0.0, 100.0);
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
    return c;
  }

  void reset(const MissionContext& context) override {
    context_ = context;
    tracker_.reset(context.vehicle ? context.vehicle->control_step() : 0.1);
    planner_.reset();
    path_.clear();
    leg_end_.clear();
    segment_ = 0;
  }

  void on_target(int) override { tracker_.new_goal(); }

  sim::ActuatorCommand act(const Perception& p) override {
    const Vec3& here = p.vehicle->position;
    // Close to a target in open water the path has done its work: the local layer takes the
    // vehicle in, as pid_apf does (a late handover at the path's end leaves it orbiting).
    if ((p.target->position - here).norm() < handover_ && in_open_water(here, p.target->position))
      return tracker_.track(p, p.target->position, true, p.target->speed);
    if (path_.empty()) plan_from(here, p.vehicle->yaw, p.target_index);
    PathFollowing f = follow(here, p.target_index);
    if (f.cross_track > stray_) {
      plan_from(here, p.vehicle->yaw, p.target_index);
      f = follow(here, p.target_index);
    }
    // On the leg's last lookahead the target itself is the aim, with the guards against
    // orbiting it that a target gets.
    if (f.at_end)
      return tracker_.track(p, p.target->position, true, p.target->speed,
                            ApfTracker::Avoid::static_close);
    // Nothing moving near: the path is flyable as planned, steered at by LOS alone.
    if (!tracker_.moving_near(p)) return tracker_.steer(p, f.aim, p.target->speed);
    return tracker_.track(p, f.aim, false, p.target->speed, ApfTracker::Avoid::static_close);
  }

 private:
  // Plans the remaining legs (from the vehicle through targets[first..]); a leg the planner
  // cannot solve in time is flown straight, with the APF layer avoiding what moves.
  void plan_from(const Vec3& from, double from_heading, int first) {
    if (!planner_ && context_.map) planner_ = planners::make_ompl_planner(*context_.map, settings_);
    path_.assign(1, from);
    leg_end_.assign(context_.targets->size(), 0);
    Vec3 a = from;
    double heading = from_heading;
    for (std::size_t i = static_cast<std::size_t>(first); i < context_.targets->size(); ++i) {
      const Vec3 b = (*context_.targets)[i].position;
      planners::PlanResult r;
      if (planner_) r = planner_->plan({a, b, plan_time_, heading});
      const Vec3 straight = b - a;
      heading = r.ok() ? r.end_heading : std::atan2(straight.y(), straight.x());
      if (r.ok() && r.waypoints.size() >= 2)
        path_.insert(path_.end(), r.waypoints.begin() + 1, r.waypoints.end());
      else
        path_.push_back(b);
      leg_end_[i] = path_.size() - 1;  // the target's point
      a = b;
    }
    for (int i = 0; i < first; ++i)
      leg_end_[static_cast<std::size_t>(i)] = 0;
    segment_ = 0;
  }

  // Whether the straight segment keeps the planning clearance from every static obstacle.
  bool in_open_water(const Vec3& a, const Vec3& b) const {
    if (!context_.map) return true;
    const double keep = planners::planning_radius(settings_.safety_margin);
    return maps::holds_along(
        a, b, 0.5, [&](const Vec3& q) { return context_.map->static_clearance(q) >= keep; });
  }

  // The first segment of target `index`'s leg: the one that starts at the previous target.
  std::size_t first_segment(int index) const {
    return index > 0 ? leg_end_[static_cast<std::size_t>(index - 1)] : 0;
  }

  PathFollowing follow(const Vec3& here, int target) {
    const std::size_t last = leg_end_[static_cast<std::size_t>(target)] - 1;
    segment_ = std::max(segment_, first_segment(target));
    return follow_path(path_, segment_, last, here, lookahead_);
  }

  ApfTracker tracker_;
  planners::OmplPlannerSettings settings_;
  double plan_time_, lookahead_, stray_, handover_;
  MissionContext context_;
  std::unique_ptr<planners::Planner> planner_;
  std::vector<Vec3> path_;
  std::vector<std::size_t> leg_end_;  // index in path_ of each target's point
  std::size_t segment_ = 0;
};

}  // namespace

std::unique_ptr<Controller> make_ompl_los(const Parameters& p) {
  return std::make_unique<OmplLos>(p);
}

}  // namespace auvnav::controllers
