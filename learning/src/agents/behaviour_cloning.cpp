#include <auvnav/learning/agents/behaviour_cloning.hpp>

namespace auvnav::learning {

UpdateStats BehaviourCloning::update(const Batch& b, sim::Rng&,
                                     const std::vector<Batch>& head_batches) {
  if (!head_batches.empty())
    throw std::invalid_argument("BehaviourCloning::update: one actor head");
  const long n = b.obs.size(0);
  // -mean(w log pi(a_data | s)), w 1 on the rows that may be cloned, 0 on the others.
  torch::Tensor w = torch::ones({n, 1});
  if (b.clone.defined()) w = w * b.clone;
  const torch::Tensor log_prob = model_.cloning_step(b, -w / static_cast<double>(n));
  UpdateStats stats;
  stats.actor_loss = -(w * log_prob).mean().item<double>();
  stats.entropy = -log_prob.mean().item<double>();  // of the logged actions
  ++updates_;
  model_.follow_online_networks();
  return stats;
}

}  // namespace auvnav::learning
