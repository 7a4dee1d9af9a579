// Shared value types of the simulator: frames, velocities, actuator commands.
//
// Conventions (SNAME / Fossen): the earth frame is North-East-Down (z grows with depth), the body
// frame is x forward, y starboard, z down. Pitch theta is positive nose up, yaw psi is positive
// turning to starboard. Roll is held at zero (phi = p = 0), as in the reference paper.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace auvnav::sim {

using Vec3 = Eigen::Vector3d;
// Body velocities of the roll-free model: [u, v, w, q, r] (m/s, m/s, m/s, rad/s, rad/s).
using Vec5 = Eigen::Matrix<double, 5, 1>;
// Generalized body forces of the roll-free model: [X, Y, Z, M, N] (N, N, N, N m, N m).
using Force5 = Vec5;

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) {
  return deg * kPi / 180.0;
}
constexpr double rad_to_deg(double rad) {
  return rad * 180.0 / kPi;
}

// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

// What the actuators do: propeller thrust and the two fin angles.
struct ActuatorCommand {
  double thrust = 0.0;       // N, along body x
  double stern_plane = 0.0;  // delta_s, rad (horizontal fins; positive pitches the nose down)
  double rudder = 0.0;       // delta_r, rad (vertical fins; positive turns to port)
};

// The vehicle's kinematic and dynamic state. A plain value: copy it, store it, compare it.
struct VehicleState {
  Vec3 position = Vec3::Zero();  // NED, m
  double pitch = 0.0;            // theta, rad
  double yaw = 0.0;              // psi, rad, wrapped to (-pi, pi]
  Vec5 velocity = Vec5::Zero();  // [u, v, w, q, r] relative to the water, body frame
  ActuatorCommand actuators;     // the command the actuators currently hold
  double time = 0.0;             // s

  double u() const { return velocity[0]; }
  double v() const { return velocity[1]; }
  double w() const { return velocity[2]; }
  double q() const { return velocity[3]; }
  double r() const { return velocity[4]; }
};

// Rotation from body to earth (NED) with roll fixed at zero: R = Rz(psi) * Ry(theta).
inline Eigen::Matrix3d body_to_earth(double pitch, double yaw) {
  const double ct = std::cos(pitch), st = std::sin(pitch);
  const double cp = std::cos(yaw), sp = std::sin(yaw);
  Eigen::Matrix3d r;
  r << cp * ct, -sp, cp * st,  //
      sp * ct, cp, sp * st,    //
      -st, 0.0, ct;
  return r;
}

// Velocity over ground in the earth frame: the water-relative velocity rotated, plus the current.
inline Vec3 ground_velocity(const VehicleState& s, const Vec3& current_ned) {
  return body_to_earth(s.pitch, s.yaw) * s.velocity.head<3>() + current_ned;
}

}  // namespace auvnav::sim
