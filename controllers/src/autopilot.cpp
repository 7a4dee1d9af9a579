#include <algorithm>
#include <cmath>

#include <auvnav/controllers/autopilot.hpp>

namespace auvnav::controllers {
namespace {

PidGains read_gains(const Parameters& p, const std::string& prefix, PidGains g) {
  g.kp = p.number_in(prefix + "_kp", g.kp, 0.0, 1e3);
  g.ki = p.number_in(prefix + "_ki", g.ki, 0.0, 1e3);
  g.kd = p.number_in(prefix + "_kd", g.kd, 0.0, 1e3);
  g.integral_limit = p.number_in(prefix + "_integral_limit", g.integral_limit, 0.0, 1e3);
  return g;
}

}  // namespace

AutopilotSettings AutopilotSettings::from(const Parameters& p) {
  AutopilotSettings s;
  s.heading = read_gains(p, "heading", s.heading);
  s.pitch = read_gains(p, "pitch", s.pitch);
  s.speed = read_gains(p, "speed", s.speed);
  s.nominal_speed = p.number_in("nominal_speed", s.nominal_speed, 0.1, 5.0);
  s.max_pitch = p.number_in("max_pitch", s.max_pitch, 0.05, 1.2);
  s.drag_coefficient = p.number_in("drag_coefficient", s.drag_coefficient, 0.0, 100.0);
  return s;
}

sim::ActuatorCommand Autopilot::command(const sim::VehicleState& s, const AutopilotReference& ref,
                                        double dt) {
  const AutopilotSettings& c = settings_;
  // Fin forces scale with u^2: scale the fin gains by (u_nominal / u)^2, within [0.5, 2].
  const double u = std::max(s.u(), 0.3);
  const double schedule = std::clamp(std::pow(c.nominal_speed / u, 2), 0.5, 2.0);

  // Negative rudder turns to starboard (positive heading error), so the rudder is minus the PID.
  const double heading_error = sim::wrap_angle(ref.heading - s.yaw);
  const double rudder = -schedule * pid(c.heading, heading_, heading_error, s.r(), dt);
  // Positive stern plane pitches the nose down, so the same holds for pitch.
  const double pitch_ref = std::clamp(ref.pitch, -c.max_pitch, c.max_pitch);
  const double stern = -schedule * pid(c.pitch, pitch_, pitch_ref - s.pitch, s.q(), dt);
  const double thrust =
      c.drag_coefficient * ref.speed * ref.speed + pid(c.speed, speed_, ref.speed - s.u(), 0.0, dt);
  return {thrust, stern, rudder};
}

}  // namespace auvnav::controllers
