// The learned policies' observations: layouts defined once, named and versioned. Every
// checkpoint, dataset and replay file stores its layout's name, version and width, and a policy
// is never fed another layout (learning/src/mdp/observation.cpp, docs/learning.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <auvnav/controllers/controller.hpp>

namespace auvnav::learning {

constexpr int kActionWidth = 3;
constexpr int kPaperObservationWidth = 30;  // kPaperLayout.width

// One observation, ObservationLayout::width numbers.
using Observation = std::vector<float>;

// A named, versioned encoding of what a controller perceives into numbers of order one. Angles
// are relative to the vehicle's heading and pitch, so a policy is invariant to where it points in
// the earth frame. Non-finite numbers (a diverged state) are encoded as 0: its transition is
// terminal, but NaN * 0 is NaN in a Bellman target, and datasets refuse non-finite values.
struct ObservationLayout {
  const char* name;
  int version;
  int width;
  int command_offset;  // where the previous actuator command's three numbers start
  // The sonar the layout reads (the default maps::SonarSpec); a mission that carries none is
  // given it, one that carries another is refused (fit_sonar).
  bool needs_sonar;
  // Writes `width` numbers to `out`. Reads p.vehicle, p.target, p.next_target, p.nearest (the
  // first two), and, for layouts that need them, p.sonar and p.map's moving obstacles.
  void (*encode)(const controllers::Perception& p, float* out);
};

// auvnav-paper v1: the paper's state (eq. 25-29), 30 numbers:
//   vehicle   [u/2, v/0.5, w/0.5, q/0.5, r/0.5, sin(theta), cos(theta)]                  7
//   obstacle i (the 2 nearest, nearest first; absent ones read as far and small)        8 each
//             [sin(bearing - psi), cos(bearing - psi), sin(elevation - theta),
//              min(d, 20)/20, radius/4, velocity in the heading frame (3) / 1.2]
//   target    [sin(psi_g - psi), cos(psi_g - psi), sin(theta_g - theta), min(d_g, 60)/60]  4
//   previous actuator command [(T - 4.5)/1.5, delta_s/0.5236, delta_r/0.5236]            3
// psi_g includes the sideslip correction of eq. 31.
extern const ObservationLayout kPaperLayout;

// auvnav-sonar v1: what a vehicle with a forward-looking sonar and a tracker knows, 170 numbers:
//   vehicle        as auvnav-paper                                                        7
//   ground velocity over ground (DVL), in the heading frame / 2                           3
//   target         as auvnav-paper, but psi_g is the course over ground that points at
//                  the target (the current's crab angle included, los_angles with the
//                  ground velocity)                                                      4
//   next target    the same four numbers for the target after it (the last: itself)       4
//   previous actuator command as auvnav-paper                                             3
//   sonar fan      range / max_range per beam, 1 where nothing returned, in the beam order
//                  of maps/sonar.hpp (row by row from the top, port to starboard) of the
//                  default 16 x 8 beam, 120 x 30 deg, 40 m fan                          128
//   moving i       the 3 nearest moving obstacles within 40 m, nearest first, from ground
//                  truth (what a tracker on the sonar's returns would report):           7 each
//                  [relative position in the heading frame (x ahead, y starboard, z down)
//                   / 40, velocity in the heading frame / 1.2, radius / 4]; absent ones
//                  read [1, 0, 0, 0, 0, 0, 0]
extern const ObservationLayout kSonarLayout;

// Every layout this build encodes, auvnav-paper first.
const std::vector<const ObservationLayout*>& observation_layouts();

// The layout called `name`. @throws std::invalid_argument naming `what` (the file or key that
// named it) and the layouts there are.
const ObservationLayout& observation_layout(const std::string& name, const std::string& what);

// The layout's observation of `p`.
Observation encode_observation(const ObservationLayout& layout, const controllers::Perception& p);
// The auvnav-paper observation of `p`.
inline Observation encode_observation(const controllers::Perception& p) {
  return encode_observation(kPaperLayout, p);
}

// Checks that (name, version, width) is a layout this build encodes and returns it; `what` names
// the file or model being checked. @throws std::runtime_error naming `what` and the layouts there
// are otherwise.
const ObservationLayout& require_layout(const std::string& name, int version, int width,
                                        const std::string& what);
// The same, and that it is `expected`. @throws std::runtime_error naming both.
void require_layout(const ObservationLayout& expected, const std::string& name, int version,
                    int width, const std::string& what);

// The sonar a mission flown with `layout` carries: the mission's own (none for layouts that need
// none), or the layout's when the mission carries none.
// @throws std::invalid_argument naming `what` (the mission) when the layout needs a sonar and the
// mission carries another one.
std::optional<maps::SonarSpec> fit_sonar(const ObservationLayout& layout,
                                         const std::optional<maps::SonarSpec>& mission_sonar,
                                         const std::string& what);

}  // namespace auvnav::learning
