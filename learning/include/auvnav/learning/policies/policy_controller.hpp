// Trained actors as controllers: `sac`, `cql` (the shipped policies by default) and `policy` (any
// actor folder), and `torchscript`. They build the observation, run the actor (tanh of the mean;
// with `explore=true` a draw from its Gaussian; with `proposals=N` the critics' choice among the
// mean and N - 1 draws) and turn the action into actuator increments, through the same episode
// loop as every controller.
#pragma once

#include <auvnav/controllers/registry.hpp>

namespace auvnav::learning {

// Registers `sac`, `cql` and `policy` (parameter `model`: a folder with actor.json and actor.pt,
// and critics.pt for `proposals`; defaults models/sac and models/cql, resolved against the
// current folder and then the installed data folder) and `torchscript`, and `select`
// (selector_controller.hpp).
void register_learning_controllers(controllers::Registry& registry);

// Parameter `model` (or `fallback`) as a policy folder: as given, else in the installed data
// folder. Throws ConfigError when neither has an actor.json.
std::string resolve_policy_folder(const controllers::Parameters& p, const std::string& fallback);

}  // namespace auvnav::learning
