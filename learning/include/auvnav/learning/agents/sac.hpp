// Soft Actor-Critic (Haarnoja et al. 2018) with twin (or more) critics, target networks and
// automatic entropy tuning: the paper's online algorithm (Table 2 as defaults).
#pragma once

#include <auvnav/learning/agents/algorithm.hpp>

namespace auvnav::learning {

class Sac : public Algorithm {
 public:
  Sac(const SacConfig& config, std::uint64_t seed) : Algorithm(config, seed, 1) {}
  std::string name() const override { return "sac"; }
  nlohmann::json settings() const override { return model_.config().to_json(); }
  // Critics towards the soft Bellman backup from the target critics' minimum; actor on
  // alpha log pi - min Q; temperature; target update.
  UpdateStats update(const Batch& batch, sim::Rng& rng,
                     const std::vector<Batch>& head_batches = {}) override;
};

}  // namespace auvnav::learning
