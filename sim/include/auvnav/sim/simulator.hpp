// One vehicle in one ocean, stepped at the control rate: the physical half of an episode.
#pragma once

#include <cstdint>
#include <memory>

#include <auvnav/sim/ocean.hpp>
#include <auvnav/sim/remus100.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::sim {

class Simulator {
 public:
  // The model is shared (immutable); the ocean draws from a generator seeded here.
  Simulator(std::shared_ptr<const Remus100> model, const Ocean& ocean, const VehicleState& start,
            std::uint64_t seed);

  // Applies the actuator request for one control step (limits included) and advances the ocean.
  // After a diverged step the simulator keeps its last state and reports the status again.
  StepStatus step(const ActuatorCommand& requested);

  const VehicleState& state() const { return state_; }
  const OceanState& ocean_state() const { return ocean_state_; }
  const Remus100& model() const { return *model_; }
  StepStatus status() const { return status_; }

 private:
  std::shared_ptr<const Remus100> model_;
  Ocean ocean_;
  Rng rng_;
  VehicleState state_;
  OceanState ocean_state_;
  StepStatus status_ = StepStatus::ok;
};

}  // namespace auvnav::sim
