// Conservative Q-learning, CQL(H) (Kumar et al. 2020; the paper's eq. 22), offline: SAC's update
// with a penalty that pushes the critics down on sampled actions and up on the logged ones, a
// warm start that clones the data, and optionally the penalty's Lagrange form. With several
// actor heads (ActorHeads) the backup and the penalty take the switching policy's choice.
#pragma once

#include <auvnav/learning/agents/algorithm.hpp>

namespace auvnav::learning {

class Cql : public Algorithm {
 public:
  // @throws std::invalid_argument when heads < 1.
  Cql(const SacConfig& config, const CqlConfig& cql, std::uint64_t seed, int heads = 1);
  ~Cql() override;
  std::string name() const override { return "cql"; }
  nlohmann::json settings() const override { return cql_.to_json(); }
  UpdateStats update(const Batch& batch, sim::Rng& rng,
                     const std::vector<Batch>& head_batches = {}) override;
  void save(const std::string& dir) const override;
  void load(const std::string& dir) override;

 private:
  // The Bellman target [B, 1] and, after the logged action, the sampled actions [B, 1 + 3k, A]
  // with their log densities [B, 3k].
  struct CriticInputs {
    torch::Tensor target, actions, log_density;
  };
  CriticInputs critic_inputs(const Batch& b, const torch::Tensor& noise_next, double alpha,
                             sim::Rng& rng);
  std::pair<torch::Tensor, torch::Tensor> with_sampled_actions(const Batch& b, sim::Rng& rng,
                                                               const torch::Tensor& head_now,
                                                               const torch::Tensor& head_next);
  double penalty(const torch::Tensor& q, const torch::Tensor& log_density, torch::Tensor& grad_q,
                 UpdateStats& stats);
  // What the actor's loss asks: cloning during the warm start, then min Q with bc_weight.
  ActorObjective objective() const;
  // Each head's step on its own rows; returns the heads' mean log pi.
  double heads_step(const std::vector<Batch>& head_batches, double alpha, sim::Rng& rng,
                    UpdateStats& stats);

  CqlConfig cql_;
  torch::Tensor log_weight_;  // the Lagrange form's learned weight
  std::unique_ptr<OptimizedParameters> weight_opt_;
};

}  // namespace auvnav::learning
