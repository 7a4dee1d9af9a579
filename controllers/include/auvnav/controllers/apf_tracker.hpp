// The PID-APF local layer as a reusable piece: toward a goal, every few steps a local path from
// the potential field (static and moving obstacles), tracked by LOS on a lookahead point and the
// speed-scheduled autopilot. pid_apf aims it at the target; ompl_los at a point on its global path.
#pragma once

#include <optional>
#include <vector>

#include <auvnav/controllers/autopilot.hpp>
#include <auvnav/controllers/controller.hpp>

namespace auvnav::controllers {

class ApfTracker {
 public:
  // Reads its parameters (see docs/controllers.md); throws ConfigError naming a bad one.
  explicit ApfTracker(const Parameters& p);

  void reset(double dt);
  void new_goal();  // forget the local path (a new target)
  // `goal` is the target itself (to be captured) or an intermediate point (a carrot on a path);
  // only a target gets the guards against orbiting it or climbing too steeply toward it.
  sim::ActuatorCommand track(const Perception& p, const Vec3& goal, bool is_target,
                             std::optional<double> speed);
  int neighbours() const { return neighbours_; }

 private:
  Vec3 lookahead_point(const Vec3& position) const;

  Autopilot autopilot_;
  SteepTargetGuard steep_;
  OrbitGuard orbit_;
  ApfSettings field_;
  PathSettings path_;
  double cruise_speed_, avoid_speed_;
  int replan_every_;
  double lookahead_;
  int neighbours_;
  double safety_margin_;
  double dt_ = 0.1;
  std::vector<Vec3> path_points_;
};

}  // namespace auvnav::controllers
