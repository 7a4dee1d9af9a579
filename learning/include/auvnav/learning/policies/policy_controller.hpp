// Trained actors as controllers: `sac`, `cql`, `iql` (the shipped policies by default) and
// `policy` (any actor folder), and `torchscript`. They build the observation, run the actor
// (tanh of the mean; with `explore=true` a draw from its Gaussian; with `proposals=N` the
// critics' choice among the mean and N - 1 draws) and turn the action into actuator increments,
// through the same episode loop as every controller.
#pragma once

#include <auvnav/controllers/registry.hpp>

namespace auvnav::learning {

// Registers `sac`, `cql`, `iql` and `policy` (parameter `model`: a folder with actor.json and
// actor.pt, and critics.pt for `proposals`; defaults models/sac, models/cql, models/iql and
// models/sac, resolved as resolve_policy_folder does; parameters `explore`, `seed` and
// `proposals`, explore and proposals > 1 exclusive), `torchscript` (parameter `model`: the .pt
// file, default models/cql/policy.ts.pt, as given or in the installed data folder), and `select`
// (selector_controller.hpp). Each factory throws controllers::ConfigError naming the parameter
// or the model when a controller cannot be built from what it is given; a TorchScript module
// that declares another observation layout is refused with std::runtime_error naming the file.
void register_learning_controllers(controllers::Registry& registry);

// Parameter `model` (or `fallback`) as a policy folder: as given, else in the installed data
// folder. @throws controllers::ConfigError when neither has an actor.json.
std::string resolve_policy_folder(const controllers::Parameters& p, const std::string& fallback);

}  // namespace auvnav::learning
