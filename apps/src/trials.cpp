#include "trials.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <auvnav/sim/simulator.hpp>

namespace auvnav::apps {
namespace {

using sim::ActuatorCommand;
using sim::deg_to_rad;
using sim::rad_to_deg;
using sim::VehicleState;

// Depth keeping through pitch: the stern plane pitches the nose toward a pitch reference that
// points at the reference depth. Positive stern plane pitches the nose down.
double depth_hold_stern_plane(const VehicleState& s, double depth_ref) {
  const double pitch_ref = std::clamp(0.15 * (s.position.z() - depth_ref), -0.35, 0.35);
  return 2.0 * (s.pitch - pitch_ref) + 1.5 * s.q();
}

// Course keeping for the run-in: the open-loop hull is spirally unstable (docs/vehicle-model.md),
// so a trial holds its heading before the manoeuvre, as a real trial would.
double heading_hold_rudder(const VehicleState& s, double yaw_ref) {
  return 1.5 * sim::wrap_angle(s.yaw - yaw_ref) + 1.0 * s.r();  // positive rudder turns to port
}

double mean_over(const std::vector<TrialSample>& samples, std::size_t from,
                 double (*field)(const TrialSample&)) {
  double sum = 0.0;
  for (std::size_t i = from; i < samples.size(); ++i)
    sum += field(samples[i]);
  return samples.size() > from ? sum / static_cast<double>(samples.size() - from) : 0.0;
}

// Heading change since the manoeuvre began, unwrapped.
std::vector<double> unwrapped_heading(const std::vector<TrialSample>& samples, std::size_t start) {
  std::vector<double> out;
  double acc = 0.0, prev = samples[start].state.yaw;
  for (std::size_t i = start; i < samples.size(); ++i) {
    acc += sim::wrap_angle(samples[i].state.yaw - prev);
    prev = samples[i].state.yaw;
    out.push_back(acc);
  }
  return out;
}

void summarize_turn(const std::vector<TrialSample>& samples, std::size_t start,
                    nlohmann::json& out) {
  const std::vector<double> dpsi = unwrapped_heading(samples, start);
  const sim::Vec3 p0 = samples[start].state.position;
  const double psi0 = samples[start].state.yaw;
  const sim::Vec3 ahead(std::cos(psi0), std::sin(psi0), 0.0),
      side(-std::sin(psi0), std::cos(psi0), 0.0);
  for (std::size_t i = 0; i < dpsi.size(); ++i) {
    const sim::Vec3 d = samples[start + i].state.position - p0;
    if (!out.contains("advance_m") && std::abs(dpsi[i]) >= sim::kPi / 2) {
      out["advance_m"] = d.dot(ahead);
      out["transfer_m"] = std::abs(d.dot(side));
    }
    if (!out.contains("tactical_diameter_m") && std::abs(dpsi[i]) >= sim::kPi) {
      out["tactical_diameter_m"] = std::abs(d.dot(side));
    }
  }
  // Steady diameter from the extent of the last full circle, measured on the track itself.
  const double total = std::abs(dpsi.back());
  if (total >= 2.0 * sim::kPi + 1.0) {
    std::size_t first = dpsi.size() - 1;
    while (first > 0 && std::abs(dpsi.back() - dpsi[first]) < 2.0 * sim::kPi)
      --first;
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (std::size_t i = first; i < dpsi.size(); ++i) {
      const sim::Vec3& p = samples[start + i].state.position;
      xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
      ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
    }
    out["steady_diameter_m"] = 0.5 * ((xmax - xmin) + (ymax - ymin));
    const std::size_t last10 = samples.size() - 100;
    out["steady_yaw_rate_deg_s"] =
        rad_to_deg(mean_over(samples, last10, [](const TrialSample& s) { return s.state.r(); }));
  }
}

}  // namespace

TrialResult run_trial(const TrialOptions& o) {
  sim::Remus100Parameters params;
  if (o.neutrally_buoyant) params = params.neutrally_buoyant();
  auto model = std::make_shared<const sim::Remus100>(params);
  VehicleState start;
  start.position = sim::Vec3(0, 0, o.start_depth);
  start.velocity[0] = std::sqrt(o.thrust / -params.x_uu);  // start near the steady surge speed
  start.actuators.thrust = o.thrust;
  sim::Simulator simulator(model, sim::Ocean(o.ocean), start, o.seed);

  const double dt = model->control_step();
  const auto run_in_steps = static_cast<std::size_t>(std::lround(o.run_in / dt));
  const auto total_steps = run_in_steps + static_cast<std::size_t>(std::lround(o.duration / dt));
  const double fin = deg_to_rad(o.fin_angle_deg);

  TrialResult result;
  result.samples.push_back({simulator.state(), simulator.ocean_state().current});
  double zigzag_direction = 1.0, zigzag_psi0 = 0.0;
  std::vector<double> overshoots_deg;
  double excursion = 0.0;
  int flips = 0;
  for (std::size_t k = 0; k < total_steps; ++k) {
    const VehicleState& s = simulator.state();
    ActuatorCommand cmd{o.thrust, 0.0, 0.0};
    if (o.hold_depth && o.kind != TrialKind::dive)
      cmd.stern_plane = depth_hold_stern_plane(s, o.start_depth);
    const bool manoeuvring = k >= run_in_steps;
    if (!manoeuvring) cmd.rudder = heading_hold_rudder(s, start.yaw);
    if (manoeuvring) {
      if (k == run_in_steps) zigzag_psi0 = s.yaw;
      switch (o.kind) {
        case TrialKind::turn:
          cmd.rudder = -fin;
          break;  // negative rudder turns to starboard
        case TrialKind::dive:
          cmd.stern_plane = fin;
          break;
        case TrialKind::zigzag: {
          const double change = sim::wrap_angle(s.yaw - zigzag_psi0);
          if (change * zigzag_direction >= deg_to_rad(o.zigzag_switch_deg)) {
            // The heading keeps swinging past the switch angle after each flip: that is the
            // overshoot.
            if (flips++ > 0) overshoots_deg.push_back(rad_to_deg(excursion) - o.zigzag_switch_deg);
            zigzag_direction = -zigzag_direction;
            excursion = 0.0;
          }
          excursion = std::max(excursion, -change * zigzag_direction);
          cmd.rudder = -zigzag_direction * fin;
          break;
        }
      }
    }
    if (simulator.step(cmd) != sim::StepStatus::ok) break;
    result.samples.push_back({simulator.state(), simulator.ocean_state().current});
  }
  result.status = simulator.status();

  nlohmann::json& j = result.summary;
  const char* names[] = {"turn", "zigzag", "dive"};
  j["trial"] = names[static_cast<int>(o.kind)];
  j["status"] = sim::to_string(result.status);
  j["simulated_s"] = simulator.state().time;
  j["thrust_N"] = o.thrust;
  j["fin_angle_deg"] = o.fin_angle_deg;
  j["seed"] = o.seed;
  const std::size_t n = result.samples.size();
  const std::size_t tail = n > 100 ? n - 100 : 0;
  j["final_speed_m_s"] = result.samples.back().state.velocity.head<3>().norm();
  j["run_in_speed_m_s"] = result.samples[std::min(run_in_steps, n - 1)].state.u();
  j["depth_change_m"] = result.samples.back().state.position.z() - o.start_depth;
  if (n <= run_in_steps + 1) return result;
  if (o.kind == TrialKind::turn) summarize_turn(result.samples, run_in_steps, j);
  if (o.kind == TrialKind::zigzag && !overshoots_deg.empty()) {
    j["first_overshoot_deg"] = overshoots_deg[0];
    if (overshoots_deg.size() > 1) j["second_overshoot_deg"] = overshoots_deg[1];
  }
  if (o.kind == TrialKind::dive) {
    j["steady_pitch_deg"] = rad_to_deg(
        mean_over(result.samples, tail, [](const TrialSample& s) { return s.state.pitch; }));
    j["steady_descent_rate_m_s"] =
        (result.samples.back().state.position.z() - result.samples[tail].state.position.z()) /
        (result.samples.back().state.time - result.samples[tail].state.time);
  }
  return result;
}

}  // namespace auvnav::apps
