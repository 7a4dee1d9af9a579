// The deterministic action tanh(mean) of an actor for one observation at a time, by plain
// matrix-vector products on a copy of its weights: the controllers' per-step path. `sample`
// draws from the actor's own distribution instead (exploration, for logging varied data). At batch
// 1 LibTorch spends about a microsecond of bookkeeping on each of the forward's dozen operations;
// this does the same arithmetic without them. Matches Actor::greedy to float rounding (tested).
#pragma once

#include <vector>

#include <Eigen/Core>

#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/nn/networks.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::learning {

// An actor's weights in Eigen, for one observation at a time; not thread-safe (one scratch).
class GreedyPolicy {
 public:
  // Copies the weights (a CPU float actor's): later training of `actor` does not change this
  // policy.
  explicit GreedyPolicy(Actor& actor);
  // The deterministic action tanh(mean).
  Action act(const Observation& observation);
  // tanh(mean + std * n) with n standard normal from `rng`, std the actor's (its clamp).
  Action sample(const Observation& observation, sim::Rng& rng);
  // The mean action tanh(mean) first, then count - 1 draws as `sample` makes them, from one
  // forward pass: the proposals a critic chooses among (critic_choice.hpp). A count below 2
  // gives the mean action alone.
  std::vector<Action> candidates(const Observation& observation, int count, sim::Rng& rng);

 private:
  std::vector<Eigen::MatrixXf> weights_;  // [out, in], as torch::nn::Linear stores them
  std::vector<Eigen::VectorXf> biases_;
  Eigen::VectorXf x_, y_;  // scratch, so a step allocates nothing

  // Leaves the head's output (means, then log stds) in x_.
  void forward(const Observation& observation);
  // From the Gaussian forward left in x_: its mean through tanh, or one draw.
  Action mean() const;
  Action draw(sim::Rng& rng) const;
};

}  // namespace auvnav::learning
