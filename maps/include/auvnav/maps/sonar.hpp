// A forward-looking sonar: a fan of beams from the vehicle's nose that reports, for each beam, the
// range to the first obstacle of the world map (static cells and moving spheres) with Gaussian
// range noise. The model (SonarSpec, Sonar) is apart from its state (SonarState), as the
// vehicle's parameters are apart from its state.
//
// Beam geometry. The body frame is NED-style: x forward, y starboard, z down. Beams are laid out
// in rows and columns, beam index = row * horizontal_beams + column: rows from the top (most
// upward) to the bottom, columns from port to starboard, so beam 0 is the top port beam and the
// last one the bottom starboard beam. Each field of view is cut into equal slices, a beam at the
// centre of each: column c has azimuth a (starboard positive), row r elevation e (up positive),
//   a = -hfov / 2 + (c + 1/2) hfov / horizontal_beams
//   e = vfov / 2 - (r + 1/2) vfov / vertical_beams
//   direction = (cos e cos a, cos e sin a, -sin e)
// (a single column looks straight ahead, a single row level). To the earth frame the directions
// turn by R = Rz(yaw) Ry(pitch) Rx(roll), the simulator's ZYX rotation (sim::body_to_earth)
// with roll.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <auvnav/maps/geometry.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::maps {

// The defaults follow the forward-looking multibeam imaging sonars carried by small AUVs:
// about 120-130 deg across, 20-30 deg vertically, tens of metres of range at a few to tens of
// scans a second, range precision of centimetres. 16 x 8 beams is a coarse sampling of such a
// fan, enough for obstacle avoidance.
struct SonarSpec {
  int horizontal_beams = 16;        // columns, port to starboard
  int vertical_beams = 8;           // rows, top to bottom
  double horizontal_fov_deg = 120;  // the fan's full width, deg
  double vertical_fov_deg = 30;     // and height, deg
  double max_range = 40;            // m; no return beyond
  double range_noise = 0.05;        // standard deviation of the range of a return, m
  double update_rate = 10;          // scans per second, Hz

  constexpr int beam_count() const { return horizontal_beams * vertical_beams; }
};

constexpr int kMaxSonarBeams = 4096;  // horizontal x vertical

// Throws std::invalid_argument naming `what` (e.g. "sonar"), the field, its value and the allowed
// range: beam counts >= 1 with at most kMaxSonarBeams in all, horizontal_fov_deg in (0, 360],
// vertical_fov_deg in (0, 180), max_range finite > 0, range_noise finite >= 0, update_rate
// finite > 0.
void validate_sonar(const SonarSpec& spec, const std::string& what);

// The beams' unit directions in the body frame, in beam order (see the top of this file).
std::vector<Vec3> sonar_beam_directions(const SonarSpec& spec);

// Body to earth (NED) with roll: Rz(yaw) Ry(pitch) Rx(roll), i.e. sim::body_to_earth(pitch, yaw)
// times the roll about body x.
Eigen::Matrix3d body_to_earth_rpy(double roll, double pitch, double yaw);

// One scan. A beam without an obstacle within max_range ("no return") has returned[i] == 0 and
// range max_range; a return's range is in [0, max_range] (noise clamped), so a return can also
// read max_range: `returned` tells them apart. Normalising the ranges is the consumer's job.
struct SonarScan {
  double time = 0.0;                   // s, when it was taken
  Vec3 origin = Vec3::Zero();          // earth frame, m
  std::vector<Vec3> directions;        // unit, earth frame, per beam
  std::vector<double> ranges;          // m, per beam
  std::vector<std::uint8_t> returned;  // 1 where an obstacle echoed within max_range
};

// What a sonar carries between scans: when the next one is due and the latest scan.
struct SonarState {
  // The time the next scan is due; -infinity until the first, which is due at once.
  double next_due = -std::numeric_limits<double>::infinity();
  bool has_scan = false;
  SonarScan last;
};

class Sonar {
 public:
  // Throws std::invalid_argument (validate_sonar with what = "sonar") for a bad spec.
  explicit Sonar(const SonarSpec& spec);

  const SonarSpec& spec() const { return spec_; }
  int beam_count() const { return spec_.beam_count(); }
  const std::vector<Vec3>& body_directions() const { return body_; }
  double period() const { return 1.0 / spec_.update_rate; }

  // Scans `map` from `position` (earth frame; the sonar sits at the body origin) at attitude
  // roll, pitch, yaw (rad). With `noise` and a range_noise > 0 each return gets range_noise
  // times a standard normal added, then is clamped to [0, max_range]; no return gets none.
  // The normals come in Box-Muller pairs from noise->uniform() (two draws per two returns, in
  // beam order; the first of each pair is what noise->normal() would give), half the cost of
  // one normal() each. Without `noise` the ranges are exact.
  SonarScan scan(const WorldMap& map, const Vec3& position, double roll, double pitch, double yaw,
                 sim::Rng* noise) const;
  // The same into `out`, reusing its storage (out.time is left as it was).
  void scan(const WorldMap& map, const Vec3& position, double roll, double pitch, double yaw,
            sim::Rng* noise, SonarScan& out) const;

  // Scans are due on a fixed schedule of period() from the first one, whatever the caller's time
  // step: due at t when t >= next_due (to 1e-9 of a period, so steps that add up to a period in
  // floating point still count). A late call scans once and the schedule moves to the first slot
  // after t; it does not catch up.
  bool due(const SonarState& state, double t) const;
  // Scans into state.last when due at t and returns whether it did.
  bool update(SonarState& state, double t, const WorldMap& map, const Vec3& position, double roll,
              double pitch, double yaw, sim::Rng* noise) const;

 private:
  SonarSpec spec_;
  std::vector<Vec3> body_;
};

}  // namespace auvnav::maps
