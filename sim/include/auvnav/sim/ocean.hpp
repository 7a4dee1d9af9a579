// The water around the vehicle: an ocean current in the earth frame and Gaussian disturbance
// forces on the body, both drawn from the episode's seeded generator.
#pragma once

#include <auvnav/sim/rng.hpp>
#include <auvnav/sim/types.hpp>

namespace auvnav::sim {

struct OceanParameters {
  // Mean current over ground, NED, m/s.
  Vec3 current_mean = Vec3::Zero();
  // First-order Gauss-Markov variation around the mean: stationary standard deviation per axis
  // (m/s) and correlation time (s). Zero sigma gives a constant current.
  Vec3 current_sigma = Vec3::Zero();
  double current_time_constant = 60.0;
  // Gaussian disturbance forces and moments on the body, [X, Y, Z, M, N] (N, N m): standard
  // deviation of the value drawn anew each control step and held over it.
  Force5 disturbance_sigma = Force5::Zero();
};

// What the ocean is doing now. A value, like VehicleState.
struct OceanState {
  Vec3 current = Vec3::Zero();
  Force5 disturbance = Force5::Zero();
};

class Ocean {
 public:
  // Checks the parameters; throws std::invalid_argument naming the bad field.
  explicit Ocean(const OceanParameters& params = {});

  const OceanParameters& parameters() const { return params_; }

  // A start drawn from the stationary distribution (the mean when sigma is zero).
  OceanState initial_state(Rng& rng) const;

  // The state one step of dt later. The Gauss-Markov process is discretized exactly, so its
  // statistics do not depend on dt.
  OceanState next(const OceanState& state, double dt, Rng& rng) const;

 private:
  OceanParameters params_;
};

}  // namespace auvnav::sim
