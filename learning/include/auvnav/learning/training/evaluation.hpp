// Flying a greedy policy over a suite's first missions, every episode stepped together (one
// batched forward a decision): the trainers' periodic evaluation and `auvnav evaluate`.
#pragma once

#include <functional>
#include <string>

#include <torch/torch.h>

#include <auvnav/learning/agents/actor_heads.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/mdp/reward.hpp>
#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// How the episodes of an evaluation ended, and their means: path length over ground, smallest
// clearance (negative: contact depth) and return.
struct EvalResult {
  int episodes = 0, successes = 0, collisions = 0, timeouts = 0;
  double mean_path_length = 0, mean_min_clearance = 0, mean_return = 0;
};

// Flies the actor's greedy action over missions [0, episodes) of a suite file, each priced with
// `reward`, observed in `layout`, with the `action_repeat` it was trained with (actor.json; >= 1).
// Every episode flies to its end (success, contact, divergence, step limit or leg timeout);
// episodes >= 0.
// @throws missions::MissionError (a std::runtime_error) naming the suite when it cannot be read.
EvalResult evaluate_policy(Actor& actor, const std::string& suite, int episodes,
                           const RewardSettings& reward, const ObservationLayout& layout,
                           int action_repeat = 1);
// The same for any batched greedy decision, observations [N, W] to actions [N, 3] (float, one
// row per episode, the ended ones included), given what each episode's vehicle would apply of
// candidate actions [N, K, 3] (a switch values those).
using GreedyDecision = std::function<torch::Tensor(const torch::Tensor&, const AppliedActions&)>;
EvalResult evaluate_decision(const GreedyDecision& decide, const std::string& suite, int episodes,
                             const RewardSettings& reward, const ObservationLayout& layout,
                             int action_repeat = 1);

}  // namespace auvnav::learning
