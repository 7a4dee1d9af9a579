// An actor of one or more Gaussian heads. One head is the paper's actor. With several, each head
// learns from the rows of its own sources and the policy flies, at each decision, the head whose
// action the critics value most (a mixture whose weights are the critics' argmax); a head keeps
// the vehicle until another is worth `margin` more (select's switching, selector_controller.hpp).
#pragma once

#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// Maps actions [N, K, A] to the increments the vehicle would apply from each row's held
// actuators, after its limits.
using AppliedActions = std::function<torch::Tensor(const torch::Tensor&)>;
// The critics' value [B, K] of K proposals [B, K, A] at states [B, S].
using ProposalValues =
    std::function<torch::Tensor(const torch::Tensor& obs, const torch::Tensor& proposals)>;

class ActorHeads {
 public:
  ActorHeads() = default;
  // `count` heads of the given sizes, drawn in turn from torch's generator.
  ActorHeads(int count, int observation_width, int hidden, int layers);
  void add(Actor head) { heads_.push_back(std::move(head)); }
  int size() const { return static_cast<int>(heads_.size()); }
  Actor& operator[](int k) { return heads_.at(static_cast<std::size_t>(k)); }
  const Actor& operator[](int k) const { return heads_.at(static_cast<std::size_t>(k)); }
  std::vector<Actor>::iterator begin() { return heads_.begin(); }
  std::vector<Actor>::iterator end() { return heads_.end(); }

  // Each head's greedy action [B, K, A].
  torch::Tensor greedy(const torch::Tensor& obs);
  // Each head's reparameterized draw at `obs` from the same `noise` [B k, A] (k draws a state):
  // actions [K, B k, A] and log pi [K, B k, 1].
  std::pair<torch::Tensor, torch::Tensor> draw(const torch::Tensor& obs,
                                               const torch::Tensor& noise);
  // Of each head's draw at `obs` from `noise` [B, A], the one `values` rate highest: its value
  // [B, 1], head [B] and log pi [B, 1].
  struct Choice {
    torch::Tensor value, head, log_prob;
  };
  Choice draw_best(const torch::Tensor& obs, const torch::Tensor& noise,
                   const ProposalValues& values);
  // k draws [B k, A] and their log pi [B k, 1] at each state: the one head's, or with several,
  // each row's head `head` [B].
  std::pair<torch::Tensor, torch::Tensor> draw_of(const torch::Tensor& obs,
                                                  const torch::Tensor& noise,
                                                  const torch::Tensor& head);
  // The switching policy's greedy actions [N, A]: each head's mean, the one `values` rate
  // highest taken for each row. With `flying` (the head each row flies, -1: none yet; updated),
  // a row keeps its head unless another is worth more than `margin`. With `applied`, the values
  // are of what the vehicle would apply; the head's own action is returned either way.
  torch::Tensor switch_greedy(const torch::Tensor& obs, const ProposalValues& values,
                              std::vector<std::int64_t>* flying, double margin,
                              const AppliedActions& applied);

 private:
  std::vector<Actor> heads_;
};

// Of values [B, K], the index [B] of each row's best, kept at each row's flying head (-1: none
// yet) unless the best is worth more than `margin` over it; `flying` becomes the heads flown.
torch::Tensor keep_flying(const torch::Tensor& values, std::vector<std::int64_t>& flying,
                          double margin);

}  // namespace auvnav::learning
