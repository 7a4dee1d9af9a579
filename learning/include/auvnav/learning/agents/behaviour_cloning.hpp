// Behaviour cloning, offline: the actor maximizes log pi(a_data | s) over the rows it may clone
// (TrainOfflineConfig::clone_sources); no critic is trained. The baseline every offline method
// must beat (CORL's and d3rlpy's "BC").
#pragma once

#include <auvnav/learning/agents/algorithm.hpp>

namespace auvnav::learning {

class BehaviourCloning : public Algorithm {
 public:
  BehaviourCloning(const SacConfig& config, std::uint64_t seed) : Algorithm(config, seed, 1) {}
  std::string name() const override { return "bc"; }
  nlohmann::json settings() const override { return nlohmann::json::object(); }
  UpdateStats update(const Batch& batch, sim::Rng& rng,
                     const std::vector<Batch>& head_batches = {}) override;
};

}  // namespace auvnav::learning
