#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <auvnav/maps/sonar.hpp>
#include <auvnav/sim/types.hpp>

#include "checks.hpp"

namespace auvnav::maps {
namespace {

using detail::require;

}  // namespace

void validate_sonar(const SonarSpec& s, const std::string& what) {
  require(s.horizontal_beams >= 1 && s.horizontal_beams <= kMaxSonarBeams, what, "horizontal_beams",
          s.horizontal_beams, "an integer in [1, 4096]");
  require(s.vertical_beams >= 1 && s.vertical_beams <= kMaxSonarBeams, what, "vertical_beams",
          s.vertical_beams, "an integer in [1, 4096]");
  const double beams = static_cast<double>(s.horizontal_beams) * s.vertical_beams;
  require(beams <= kMaxSonarBeams, what, "horizontal_beams * vertical_beams", beams,
          "at most 4096 beams");
  require(std::isfinite(s.horizontal_fov_deg) && s.horizontal_fov_deg > 0 &&
              s.horizontal_fov_deg <= 360,
          what, "horizontal_fov_deg", s.horizontal_fov_deg, "an angle in (0, 360] deg");
  require(std::isfinite(s.vertical_fov_deg) && s.vertical_fov_deg > 0 && s.vertical_fov_deg < 180,
          what, "vertical_fov_deg", s.vertical_fov_deg, "an angle in (0, 180) deg");
  require(std::isfinite(s.max_range) && s.max_range > 0, what, "max_range", s.max_range,
          "a finite range > 0 m");
  require(std::isfinite(s.range_noise) && s.range_noise >= 0, what, "range_noise", s.range_noise,
          "a finite standard deviation >= 0 m");
  require(std::isfinite(s.update_rate) && s.update_rate > 0, what, "update_rate", s.update_rate,
          "a finite rate > 0 Hz");
}

std::vector<Vec3> sonar_beam_directions(const SonarSpec& spec) {
  validate_sonar(spec, "sonar");
  const double hfov = sim::deg_to_rad(spec.horizontal_fov_deg);
  const double vfov = sim::deg_to_rad(spec.vertical_fov_deg);
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(spec.beam_count()));
  for (int r = 0; r < spec.vertical_beams; ++r) {
    const double e = 0.5 * vfov - (r + 0.5) * vfov / spec.vertical_beams;
    for (int c = 0; c < spec.horizontal_beams; ++c) {
      const double a = -0.5 * hfov + (c + 0.5) * hfov / spec.horizontal_beams;
      out.emplace_back(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), -std::sin(e));
    }
  }
  return out;
}

Eigen::Matrix3d body_to_earth_rpy(double roll, double pitch, double yaw) {
  return sim::body_to_earth(pitch, yaw) * Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix();
}

Sonar::Sonar(const SonarSpec& spec) : spec_(spec) {
  validate_sonar(spec_, "sonar");
  body_ = sonar_beam_directions(spec_);
}

SonarScan Sonar::scan(const WorldMap& map, const Vec3& position, double roll, double pitch,
                      double yaw, sim::Rng* noise) const {
  SonarScan out;
  scan(map, position, roll, pitch, yaw, noise, out);
  return out;
}

void Sonar::scan(const WorldMap& map, const Vec3& position, double roll, double pitch, double yaw,
                 sim::Rng* noise, SonarScan& out) const {
  const Eigen::Matrix3d r = body_to_earth_rpy(roll, pitch, yaw);
  const std::size_t n = body_.size();
  out.origin = position;
  out.directions.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    out.directions[i] = (r * body_[i]).normalized();  // unit to rounding, as cast_rays checks
  out.ranges.resize(n);
  out.returned.resize(n);
  map.cast_rays(position, out.directions.data(), n, spec_.max_range, out.ranges.data());
  const bool noisy = noise != nullptr && spec_.range_noise > 0;
  double spare = 0.0;  // the second normal of the last Box-Muller pair, if unused
  bool has_spare = false;
  for (std::size_t i = 0; i < n; ++i) {
    double& range = out.ranges[i];
    out.returned[i] = std::isfinite(range) ? 1 : 0;
    if (!out.returned[i]) {
      range = spec_.max_range;
      continue;
    }
    if (!noisy) continue;
    double z = spare;
    if (!has_spare) {  // as sim::Rng::normal() draws, keeping the sine's normal for the next
      const double u1 = 1.0 - noise->uniform(), u2 = noise->uniform();
      const double radius = std::sqrt(-2.0 * std::log(u1)), angle = 2.0 * sim::kPi * u2;
      z = radius * std::cos(angle);
      spare = radius * std::sin(angle);
    }
    has_spare = !has_spare;
    range = std::clamp(range + spec_.range_noise * z, 0.0, spec_.max_range);
  }
}

bool Sonar::due(const SonarState& state, double t) const {
  return t >= state.next_due - 1e-9 * period();
}

bool Sonar::update(SonarState& state, double t, const WorldMap& map, const Vec3& position,
                   double roll, double pitch, double yaw, sim::Rng* noise) const {
  if (!due(state, t)) return false;
  scan(map, position, roll, pitch, yaw, noise, state.last);
  state.last.time = t;
  state.has_scan = true;
  const double p = period();
  if (std::isinf(state.next_due)) {
    state.next_due = t + p;
  } else {  // the first slot of the schedule after t
    state.next_due += p * (std::floor((t - state.next_due) / p + 1e-9) + 1.0);
  }
  return true;
}

}  // namespace auvnav::maps
