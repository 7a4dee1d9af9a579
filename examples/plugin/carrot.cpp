// "carrot": a user's controller as a plugin. It chases a point a few metres ahead on the line to
// the target and steps sideways from the nearest obstacle, with its own proportional loops: a
// minimal example of the Controller interface, parameters and registration, not a good pilot.
#include <algorithm>
#include <cmath>
#include <memory>

#include <auvnav/controllers/registry.hpp>

namespace {

using auvnav::controllers::Controller;
using auvnav::controllers::MissionContext;
using auvnav::controllers::Parameters;
using auvnav::controllers::Perception;
using auvnav::sim::ActuatorCommand;
using auvnav::sim::Vec3;

class Carrot final : public Controller {
 public:
  explicit Carrot(const Parameters& p)
      : thrust_(p.number_in("thrust", 4.5, 3.0, 6.0)),
        gain_(p.number_in("gain", 1.5, 0.1, 10.0)),
        dodge_(p.number_in("dodge_distance", 6.0, 0.0, 50.0)) {}

  void reset(const MissionContext&) override {}

  ActuatorCommand act(const Perception& p) override {
    const auvnav::sim::VehicleState& s = *p.vehicle;
    Vec3 aim = p.target->position;
    if (!p.nearest->empty() && p.nearest->front().distance < dodge_) {
      // Push the aim point away from the nearest obstacle, harder the closer it is.
      const Vec3 away = (s.position - p.nearest->front().center).normalized();
      aim += (dodge_ - p.nearest->front().distance) * 3.0 * away;
    }
    const Vec3 d = aim - s.position;
    const double heading = std::atan2(d.y(), d.x());
    const double pitch = -std::atan2(d.z(), std::hypot(d.x(), d.y()));
    const double heading_error = std::remainder(heading - s.yaw, 2.0 * M_PI);
    // Negative rudder turns to starboard; positive stern plane pitches the nose down.
    return {thrust_, -gain_ * (std::clamp(pitch, -0.6, 0.6) - s.pitch) + s.q(),
            -gain_ * heading_error + s.r()};
  }

 private:
  double thrust_, gain_, dodge_;
};

void register_carrot(auvnav::controllers::Registry& registry) {
  registry.add("carrot", "example plugin: chase the target, step away from the nearest obstacle",
               [](const Parameters& p) { return std::make_unique<Carrot>(p); });
}

}  // namespace

AUVNAV_CONTROLLER_PLUGIN(register_carrot)
