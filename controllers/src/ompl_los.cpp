// ompl_los: plans a global path through every mission target on the static map with OMPL, then
// tracks it with the same local layer as pid_apf (LOS + PID + APF for what moves), aimed at a
// carrot point on the path. Replans from where the vehicle is when it strays from the path.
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
        carrot_(p.number_in("carrot_distance", 6.0, 0.5, 100.0)),
        stray_(p.number_in("stray_distance", 8.0, 1.0, 1000.0)),
        handover_(p.number_in("handover_distance", 15.0, 0.0, 1000.0)) {
    settings_.planner = p.text("planner", settings_.planner);
    settings_.safety_margin = p.number_in("plan_margin", settings_.safety_margin, 0.0, 50.0);
    settings_.max_flight_path_angle =
        p.number_in("max_flight_path_angle", settings_.max_flight_path_angle, 0.05, 1.4);
    settings_.waypoint_spacing =
        p.number_in("waypoint_spacing", settings_.waypoint_spacing, 0.1, 100.0);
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
    leg_start_.clear();
    progress_ = 0;
  }

  void on_target(int) override { tracker_.new_goal(); }

  sim::ActuatorCommand act(const Perception& p) override {
    const Vec3& here = p.vehicle->position;
    // Close to the target the path has done its work: the local layer takes the vehicle in, as
    // pid_apf does, and manoeuvres there (extending past the target) are not strays to replan.
    if (!path_.empty() && (p.target->position - here).norm() < handover_) {
      return tracker_.track(p, p.target->position, true, p.target->speed);
    }
    if (path_.empty() || distance_to_path(here) > stray_) plan_from(here, p.target_index);
    advance(here, p.target_index);
    const Vec3 aim = carrot(here, p.target_index);
    return tracker_.track(p, aim, aim == p.target->position, p.target->speed);
  }

 private:
  // Plans the remaining legs (from the vehicle through targets[first..]); a leg the planner
  // cannot solve in time is flown straight, with the APF layer avoiding what is in the way.
  void plan_from(const Vec3& from, int first) {
    if (!planner_ && context_.map) planner_ = planners::make_ompl_planner(*context_.map, settings_);
    path_.clear();
    leg_start_.assign(context_.targets->size(), 0);
    Vec3 a = from;
    for (std::size_t i = static_cast<std::size_t>(first); i < context_.targets->size(); ++i) {
      const Vec3 b = (*context_.targets)[i].position;
      leg_start_[i] = path_.size();
      planners::PlanResult r;
      if (planner_) r = planner_->plan({a, b, plan_time_});
      if (r.ok())
        path_.insert(path_.end(), r.waypoints.begin(), r.waypoints.end());
      else
        path_.insert(path_.end(), {a, b});
      a = b;
    }
    progress_ = 0;
  }

  double distance_to_path(const Vec3& p) const {
    double best = 1e18;
    const std::size_t end = std::min(path_.size(), progress_ + 20);
    for (std::size_t i = progress_; i + 1 < end; ++i) {
      best = std::min(best, (maps::closest_point_on_segment(path_[i], path_[i + 1], p) - p).norm());
    }
    return path_.size() == 1 ? (path_[0] - p).norm() : best;
  }

  // Moves the progress index to the nearest waypoint ahead within the current leg.
  void advance(const Vec3& p, int target) {
    const std::size_t leg = leg_start_[static_cast<std::size_t>(target)];
    progress_ = std::max(progress_, leg);
    const std::size_t end = std::min(path_.size(), progress_ + 20);
    double best = (path_[progress_] - p).norm();
    for (std::size_t i = progress_ + 1; i < end; ++i) {
      const double d = (path_[i] - p).norm();
      if (d < best) best = d, progress_ = i;
    }
  }

  // The first waypoint at least carrot_ ahead, never beyond the current target.
  Vec3 carrot(const Vec3& p, int target) const {
    const Vec3 goal = (*context_.targets)[static_cast<std::size_t>(target)].position;
    const std::size_t leg_end = static_cast<std::size_t>(target) + 1 < leg_start_.size()
                                    ? leg_start_[static_cast<std::size_t>(target) + 1]
                                    : path_.size();
    for (std::size_t i = progress_; i < leg_end; ++i) {
      if ((path_[i] - p).norm() >= carrot_) return path_[i];
    }
    return goal;
  }

  ApfTracker tracker_;
  planners::OmplPlannerSettings settings_;
  double plan_time_, carrot_, stray_, handover_;
  MissionContext context_;
  std::unique_ptr<planners::Planner> planner_;
  std::vector<Vec3> path_;
  std::vector<std::size_t> leg_start_;
  std::size_t progress_ = 0;
};

}  // namespace

std::unique_ptr<Controller> make_ompl_los(const Parameters& p) {
  return std::make_unique<OmplLos>(p);
}

}  // namespace auvnav::controllers
