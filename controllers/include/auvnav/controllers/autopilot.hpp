// The inner loops every classical controller shares: heading by rudder, pitch by stern plane,
// speed by thrust, with gains scheduled on speed (fin forces grow with u^2).
#pragma once

#include <auvnav/controllers/guidance.hpp>
#include <auvnav/controllers/parameters.hpp>

namespace auvnav::controllers {

struct AutopilotSettings {
  PidGains heading{1.5, 0.05, 1.0, 0.1};  // rudder (rad) per rad of heading error; kd on r
  PidGains pitch{2.0, 0.3, 1.5, 0.25};    // stern plane (rad) per rad of pitch error; kd on q
  PidGains speed{8.0, 1.0, 0.0, 1.0};     // thrust (N) per m/s of speed error, on top of drag
  double nominal_speed = 1.5;             // m/s at which the fin gains apply unscaled
  double max_pitch = 0.7;                 // rad (40 deg): pitch references are clamped to +-this
  double drag_coefficient = 1.62;         // |X_uu|: thrust feed-forward 1.62 u^2 holds a speed

  // Reads every field from `p` ("heading_kp", "pitch_ki", "speed_kd", "max_pitch", ...).
  static AutopilotSettings from(const Parameters& p);
};

struct AutopilotReference {
  double heading = 0.0;  // rad
  double pitch = 0.0;    // rad, positive nose up
  double speed = 1.5;    // m/s through the water
};

class Autopilot {
 public:
  explicit Autopilot(const AutopilotSettings& settings = {}) : settings_(settings) {}
  void reset() { heading_ = pitch_ = speed_ = {}; }
  sim::ActuatorCommand command(const sim::VehicleState& s, const AutopilotReference& ref,
                               double dt);
  const AutopilotSettings& settings() const { return settings_; }

 private:
  AutopilotSettings settings_;
  PidState heading_, pitch_, speed_;
};

}  // namespace auvnav::controllers
