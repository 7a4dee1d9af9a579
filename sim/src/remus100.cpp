#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <auvnav/sim/remus100.hpp>

namespace auvnav::sim {
namespace {

// Integration vector: [x, y, z, theta, psi, u, v, w, q, r].
using State10 = Eigen::Matrix<double, 10, 1>;

void require(bool ok, const char* field, double value, const char* expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << field << " = " << value << ": expected " << expected;
  throw std::invalid_argument(msg.str());
}

bool finite(double x) {
  return std::isfinite(x);
}

void validate(const Remus100Parameters& p) {
  require(finite(p.mass) && p.mass > 0, "Remus100Parameters.mass", p.mass, "a finite value > 0");
  require(finite(p.weight) && p.weight > 0, "Remus100Parameters.weight", p.weight, "> 0");
  require(finite(p.buoyancy) && p.buoyancy > 0, "Remus100Parameters.buoyancy", p.buoyancy, "> 0");
  require(finite(p.i_yy) && p.i_yy > 0, "Remus100Parameters.i_yy", p.i_yy, "> 0");
  require(finite(p.i_zz) && p.i_zz > 0, "Remus100Parameters.i_zz", p.i_zz, "> 0");
  require(finite(p.length) && p.length > 0, "Remus100Parameters.length", p.length, "> 0");
  require(finite(p.diameter) && p.diameter > 0, "Remus100Parameters.diameter", p.diameter, "> 0");
  const std::pair<const char*, double> coefficients[] = {
      {"z_g", p.z_g},         {"x_u_dot", p.x_u_dot}, {"y_v_dot", p.y_v_dot},
      {"y_r_dot", p.y_r_dot}, {"z_w_dot", p.z_w_dot}, {"z_q_dot", p.z_q_dot},
      {"m_w_dot", p.m_w_dot}, {"m_q_dot", p.m_q_dot}, {"n_v_dot", p.n_v_dot},
      {"n_r_dot", p.n_r_dot}, {"x_uu", p.x_uu},       {"x_wq", p.x_wq},
      {"x_qq", p.x_qq},       {"x_vr", p.x_vr},       {"x_rr", p.x_rr},
      {"y_vv", p.y_vv},       {"y_rr", p.y_rr},       {"y_uv", p.y_uv},
      {"y_ur", p.y_ur},       {"y_uudr", p.y_uudr},   {"z_ww", p.z_ww},
      {"z_qq", p.z_qq},       {"z_uw", p.z_uw},       {"z_uq", p.z_uq},
      {"z_uuds", p.z_uuds},   {"m_ww", p.m_ww},       {"m_qq", p.m_qq},
      {"m_uw", p.m_uw},       {"m_uq", p.m_uq},       {"m_uuds", p.m_uuds},
      {"n_vv", p.n_vv},       {"n_rr", p.n_rr},       {"n_uv", p.n_uv},
      {"n_ur", p.n_ur},       {"n_uudr", p.n_uudr}};
  for (const auto& [name, value] : coefficients) {
    require(finite(value), (std::string("Remus100Parameters.") + name).c_str(), value, "finite");
  }
}

void validate(const ActuatorLimits& l) {
  require(finite(l.thrust_min), "ActuatorLimits.thrust_min", l.thrust_min, "finite");
  require(finite(l.thrust_max) && l.thrust_max >= l.thrust_min, "ActuatorLimits.thrust_max",
          l.thrust_max, ">= thrust_min");
  require(finite(l.fin_max) && l.fin_max > 0 && l.fin_max < kPi / 2, "ActuatorLimits.fin_max",
          l.fin_max, "in (0, pi/2) rad");
  require(finite(l.thrust_rate) && l.thrust_rate > 0, "ActuatorLimits.thrust_rate", l.thrust_rate,
          "> 0 N per step");
  require(finite(l.fin_rate) && l.fin_rate > 0, "ActuatorLimits.fin_rate", l.fin_rate,
          "> 0 rad per step");
}

void validate(const IntegratorSettings& s) {
  require(finite(s.control_step) && s.control_step > 0 && s.control_step <= 1.0,
          "IntegratorSettings.control_step", s.control_step, "in (0, 1] s");
  require(s.substeps >= 1 && s.substeps <= 1000, "IntegratorSettings.substeps", s.substeps,
          "an integer in [1, 1000]");
}

void validate(const DivergenceLimits& d) {
  require(d.max_speed > 0, "DivergenceLimits.max_speed", d.max_speed, "> 0");
  require(d.max_rate > 0, "DivergenceLimits.max_rate", d.max_rate, "> 0");
  require(d.max_pitch > 0 && d.max_pitch < kPi / 2, "DivergenceLimits.max_pitch", d.max_pitch,
          "in (0, pi/2) rad");
}

Eigen::Matrix<double, 5, 5> build_mass_matrix(const Remus100Parameters& p) {
  // Prestero (2001) p. 46, rigid body + added mass, with x_g = y_g = 0 and the roll row and
  // column removed (phi = p = 0). Order [u, v, w, q, r].
  const double m = p.mass, mzg = p.mass * p.z_g;
  Eigen::Matrix<double, 5, 5> mm;
  mm << m - p.x_u_dot, 0, 0, mzg, 0,              //
      0, m - p.y_v_dot, 0, 0, -p.y_r_dot,         //
      0, 0, m - p.z_w_dot, -p.z_q_dot, 0,         //
      mzg, 0, -p.m_w_dot, p.i_yy - p.m_q_dot, 0,  //
      0, -p.n_v_dot, 0, 0, p.i_zz - p.n_r_dot;
  return mm;
}

double clamp_toward(double held, double requested, double rate, double lo, double hi) {
  if (!std::isfinite(requested)) requested = held;
  const double moved = held + std::clamp(requested - held, -rate, rate);
  return std::clamp(moved, lo, hi);
}

// Force terms with sin/cos of pitch already computed: the hot path calls this 4 times a sub-step.
Force5 forces_sc(const Remus100Parameters& p, const Vec5& nu, double st, double ct,
                 const ActuatorCommand& a) {
  const double u = nu[0], v = nu[1], w = nu[2], q = nu[3], r = nu[4];
  const double m = p.mass, mzg = p.mass * p.z_g, wb = p.weight - p.buoyancy;
  const double uu = u * u;
  Force5 f;
  f[0] = -wb * st + p.x_uu * u * std::abs(u) + (p.x_wq - m) * w * q + p.x_qq * q * q +
         (p.x_vr + m) * v * r + p.x_rr * r * r + a.thrust;
  f[1] = p.y_vv * v * std::abs(v) + p.y_rr * r * std::abs(r) + p.y_uv * u * v +
         (p.y_ur - m) * u * r - mzg * q * r + p.y_uudr * uu * a.rudder;
  f[2] = wb * ct + p.z_ww * w * std::abs(w) + p.z_qq * q * std::abs(q) + p.z_uw * u * w +
         (p.z_uq + m) * u * q + mzg * q * q + p.z_uuds * uu * a.stern_plane;
  f[3] = -p.z_g * p.weight * st + p.m_ww * w * std::abs(w) + p.m_qq * q * std::abs(q) +
         p.m_uq * u * q + p.m_uw * u * w + mzg * (v * r - w * q) + p.m_uuds * uu * a.stern_plane;
  f[4] = p.n_vv * v * std::abs(v) + p.n_rr * r * std::abs(r) + p.n_uv * u * v + p.n_ur * u * r +
         p.n_uudr * uu * a.rudder;
  return f;
}

}  // namespace

const char* to_string(StepStatus status) {
  switch (status) {
    case StepStatus::ok:
      return "ok";
    case StepStatus::non_finite:
      return "non_finite";
    case StepStatus::runaway:
      return "runaway";
  }
  return "unknown";
}

Remus100::Remus100(const Remus100Parameters& params, const ActuatorLimits& limits,
                   const IntegratorSettings& integrator, const DivergenceLimits& divergence)
    : params_(params), limits_(limits), integrator_(integrator), divergence_(divergence) {
  validate(params_);
  validate(limits_);
  validate(integrator_);
  validate(divergence_);
  mass_ = build_mass_matrix(params_);
  if (Eigen::LLT<Eigen::Matrix<double, 5, 5>>(mass_).info() != Eigen::Success) {
    throw std::invalid_argument(
        "Remus100Parameters: the mass matrix (rigid body + added mass) is not positive definite; "
        "check the signs of the *_dot coefficients (added-mass derivatives are usually negative)");
  }
  mass_inverse_ = mass_.inverse();
}

ActuatorCommand Remus100::apply_limits(const ActuatorCommand& held,
                                       const ActuatorCommand& requested) const {
  const ActuatorLimits& l = limits_;
  return {clamp_toward(held.thrust, requested.thrust, l.thrust_rate, l.thrust_min, l.thrust_max),
          clamp_toward(held.stern_plane, requested.stern_plane, l.fin_rate, -l.fin_max, l.fin_max),
          clamp_toward(held.rudder, requested.rudder, l.fin_rate, -l.fin_max, l.fin_max)};
}

Force5 Remus100::forces(const Vec5& nu, double pitch, const ActuatorCommand& actuators) const {
  return forces_sc(params_, nu, std::sin(pitch), std::cos(pitch), actuators);
}

Vec5 Remus100::acceleration(const Vec5& nu, double pitch, const ActuatorCommand& actuators,
                            const Force5& disturbance) const {
  return mass_inverse_ * (forces(nu, pitch, actuators) + disturbance);
}

StepResult Remus100::step(const VehicleState& state, const ActuatorCommand& requested,
                          const StepInputs& inputs) const {
  const ActuatorCommand act = apply_limits(state.actuators, requested);
  const Vec3& c = inputs.current_ned;

  // The current is irrotational and constant over the step, so the dynamics hold in the
  // water-relative velocity (Fossen 2011, Property 8.1) and only the kinematics see the current.
  auto derivative = [&](const State10& s) {
    const double st = std::sin(s[3]), ct = std::cos(s[3]);
    const double sp = std::sin(s[4]), cp = std::cos(s[4]);
    const double u = s[5], v = s[6], w = s[7];
    State10 d;
    d[0] = cp * ct * u - sp * v + cp * st * w + c.x();
    d[1] = sp * ct * u + cp * v + sp * st * w + c.y();
    d[2] = -st * u + ct * w + c.z();
    d[3] = s[8];
    d[4] = s[9] / ct;
    d.tail<5>() =
        mass_inverse_ * (forces_sc(params_, s.tail<5>(), st, ct, act) + inputs.disturbance);
    return d;
  };

  State10 s;
  s << state.position, state.pitch, state.yaw, state.velocity;
  const double h = integrator_.control_step / integrator_.substeps;
  for (int i = 0; i < integrator_.substeps; ++i) {
    const State10 k1 = derivative(s);
    const State10 k2 = derivative(s + 0.5 * h * k1);
    const State10 k3 = derivative(s + 0.5 * h * k2);
    const State10 k4 = derivative(s + h * k3);
    s += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }

  StepResult out;
  out.state.position = s.head<3>();
  out.state.pitch = s[3];
  out.state.yaw = wrap_angle(s[4]);
  out.state.velocity = s.tail<5>();
  out.state.actuators = act;
  out.state.time = state.time + integrator_.control_step;
  out.status = check(out.state);
  return out;
}

StepStatus Remus100::check(const VehicleState& s) const {
  if (!s.position.allFinite() || !s.velocity.allFinite() || !std::isfinite(s.pitch) ||
      !std::isfinite(s.yaw)) {
    return StepStatus::non_finite;
  }
  const DivergenceLimits& d = divergence_;
  if (s.velocity.head<3>().norm() > d.max_speed || std::abs(s.q()) > d.max_rate ||
      std::abs(s.r()) > d.max_rate || std::abs(s.pitch) > d.max_pitch) {
    return StepStatus::runaway;
  }
  return StepStatus::ok;
}

}  // namespace auvnav::sim
