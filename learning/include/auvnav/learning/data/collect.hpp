// Dataset collection: any controllers (built-in, learned, plugins) flown over the seeded missions
// of a suite through the same episode loop as `auvnav run`, every step recorded as a transition
// of the paper's MDP. For controllers that command the actuators directly, the recorded action
// is the increment the vehicle actually applied (after its limits), scaled to [-1, 1].
#pragma once

#include <nlohmann/json.hpp>

#include <auvnav/learning/data/dataset.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/missions/compare.hpp>

namespace auvnav::learning {

struct CollectSettings {
  std::vector<std::string> controllers;
  int episodes = 100;  // tasks 0..episodes-1 of the suite, each flown by every controller
  missions::Shard shard;
  int threads = 2;
  bool progress = true;
  RewardSettings reward;
};

// Episodes in the order (task, controller); episode id = task * controllers + controller, so
// the shards of a collection merge back into exactly the unsharded dataset. `about` goes into
// the metadata (suite file, command line).
Dataset collect_dataset(const missions::ScenarioFamily& suite, const CollectSettings& settings,
                        const missions::ControllerMaker& make, const nlohmann::json& about);

}  // namespace auvnav::learning
