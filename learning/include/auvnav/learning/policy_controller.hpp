// Trained actors as controllers: `sac` (the shipped SAC policy by default) and `policy` (any
// actor folder). They build the observation, run the actor deterministically (tanh of the mean)
// and turn the action into actuator increments, through the same episode loop as every
// controller.
#pragma once

#include <auvnav/controllers/registry.hpp>

namespace auvnav::learning {

// Registers `sac`, `cql` and `policy` (parameter `model`: a folder with actor.json and actor.pt;
// defaults models/sac and models/cql, resolved against the current folder and then the
// installed data folder).
void register_learning_controllers(controllers::Registry& registry);

}  // namespace auvnav::learning
