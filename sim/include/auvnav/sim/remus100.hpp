// The REMUS 100 vehicle model of the reference paper (Liu, Huang, Zhao, Robotica 2024, eq. 1-9 and
// Table I), completed from Prestero (2001), with roll held at zero. docs/vehicle-model.md says
// where each coefficient comes from and why, where the sources differ.
#pragma once

#include <string>

#include <Eigen/Core>

#include <auvnav/sim/types.hpp>

namespace auvnav::sim {

// Hydrodynamic and rigid-body coefficients, SI units, SNAME names (X_uu is X_{u|u|}, X_uudr...).
// Immutable once a Remus100 is built from it.
struct Remus100Parameters {
  // Rigid body.
  double mass = 30.48;      // kg
  double weight = 299.0;    // W, N
  double buoyancy = 306.0;  // B, N (slightly positively buoyant)
  double z_g = 0.0196;      // centre of gravity below the centre of buoyancy (body origin), m
  double i_yy = 3.45;       // kg m^2
  double i_zz = 3.45;       // kg m^2
  // Added mass.
  double x_u_dot = -0.93;
  double y_v_dot = -35.5, y_r_dot = 1.93;
  double z_w_dot = -35.5, z_q_dot = -1.93;
  double m_w_dot = -1.93, m_q_dot = -4.88;
  double n_v_dot = 1.93, n_r_dot = -4.88;
  // Surge.
  double x_uu = -1.62, x_wq = -35.5, x_qq = -1.93, x_vr = 35.5, x_rr = -1.93;
  // Sway.
  double y_vv = -1310.0, y_rr = 0.632, y_uv = -28.6, y_ur = 5.22, y_uudr = 9.64;
  // Heave (mirrors sway by the hull's symmetry, see docs/vehicle-model.md).
  double z_ww = -1310.0, z_qq = -0.632, z_uw = -28.6, z_uq = -5.22, z_uuds = -9.64;
  // Pitch.
  double m_ww = 3.18, m_qq = -94.0, m_uw = 24.0, m_uq = -2.0, m_uuds = -6.15;
  // Yaw.
  double n_vv = -3.18, n_rr = -94.0, n_uv = -24.0, n_ur = -2.0, n_uudr = -6.15;
  // Hull, for collision and for plotting.
  double length = 1.6;     // m
  double diameter = 0.19;  // m

  // The same vehicle trimmed to neutral buoyancy (W = B), for tests and trials that need it.
  Remus100Parameters neutrally_buoyant() const {
    Remus100Parameters p = *this;
    p.weight = p.buoyancy;
    return p;
  }
};

// Actuator ranges and per-control-step rate limits (the paper's eq. 23-24: increments of at most
// 1 N and 1 degree a step, thrust in [3, 6] N, fins in [-30, 30] degrees).
struct ActuatorLimits {
  double thrust_min = 3.0;            // N
  double thrust_max = 6.0;            // N
  double fin_max = deg_to_rad(30.0);  // rad, both fins, symmetric
  double thrust_rate = 1.0;           // N per control step
  double fin_rate = deg_to_rad(1.0);  // rad per control step
};

struct IntegratorSettings {
  double control_step = 0.1;  // s
  int substeps = 2;           // RK4 steps inside each control step (see docs/vehicle-model.md)
};

// Limits beyond which a state counts as diverged rather than physical.
struct DivergenceLimits {
  double max_speed = 6.0;               // m/s through the water (the vehicle cruises at 1.5)
  double max_rate = 3.0;                // rad/s on q and r
  double max_pitch = deg_to_rad(80.0);  // rad; the roll-free Euler kinematics are singular at 90
};

enum class StepStatus {
  ok,
  non_finite,  // a NaN or infinity appeared in the state
  runaway,     // speed, rate or pitch beyond DivergenceLimits
};
const char* to_string(StepStatus status);

struct StepResult {
  VehicleState state;
  StepStatus status = StepStatus::ok;
};

// External inputs held constant over one control step.
struct StepInputs {
  Vec3 current_ned = Vec3::Zero();      // water velocity over ground, earth frame, m/s
  Force5 disturbance = Force5::Zero();  // extra body forces [X, Y, Z, M, N]
};

// The model: immutable, cheap to share between threads. All state lives in VehicleState.
class Remus100 {
 public:
  // Checks every setting; throws std::invalid_argument naming the bad field and its value.
  explicit Remus100(const Remus100Parameters& params = {}, const ActuatorLimits& limits = {},
                    const IntegratorSettings& integrator = {},
                    const DivergenceLimits& divergence = {});

  const Remus100Parameters& parameters() const { return params_; }
  const ActuatorLimits& limits() const { return limits_; }
  const IntegratorSettings& integrator() const { return integrator_; }
  double control_step() const { return integrator_.control_step; }

  // What the actuators actually do when `requested` follows `held`: each channel moves at most
  // its rate limit toward the request, then saturates. Non-finite requests hold the channel.
  ActuatorCommand apply_limits(const ActuatorCommand& held, const ActuatorCommand& requested) const;

  // The body forces [X, Y, Z, M, N] on the right-hand side of M nu_dot = f, for a water-relative
  // velocity nu and pitch theta (roll-free model; the mass matrix terms are not included).
  Force5 forces(const Vec5& nu, double pitch, const ActuatorCommand& actuators) const;

  // nu_dot for the given state: the mass matrix (rigid body + added mass) solved against forces().
  Vec5 acceleration(const Vec5& nu, double pitch, const ActuatorCommand& actuators,
                    const Force5& disturbance) const;

  // One control step: limits the request, then integrates with RK4 sub-steps. Never throws; a
  // state that leaves the physical envelope comes back with a diverged status.
  StepResult step(const VehicleState& state, const ActuatorCommand& requested,
                  const StepInputs& inputs = {}) const;

  // The constant 5x5 mass matrix over [u, v, w, q, r].
  const Eigen::Matrix<double, 5, 5>& mass_matrix() const { return mass_; }

 private:
  StepStatus check(const VehicleState& s) const;

  Remus100Parameters params_;
  ActuatorLimits limits_;
  IntegratorSettings integrator_;
  DivergenceLimits divergence_;
  Eigen::Matrix<double, 5, 5> mass_;
  Eigen::Matrix<double, 5, 5> mass_inverse_;
};

}  // namespace auvnav::sim
