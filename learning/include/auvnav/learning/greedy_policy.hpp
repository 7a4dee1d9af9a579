// The deterministic action tanh(mean) of an actor for one observation at a time, by plain
// matrix-vector products on a copy of its weights: the controllers' per-step path. At batch 1
// LibTorch spends about a microsecond of bookkeeping on each of the forward's dozen operations;
// this does the same arithmetic without them. Matches Actor::greedy to float rounding (tested).
#pragma once

#include <vector>

#include <Eigen/Core>

#include <auvnav/learning/environment.hpp>
#include <auvnav/learning/networks.hpp>

namespace auvnav::learning {

class GreedyPolicy {
 public:
  // Copies the weights: later training of `actor` does not change this policy.
  explicit GreedyPolicy(Actor& actor);
  Action act(const Observation& observation);

 private:
  std::vector<Eigen::MatrixXf> weights_;  // [out, in], as torch::nn::Linear stores them
  std::vector<Eigen::VectorXf> biases_;
  Eigen::VectorXf x_, y_;  // scratch, so a step allocates nothing
};

}  // namespace auvnav::learning
