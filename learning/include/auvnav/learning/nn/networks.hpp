// The networks of SAC and CQL (the paper's Table 2: 4 hidden layers of 128 units).
// Critics are one ensemble module: all members (the twins, or more) run as one batched matrix
// multiply per layer, a fraction of the kernel launches of separate MLPs.
#pragma once

#include <vector>

#include <torch/torch.h>

namespace auvnav::learning {

// E independent MLPs evaluated together: weights [E, in, out], input [E, B, in] or [B, in].
class EnsembleMlpImpl : public torch::nn::Module {
 public:
  EnsembleMlpImpl(int members, int in, int hidden, int layers, int out);
  torch::Tensor forward(torch::Tensor x);  // -> [E, B, out]
  int members() const { return members_; }
  // Layer l: weights [E, in, out], biases [E, 1, out] (critic_pass.hpp runs them by hand).
  const std::vector<torch::Tensor>& weights() const { return weights_; }
  const std::vector<torch::Tensor>& biases() const { return biases_; }

 private:
  int members_;
  std::vector<torch::Tensor> weights_, biases_;
};
TORCH_MODULE(EnsembleMlp);

// Tanh-squashed Gaussian policy: mean and log std from one MLP.
class ActorImpl : public torch::nn::Module {
 public:
  ActorImpl(int obs, int act, int hidden, int layers);
  // The log std's range (the hand-written actor_pass.hpp uses the same).
  static constexpr double kMinLogStd = -5.0, kMaxLogStd = 2.0;
  // Mean and log std (clamped to [kMinLogStd, kMaxLogStd]) of the pre-squash Gaussian.
  std::pair<torch::Tensor, torch::Tensor> forward(torch::Tensor obs);
  // The deterministic action tanh(mean), used by every controller and for evaluation.
  torch::Tensor greedy(torch::Tensor obs);
  // A reparameterized sample with the given standard-normal noise, and its log probability
  // (with the tanh change of variables).
  std::pair<torch::Tensor, torch::Tensor> sample(torch::Tensor obs, torch::Tensor noise);
  // log pi(action | obs) of given actions in [-1, 1] (behaviour cloning).
  torch::Tensor log_prob(torch::Tensor obs, torch::Tensor action);

  torch::nn::Sequential body{nullptr};
  torch::nn::Linear head{nullptr};
  int act_dim;
};
TORCH_MODULE(Actor);

// param.grad += grad (creating the grad if there is none): the hand-written passes'
// (actor_pass.hpp, critic_pass.hpp) way of handing gradients to the optimizers.
void add_to_grad(const torch::Tensor& param, const torch::Tensor& grad);

// Marks every parameter of a module as needing no gradient: the copies that only follow another
// network (target critics, the averaged policy). Again after torch::load, which resets the flag.
void freeze(torch::nn::Module& module);

struct Critics {
  EnsembleMlp online{nullptr}, target{nullptr};
  Critics(int obs, int act, int hidden, int layers, int members = 2);
};

}  // namespace auvnav::learning
