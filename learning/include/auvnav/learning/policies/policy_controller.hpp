// Trained policies as controllers: the shipped ones by name (shipped_policies(): `cql` is the
// paper's method), `policy` (any actor folder) and `torchscript`. They build the observation, run
// the actor (tanh of the mean; with `explore=true` a draw from its Gaussian; with `proposals=N`
// the critics' choice among the mean and N - 1 draws) and turn the action into actuator
// increments, through the same episode loop as every controller.
#pragma once

#include <string>
#include <vector>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {

// Registers every shipped policy by its name: the single-actor ones take parameter `model` (a
// folder with actor.json and actor.pt, and critics.pt for `proposals`; default the shipped
// folder, found as resolve_policy_folder does) and `explore`, `seed`, `proposals` (explore and
// proposals > 1 exclusive); the switching ones take select's parameters over their folder.
// Also `policy` (any actor folder), `torchscript` (parameter `model`: the .pt file) and `select`
// (selector_controller.hpp). Each factory throws controllers::ConfigError naming the parameter
// or the model when a controller cannot be built from what it is given; a TorchScript module
// that declares another observation layout is refused with std::runtime_error naming the file.
void register_learning_controllers(controllers::Registry& registry);

// A trained policy that ships in models/, by the name it is registered under.
struct ShippedPolicy {
  const char* name;         // the controller, e.g. "cql"
  const char* folder;       // its folder in models/, e.g. "cql_heads"
  bool switching;           // flown by select over the folder (heads or members, critics choose)
  const char* description;  // one line
};
// Every shipped policy, the paper's CQL first.
const std::vector<ShippedPolicy>& shipped_policies();

// What a controller that reads `layout` asks of the episode loop: the observation, two nearest
// obstacles, and for a layout that needs a sonar its fan and the map (for the moving obstacles).
controllers::Capabilities layout_capabilities(const ObservationLayout& layout);
// At reset: @throws std::invalid_argument when the vehicle carries a sonar `layout` cannot read
// (fit_sonar).
void require_readable_sonar(const ObservationLayout& layout,
                            const controllers::MissionContext& context);

// Parameter `model` (or `fallback`) as a policy folder, found in sim::model_candidates' order
// (as given, $AUVNAV_MODELS, the data folder's models/). @throws controllers::ConfigError naming
// every place looked at when none has an actor.json.
std::string resolve_policy_folder(const controllers::Parameters& p, const std::string& fallback);

}  // namespace auvnav::learning
