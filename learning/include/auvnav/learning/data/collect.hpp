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

// What collect_dataset flies and how: the controller specs as `make` takes them (each one a
// source of the dataset), the shard of the tasks this process flies (as missions::parse_shard
// makes it: count >= 1), the threads, whether to show a progress line on a terminal, and the
// reward the transitions are priced with, the observation layout they are encoded in (a layout
// that needs a sonar flies every mission with its fan, fit_sonar).
struct CollectSettings {
  std::vector<std::string> controllers;
  int episodes = 100;  // tasks 0..episodes-1 of the suite, each flown by every controller
  missions::Shard shard;
  int threads = 2;
  bool progress = true;
  RewardSettings reward;
  const ObservationLayout* layout = &kPaperLayout;
};

// Flies every controller over the suite's tasks of this shard and records every step as a
// transition. Episodes in the order (task, controller); episode id = task * controllers +
// controller, so the shards of a collection merge back into exactly the unsharded dataset.
// Episodes that end before a first step hold no transition and are listed in the metadata's
// skipped_episodes. `about` goes into the metadata (suite file, command line), beside the
// controllers, episode count, suite name and seed, reward constants, action scale and shard.
// @throws std::runtime_error naming the controller and the task when building the controller
// or the mission fails (a controller that throws in flight only ends its episode).
Dataset collect_dataset(const missions::ScenarioFamily& suite, const CollectSettings& settings,
                        const missions::ControllerMaker& make, const nlohmann::json& about);

}  // namespace auvnav::learning
