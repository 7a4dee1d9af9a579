#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <auvnav/controllers/guidance.hpp>
#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {
namespace {

using sim::Vec3;

float f(double x) {
  return static_cast<float>(x);
}

// Rotates an earth-frame vector into the heading frame (x ahead, y to starboard, z down).
Vec3 heading_frame(const Vec3& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() + s * v.y(), -s * v.x() + c * v.y(), v.z()};
}

float* vehicle_numbers(const sim::VehicleState& s, float* o) {
  *o++ = f(s.u() / 2.0), *o++ = f(s.v() / 0.5), *o++ = f(s.w() / 0.5);
  *o++ = f(s.q() / 0.5), *o++ = f(s.r() / 0.5);
  *o++ = f(std::sin(s.pitch)), *o++ = f(std::cos(s.pitch));
  return o;
}

float* target_numbers(const sim::VehicleState& s, const controllers::LosAngles& los, float* o) {
  *o++ = f(std::sin(los.heading - s.yaw));
  *o++ = f(std::cos(los.heading - s.yaw));
  *o++ = f(std::sin(los.elevation - s.pitch));
  *o++ = f(std::min(los.distance, 60.0) / 60.0);
  return o;
}

float* command_numbers(const sim::ActuatorCommand& a, float* o) {
  *o++ = f((a.thrust - 4.5) / 1.5);
  *o++ = f(a.stern_plane / sim::deg_to_rad(30));
  *o++ = f(a.rudder / sim::deg_to_rad(30));
  return o;
}

void zero_non_finite(float* o, int width) {
  for (int i = 0; i < width; ++i)
    if (!std::isfinite(o[i])) o[i] = 0.f;
}

void encode_paper(const controllers::Perception& p, float* out) {
  const sim::VehicleState& s = *p.vehicle;
  float* o = vehicle_numbers(s, out);
  for (int k = 0; k < 2; ++k) {
    if (p.nearest && k < static_cast<int>(p.nearest->size())) {
      const maps::NearbyObstacle& ob = (*p.nearest)[static_cast<std::size_t>(k)];
      const double rel = ob.bearing - s.yaw;
      *o++ = f(std::sin(rel));
      *o++ = f(std::cos(rel));
      *o++ = f(std::sin(ob.elevation - s.pitch));
      *o++ = f(std::clamp(ob.distance, -1.0, 20.0) / 20.0);
      *o++ = f(ob.radius / 4.0);
      const Vec3 v = heading_frame(ob.velocity, s.yaw);
      *o++ = f(v.x() / 1.2), *o++ = f(v.y() / 1.2), *o++ = f(v.z() / 1.2);
    } else {
      const float far[8] = {0.f, 1.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f};
      o = std::copy(far, far + 8, o);
    }
  }
  o = target_numbers(s, controllers::los_angles(s, p.target->position), o);
  command_numbers(s.actuators, o);
  zero_non_finite(out, kPaperLayout.width);
}

constexpr int kSonarLayoutMoving = 3;
constexpr double kTrackerRange = 40.0;  // m, the default sonar's

// The nearest moving obstacles within the tracker's range, as the sonar layout encodes them.
float* moving_numbers(const controllers::Perception& p, float* o) {
  const sim::VehicleState& s = *p.vehicle;
  struct Track {
    double distance;
    Vec3 relative, velocity;
    double radius;
  };
  std::vector<Track> tracks;
  if (p.map) {
    const std::vector<maps::MovingSphere>& moving = p.map->moving();
    const std::vector<maps::Sphere>& now = p.map->moving_now();
    for (std::size_t i = 0; i < now.size(); ++i) {
      const Vec3 rel = now[i].center - s.position;
      const double d = rel.norm() - now[i].radius;
      if (d <= kTrackerRange)
        tracks.push_back({d, rel, moving[i].motion->velocity(p.map->time()), now[i].radius});
    }
  }
  std::sort(tracks.begin(), tracks.end(),
            [](const Track& a, const Track& b) { return a.distance < b.distance; });
  for (int k = 0; k < kSonarLayoutMoving; ++k) {
    if (k < static_cast<int>(tracks.size())) {
      const Track& t = tracks[static_cast<std::size_t>(k)];
      const Vec3 r = heading_frame(t.relative, s.yaw) / kTrackerRange;
      const Vec3 v = heading_frame(t.velocity, s.yaw) / 1.2;
      *o++ = f(r.x()), *o++ = f(r.y()), *o++ = f(r.z());
      *o++ = f(v.x()), *o++ = f(v.y()), *o++ = f(v.z());
      *o++ = f(t.radius / 4.0);
    } else {
      const float none[7] = {1.f, 0.f, 0.f, 0.f, 0.f, 0.f, 0.f};
      o = std::copy(none, none + 7, o);
    }
  }
  return o;
}

