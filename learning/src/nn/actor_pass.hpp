// The actor's forward and backward passes written out, for the SAC and CQL updates (as
// critic_pass.hpp does for the critics): one pass gives the reparameterized sample, its log
// probability and, for cloning, the log probability of the logged action; the backward pass takes
// the loss's gradients with respect to those three and adds the parameters' gradients to their
// grad. No autograd graph: at batch 256 its bookkeeping cost as much as the arithmetic.
// tests/test_learning.cpp checks both passes against LibTorch's autograd on ActorImpl.
#pragma once

#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

class GradientSink;  // nn/flat_adam.hpp

struct ActorTape {
  torch::Tensor input;                // [B, S]
  std::vector<torch::Tensor> hidden;  // post-ReLU activations of each hidden layer [B, H]
  torch::Tensor log_std_raw;          // the head's log std before its clamp [B, A]
  torch::Tensor std, noise, action;   // [B, A]
  torch::Tensor data_z;               // cloning: (atanh(a_data) - mean) / std [B, A]
};

struct ActorSample {
  torch::Tensor action;         // tanh(mean + std noise) [B, A]
  torch::Tensor log_prob;       // log pi(action | obs) [B, 1]
  torch::Tensor data_log_prob;  // log pi(data_actions | obs) [B, 1], when data_actions is given
};

// ActorImpl::sample (and, with `data_actions`, ActorImpl::log_prob of them) in one pass. With a
// tape, keeps what actor_backward needs. `noise` may hold k rows per state [B k, A] (rows of a
// state together, as repeat_interleave orders them): k draws each, the network run once.
ActorSample actor_forward(ActorImpl& actor, const torch::Tensor& obs, const torch::Tensor& noise,
                          const torch::Tensor& data_actions, ActorTape* tape);

// Adds dL/dparameters to the actor's grads for a loss L with dL/daction = `grad_action` [B, A]
// (undefined: none), and the same dL/dlog_prob = `grad_log_prob` and dL/ddata_log_prob =
// `grad_data_log_prob` for every row, or only for the rows where `data_rows` [B, 1] is 1 (0
// elsewhere: cloning only some rows, Batch::clone; undefined: every row). With a sink, the
// gradients go there instead of into the parameters' grads (a batch shard's own).
void actor_backward(ActorImpl& actor, const ActorTape& tape, const torch::Tensor& grad_action,
                    double grad_log_prob, double grad_data_log_prob,
                    const torch::Tensor& data_rows = {}, const GradientSink* sink = nullptr);
// The same for a loss of the logged actions' log probabilities alone, with its own
// dL/ddata_log_prob for each row, `grad_data_log_prob` [B, 1] (weighted regression: IQL's actor).
void actor_backward_weighted(ActorImpl& actor, const ActorTape& tape,
                             const torch::Tensor& grad_data_log_prob);

}  // namespace auvnav::learning
