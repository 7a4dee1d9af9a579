// Conservative Q-learning, CQL(H) (Kumar et al. 2020; the paper's eq. 22), offline: SAC's update
// with a penalty that pushes the critics down on sampled actions and up on the logged ones, a
// warm start that clones the data, and optionally the penalty's Lagrange form. With several
// actor heads (ActorHeads) the backup and the penalty take the switching policy's choice.
#pragma once

#include <auvnav/learning/agents/algorithm.hpp>

namespace auvnav::learning {

class Cql : public Algorithm, private CriticPenalty {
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
  // The draws of the sampled actions, all made before the batch's shards run (in the order the
  // generator gives them): k uniform actions [B, k, A], then the noise of k draws of pi at s and
  // k at s' [B k, A] each.
  struct SampledNoise {
    torch::Tensor uniform, now, later;
  };
  SampledNoise draw_sampled_noise(long n, sim::Rng& rng) const;
  // At the rows of a batch shard from `first` on: the Bellman target, and after the logged action
  // the sampled actions [R, 1 + 3k, A] with their log densities [R, 3k].
  CriticTargets critic_targets(const Batch& rows, long first, const torch::Tensor& noise_next,
                               const SampledNoise& noise, double alpha);
  std::pair<torch::Tensor, torch::Tensor> with_sampled_actions(const Batch& rows, long first,
                                                               const SampledNoise& noise,
                                                               const torch::Tensor& head_now,
                                                               const torch::Tensor& head_next);
  // The CQL(H) term, as a CriticPenalty.
  torch::Tensor row_values(const torch::Tensor& q, const CriticTargets& in,
                           torch::Tensor& kept) override;
  std::optional<double> fixed_weight() const override;
  double weigh(const torch::Tensor& values, double& weight, UpdateStats& stats) override;
  void add_gradient(const torch::Tensor& kept, double weight, long batch_rows,
                    torch::Tensor& grad_q) const override;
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
