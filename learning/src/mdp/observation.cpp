#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <auvnav/controllers/guidance.hpp>
#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {
namespace {

float f(double x) {
  return static_cast<float>(x);
}

}  // namespace

Observation encode_observation(const controllers::Perception& p) {
  const sim::VehicleState& s = *p.vehicle;
  Observation o{};
  int i = 0;
  o[i++] = f(s.u() / 2.0);
  o[i++] = f(s.v() / 0.5);
  o[i++] = f(s.w() / 0.5);
  o[i++] = f(s.q() / 0.5);
  o[i++] = f(s.r() / 0.5);
  o[i++] = f(std::sin(s.pitch));
  o[i++] = f(std::cos(s.pitch));
  const double cy = std::cos(s.yaw), sy = std::sin(s.yaw);
  for (int k = 0; k < 2; ++k) {
    if (p.nearest && k < static_cast<int>(p.nearest->size())) {
      const maps::NearbyObstacle& ob = (*p.nearest)[static_cast<std::size_t>(k)];
      const double rel = ob.bearing - s.yaw;
      o[i++] = f(std::sin(rel));
      o[i++] = f(std::cos(rel));
      o[i++] = f(std::sin(ob.elevation - s.pitch));
      o[i++] = f(std::clamp(ob.distance, -1.0, 20.0) / 20.0);
      o[i++] = f(ob.radius / 4.0);
      // Velocity rotated into the heading frame (x ahead, y to starboard, z down).
      o[i++] = f((cy * ob.velocity.x() + sy * ob.velocity.y()) / 1.2);
      o[i++] = f((-sy * ob.velocity.x() + cy * ob.velocity.y()) / 1.2);
      o[i++] = f(ob.velocity.z() / 1.2);
    } else {
      const float far[8] = {0.f, 1.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f};
      for (float x : far)
        o[i++] = x;
    }
  }
  const controllers::LosAngles los = controllers::los_angles(s, p.target->position);
  o[i++] = f(std::sin(los.heading - s.yaw));
  o[i++] = f(std::cos(los.heading - s.yaw));
  o[i++] = f(std::sin(los.elevation - s.pitch));
  o[i++] = f(std::min(los.distance, 60.0) / 60.0);
  o[i++] = f((s.actuators.thrust - 4.5) / 1.5);
  o[i++] = f(s.actuators.stern_plane / sim::deg_to_rad(30));
  o[i++] = f(s.actuators.rudder / sim::deg_to_rad(30));
  // A diverged state still encodes finite numbers: its transition is terminal, but NaN * 0 is
  // NaN in a Bellman target, and datasets refuse non-finite values.
  for (float& x : o)
    if (!std::isfinite(x)) x = 0.f;
  return o;
}

void require_layout(const std::string& name, int version, int width, const std::string& what) {
  if (name == kPaperLayout.name && version == kPaperLayout.version && width == kPaperLayout.width)
    return;
  throw std::runtime_error(what + ": observation layout " + name + " v" + std::to_string(version) +
                           " (" + std::to_string(width) + " numbers), but this auvnav encodes " +
                           kPaperLayout.name + " v" + std::to_string(kPaperLayout.version) + " (" +
                           std::to_string(kPaperLayout.width) + " numbers)");
}

}  // namespace auvnav::learning
