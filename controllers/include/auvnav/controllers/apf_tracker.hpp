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
  // How the obstacles push the local path: all alike, or the static ones only within
  // `static_influence` (a global plan has dealt with them; they guard its corners).
  enum class Avoid { everything, static_close };
  // `goal` is the target itself (to be captured) or an intermediate point (a carrot on a path);
  // only a target gets the guards against orbiting it or climbing too steeply toward it.
  // Static shapes other than spheres push with their exact surfaces when `p.map` is set.
  sim::ActuatorCommand track(const Perception& p, const Vec3& goal, bool is_target,
                             std::optional<double> speed, Avoid avoid = Avoid::everything);
  // LOS straight at `aim` with the autopilot, no local path: for an aim that is already on a
  // flyable path with nothing moving near. Forgets the local path.
  sim::ActuatorCommand steer(const Perception& p, const Vec3& aim, std::optional<double> speed);
  // Whether a moving obstacle's surface is within the field's influence distance.
  bool moving_near(const Perception& p) const;
  int neighbours() const { return neighbours_; }

 private:
  Vec3 lookahead_point(const Vec3& position) const;
  // The goal, or while a structure blocks the straight way to it, a sub-goal through the
  // opening that brings the vehicle nearest to it (see docs/controllers.md, "Walls").
  Vec3 seek_gap(const Perception& p, const Vec3& goal);
  std::vector<FieldObstacle> field_obstacles(const Perception& p, Avoid avoid) const;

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
  double surface_scale_;
  double static_influence_;
  double seabed_influence_;
  bool gap_seek_;
  double gap_range_, gap_clearance_;
  std::optional<Vec3> subgoal_;
  double gap_side_ = 0.0;  // the side (of the goal's bearing) the last sub-goal lay on
  double dt_ = 0.1;
  std::vector<Vec3> path_points_;
};

}  // namespace auvnav::controllers
