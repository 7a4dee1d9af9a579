// Guidance and control math as free functions, each tested on its own: LOS angles (the paper's
// eq. 31-32), PID with anti-windup, and an artificial potential field with its remedies.
#pragma once

#include <vector>

#include <auvnav/maps/shapes.hpp>
#include <auvnav/sim/types.hpp>

namespace auvnav::controllers {

using sim::Vec3;

// Sideslip angle beta = atan(v / sqrt(u^2 + w^2)) (paper, after eq. 32).
double sideslip(const sim::VehicleState& s);

struct LosAngles {
  double bearing = 0.0;    // atan2(east, north) from the vehicle to the point, rad
  double heading = 0.0;    // heading that puts the course over the point: bearing - sideslip
  double elevation = 0.0;  // theta_g of eq. 32: positive when the point is shallower (climb)
  double horizontal_distance = 0.0;
  double distance = 0.0;
};

// LOS angles toward `point`. The paper prints psi_g = bearing + beta; with SNAME signs (v positive
// to starboard) the course is psi + beta, so the heading whose course meets the point is
// bearing - beta, which is what this returns (docs/controllers.md).
LosAngles los_angles(const sim::VehicleState& s, const Vec3& point);

// The same, with the drift measured over ground: the heading that puts the course over ground on
// the point is bearing - (course - heading), which includes the current's crab angle as well as
// the sideslip. Falls back to the sideslip when the vehicle barely moves over ground.
LosAngles los_angles(const sim::VehicleState& s, const Vec3& point, const Vec3& ground_velocity);

// Targets steeper than the vehicle may climb or dive (a goal almost straight above or below):
// pointing at them makes the hull circle the target's vertical for ever, since the turning
// circle (about 9 m across) never passes within the capture radius. The guard replaces the goal
// by an aim point on an outward spiral at the pitch limit until the slope is flyable again.
class SteepTargetGuard {
 public:
  explicit SteepTargetGuard(double max_pitch = 0.7) : max_pitch_(max_pitch) {}
  void reset() { spiralling_ = false; }
  bool spiralling() const { return spiralling_; }
  // The goal itself, or the spiral's aim point while the goal is too steep.
  Vec3 aim(const sim::VehicleState& s, const Vec3& goal);

 private:
  double max_pitch_;
  bool spiralling_ = false;
  double side_ = 1.0;
};

// A target inside the turning circle and well off the bow cannot be reached by turning toward
// it: the hull orbits it at its turning radius for ever. The guard then runs straight on until
// the target is far enough behind to be approached head-on, and aims at it again.
class OrbitGuard {
 public:
  explicit OrbitGuard(double turning_diameter = 9.0) : diameter_(turning_diameter) {}
  void reset() { extending_ = false; }
  bool extending() const { return extending_; }
  // The goal itself, or a point straight ahead at the goal's depth while extending.
  Vec3 aim(const sim::VehicleState& s, const Vec3& goal);

 private:
  double diameter_;
  bool extending_ = false;
};

// LOS guidance for path following (lookahead-based steering, as in Lekkas and Fossen,
// "Line-of-Sight Guidance for Path Following of Marine Vehicles", 2013), on a polyline in 3-D:
// the vehicle's projection onto the current segment, then the point `lookahead` metres further
// along the path. The segment switches when
// the projection passes its end (along-track switching), so no waypoint is ever orbited.
struct PathFollowing {
  Vec3 aim = Vec3::Zero();   // the point to steer at
  double cross_track = 0.0;  // m from the vehicle to the path (its current segment)
  bool at_end = false;       // the aim is the path's last point
};
// `segment` (index of the segment's first point) is advanced in place; never moves back.
PathFollowing follow_path(const std::vector<Vec3>& path, std::size_t& segment,
                          std::size_t last_segment, const Vec3& position, double lookahead);

struct PidGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double integral_limit = 0.0;  // |ki * integral| never exceeds this (anti-windup)
};

struct PidState {
  double integral = 0.0;
};

// u = kp e + ki integral(e) - kd rate, where `rate` is the measured rate of the controlled
// quantity (derivative on measurement: no kick when the reference jumps).
double pid(const PidGains& g, PidState& state, double error, double rate, double dt);

// An obstacle as the potential field sees it: a sphere moving at constant velocity, or a static
// shape whose exact surface pushes (its nearest point from wherever the field is evaluated).
struct FieldObstacle {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;  // of the sphere; for a shape, the R that scales its push in eq. 34
  Vec3 velocity = Vec3::Zero();
  const maps::Shape* shape = nullptr;  // set: the field uses this surface, grown by `inflation`
  double inflation = 0.0;              // m
  double influence = 0.0;              // m: > 0 replaces the field's rho_o for this obstacle
};

struct ApfSettings {
  double attraction = 1.0;     // gain of the unit attractive force toward the goal
  double repulsion = 4.0;      // k3 of eq. 34
  double influence = 8.0;      // rho_o: obstacles farther than this from the surface do not push, m
  double vortex = 1.0;         // tangential share of the repulsion (escapes local minima)
  double goal_exponent = 1.0;  // repulsion scaled by (d_g / influence)^n near the goal (GNRON fix)
};

// The field's force at `p`: unit attraction to `goal` plus, for each obstacle within the
// influence distance, the negative gradient of eq. 34's potential
//   U = 1/2 k3 R (1/(d+0.1) - 1/rho)^2 (d_g/rho)^n
// and a tangential part that turns the vehicle around the obstacle on the side of the goal.
Vec3 apf_force(const Vec3& p, const Vec3& goal, const std::vector<FieldObstacle>& obstacles,
               const ApfSettings& settings);

struct PathSettings {
  double step = 1.0;       // m between path points
  int points = 12;         // path length in points
  double speed = 1.5;      // m/s, to predict where moving obstacles will be
  double smoothing = 0.5;  // 0: follow the field; toward 1: keep the previous direction
  double max_climb = 0.6;  // rad: the path's flight-path angle is kept within +-max_climb
};

// A local path that follows the field from `start`, predicting moving obstacles forward along it.
std::vector<Vec3> apf_local_path(const Vec3& start, const Vec3& initial_direction, const Vec3& goal,
                                 const std::vector<FieldObstacle>& obstacles,
                                 const ApfSettings& field, const PathSettings& path);

}  // namespace auvnav::controllers
