// Implicit Q-learning (Kostrikov et al. 2022), offline: the critics never value an action
// outside the data. The value V(s) is fitted to an expectile of the target critics' Q on the
// logged actions, the critics to r + gamma V(s'), the actor by advantage-weighted cloning (or,
// IqlConfig::Extraction::kMaxQ, by SAC's actor on these critics with a cloning term).
#pragma once

#include <auvnav/learning/agents/algorithm.hpp>

namespace auvnav::learning {

class Iql : public Algorithm {
 public:
  Iql(const SacConfig& config, const IqlConfig& iql, std::uint64_t seed);
  ~Iql() override;
  std::string name() const override { return "iql"; }
  nlohmann::json settings() const override { return iql_.to_json(); }
  UpdateStats update(const Batch& batch, sim::Rng& rng,
                     const std::vector<Batch>& head_batches = {}) override;
  void save(const std::string& dir) const override;
  void load(const std::string& dir) override;
  EnsembleMlp& value() { return value_; }

 private:
  double value_step(const Batch& b, const torch::Tensor& q_data);
  void actor_step(const Batch& b, const torch::Tensor& advantage, sim::Rng& rng,
                  UpdateStats& stats);

  IqlConfig iql_;
  EnsembleMlp value_{nullptr};  // V(s), one member
  std::unique_ptr<OptimizedParameters> value_opt_;
};

}  // namespace auvnav::learning