void encode_sonar(const controllers::Perception& p, float* out) {
  const sim::VehicleState& s = *p.vehicle;
  float* o = vehicle_numbers(s, out);
  const Vec3 g = heading_frame(p.ground_velocity, s.yaw) / 2.0;
  *o++ = f(g.x()), *o++ = f(g.y()), *o++ = f(g.z());
  o = target_numbers(s, controllers::los_angles(s, p.target->position, p.ground_velocity), o);
  const controllers::Target* next = p.next_target ? p.next_target : p.target;
  o = target_numbers(s, controllers::los_angles(s, next->position, p.ground_velocity), o);
  o = command_numbers(s.actuators, o);
  const maps::SonarSpec fan;
  const int beams = fan.beam_count();
  if (p.sonar && static_cast<int>(p.sonar->ranges.size()) == beams) {
    for (int b = 0; b < beams; ++b) {
      const auto i = static_cast<std::size_t>(b);
      *o++ = p.sonar->returned[i] ? f(p.sonar->ranges[i] / fan.max_range) : 1.f;
    }
  } else {
    o = std::fill_n(o, beams, 1.f);
  }
  moving_numbers(p, o);
  zero_non_finite(out, kSonarLayout.width);
}

std::string layout_names() {
  std::string names;
  for (const ObservationLayout* l : observation_layouts())
    names += std::string(names.empty() ? "" : ", ") + l->name + " v" + std::to_string(l->version) +
             " (" + std::to_string(l->width) + " numbers)";
  return names;
}

}  // namespace

const ObservationLayout kPaperLayout{"auvnav-paper", 1,           kPaperObservationWidth, 27,
                                     false,          encode_paper};
const ObservationLayout kSonarLayout{
    "auvnav-sonar",
    1,
    7 + 3 + 4 + 4 + 3 + maps::SonarSpec{}.beam_count() + 7 * kSonarLayoutMoving,
    18,
    true,
    encode_sonar};

const std::vector<const ObservationLayout*>& observation_layouts() {
  static const std::vector<const ObservationLayout*> all{&kPaperLayout, &kSonarLayout};
  return all;
}

const ObservationLayout& observation_layout(const std::string& name, const std::string& what) {
  for (const ObservationLayout* l : observation_layouts())
    if (name == l->name) return *l;
  throw std::invalid_argument(what + ": no observation layout '" + name +
                              "'; there are: " + layout_names());
}

Observation encode_observation(const ObservationLayout& layout, const controllers::Perception& p) {
  Observation o(static_cast<std::size_t>(layout.width));
  layout.encode(p, o.data());
  return o;
}

const ObservationLayout& require_layout(const std::string& name, int version, int width,
                                        const std::string& what) {
  for (const ObservationLayout* l : observation_layouts())
    if (name == l->name && version == l->version && width == l->width) return *l;
  throw std::runtime_error(what + ": observation layout " + name + " v" + std::to_string(version) +
                           " (" + std::to_string(width) + " numbers), but this auvnav encodes " +
                           layout_names());
}

void require_layout(const ObservationLayout& expected, const std::string& name, int version,
                    int width, const std::string& what) {
  if (name == expected.name && version == expected.version && width == expected.width) return;
  throw std::runtime_error(what + ": observation layout " + name + " v" + std::to_string(version) +
                           " (" + std::to_string(width) + " numbers), but " + expected.name + " v" +
                           std::to_string(expected.version) + " (" +
                           std::to_string(expected.width) + " numbers) is expected here");
}

std::optional<maps::SonarSpec> fit_sonar(const ObservationLayout& layout,
                                         const std::optional<maps::SonarSpec>& mission_sonar,
                                         const std::string& what) {
  if (!layout.needs_sonar) return mission_sonar;
  const maps::SonarSpec fan;
  if (!mission_sonar) return fan;
  const maps::SonarSpec& m = *mission_sonar;
  if (m.horizontal_beams != fan.horizontal_beams || m.vertical_beams != fan.vertical_beams ||
      m.horizontal_fov_deg != fan.horizontal_fov_deg ||
      m.vertical_fov_deg != fan.vertical_fov_deg || m.max_range != fan.max_range)
    throw std::invalid_argument(
        what + ": the mission's sonar (" + std::to_string(m.horizontal_beams) + " x " +
        std::to_string(m.vertical_beams) + " beams) is not the " + std::string(layout.name) +
        " layout's fan (16 x 8 beams, 120 x 30 deg, 40 m); leave the sonar out and it is fitted");
  return mission_sonar;
}

}  // namespace auvnav::learning
