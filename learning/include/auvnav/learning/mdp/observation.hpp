// The learned policies' observation: the paper's state (eq. 25-29) in an encoding that learns
// well, defined once, named and versioned. Every checkpoint and dataset stores the layout's name,
// version and width, and a policy is never fed another layout (learning/src/mdp/observation.cpp,
// docs/learning.md).
#pragma once

#include <array>
#include <string>

#include <auvnav/controllers/controller.hpp>

namespace auvnav::learning {

// What names an observation layout in checkpoints, datasets and policy folders.
struct ObservationLayout {
  const char* name;
  int version;
  int width;
};

// auvnav-paper v1: 30 numbers, all of order one:
//   vehicle   [u/2, v/0.5, w/0.5, q/0.5, r/0.5, sin(theta), cos(theta)]                  7
//   obstacle i (the 2 nearest, nearest first; absent ones read as far and small)        8 each
//             [sin(bearing - psi), cos(bearing - psi), sin(elevation - theta),
//              min(d, 20)/20, radius/4, velocity in the heading frame (3) / 1.2]
//   target    [sin(psi_g - psi), cos(psi_g - psi), sin(theta_g - theta), min(d_g, 60)/60]  4
//   previous actuator command [(T - 4.5)/1.5, delta_s/0.5236, delta_r/0.5236]            3
// Angles are relative to the vehicle's heading and pitch, so the policy is invariant to where
// it points in the earth frame; psi_g includes the sideslip correction of eq. 31.
constexpr ObservationLayout kPaperLayout{"auvnav-paper", 1, 30};
constexpr int kObservationWidth = 30;
constexpr int kActionWidth = 3;

using Observation = std::array<float, kObservationWidth>;

// The kPaperLayout observation of what `p` perceives (p.vehicle and p.target must be set; the
// first two of p.nearest, if any). Non-finite numbers (a diverged state) are encoded as 0.
Observation encode_observation(const controllers::Perception& p);

// Checks that (name, version, width) is the layout this build encodes; `what` names the file or
// model being checked. @throws std::runtime_error naming `what` and both layouts otherwise.
void require_layout(const std::string& name, int version, int width, const std::string& what);

}  // namespace auvnav::learning
