#include <stdexcept>
#include <utility>

#include <auvnav/sim/simulator.hpp>

namespace auvnav::sim {

Simulator::Simulator(std::shared_ptr<const Remus100> model, const Ocean& ocean,
                     const VehicleState& start, std::uint64_t seed)
    : model_(std::move(model)), ocean_(ocean), rng_(seed), state_(start) {
  if (!model_) throw std::invalid_argument("Simulator: the vehicle model is null");
  // Actuators start inside their ranges: a start outside them is clamped, as the hardware would.
  state_.actuators = model_->apply_limits(start.actuators, start.actuators);
  ocean_state_ = ocean_.initial_state(rng_);
}

StepStatus Simulator::step(const ActuatorCommand& requested) {
  if (status_ != StepStatus::ok) return status_;
  StepInputs inputs{ocean_state_.current, ocean_state_.disturbance};
  StepResult result = model_->step(state_, requested, inputs);
  status_ = result.status;
  if (status_ != StepStatus::ok) return status_;
  state_ = result.state;
  ocean_state_ = ocean_.next(ocean_state_, model_->control_step(), rng_);
  return status_;
}

}  // namespace auvnav::sim
