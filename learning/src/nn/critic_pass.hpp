// The critics' forward and backward passes written out, for the hot path of the SAC and CQL
// updates: Q of B states with M actions each (CQL: the logged action and 3k sampled ones), with
//  - the state half of the first layer computed once per state and shared by its M actions;
//  - the activations kept in a tape for the backward pass, ReLUs applied in place;
//  - gradients accumulated straight into the parameters' grad (no autograd graph).
// tests/test_cql.cpp checks both passes against LibTorch's autograd on the same ensemble.
#pragma once

#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

class GradientSink;  // nn/flat_adam.hpp

// Whether this CPU multiplies bfloat16 matrices in hardware (AMX-BF16 or AVX512-BF16), read
// from CPUID at run time: the bfloat16 passes are only worth it (and only offered) there.
bool cpu_has_bf16_matmul();

struct CriticTape {
  torch::Tensor states;               // [E, B, S] (one copy per member)
  torch::Tensor actions;              // [E, B M, A]
  std::vector<torch::Tensor> hidden;  // post-ReLU activations of each hidden layer [E, B M, H]
  long batch = 0, per_state = 0;
  bool bf16 = false;
};

// Q [E, B, M] of `actions` [B, M, A] at `states` [B, S]. With a tape, keeps what
// critic_backward needs. Runs without autograd. With `bf16`, the matrix products and the
// activations are bfloat16 (weights rounded for the pass; Q, gradients and the weights
// themselves stay float32): half the memory traffic, and the CPU's bfloat16 matrix units.
torch::Tensor critic_forward(EnsembleMlpImpl& net, const torch::Tensor& states,
                             const torch::Tensor& actions, CriticTape* tape, bool bf16 = false);

// What critic_backward computes: dL/dparameters added to each parameter's grad (the critics'
// step), dL/dactions returned (the actor's step), or both.
enum class CriticGradients { kParameters, kActions, kBoth };
// Back-propagates dL/dQ [E, B, M] through the pass recorded in `tape`. Returns dL/dactions
// [E, B, M, A] when asked for them, otherwise an undefined tensor. With a sink, the parameters'
// gradients go there instead of into their grads (a batch shard's own).
torch::Tensor critic_backward(EnsembleMlpImpl& net, const CriticTape& tape,
                              const torch::Tensor& grad_q, CriticGradients wanted,
                              const GradientSink* sink = nullptr);

}  // namespace auvnav::learning
