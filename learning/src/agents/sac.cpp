#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {

UpdateStats Sac::update(const Batch& b, sim::Rng& rng, const std::vector<Batch>& head_batches) {
  if (!head_batches.empty()) throw std::invalid_argument("Sac::update: SAC has one actor head");
  const long n = b.obs.size(0);
  const SacConfig& c = model_.config();
  const torch::Tensor noise_next = normal_noise(n, kActionWidth, rng);
  const torch::Tensor noise_now = normal_noise(n, kActionWidth, rng);
  const double alpha = model_.alpha();
  UpdateStats stats;
  stats.alpha = alpha;
  // The backup from the target critics at a draw of the policy at s', per batch shard.
  const auto targets_at = [&](const Batch& rows, long first) {
    const auto [next_action, next_log_prob] =
        model_.actors().draw_of(rows.next_obs, noise_next.narrow(0, first, rows.obs.size(0)), {});
    const torch::Tensor next_q =
        model_.proposal_values(*model_.target_critics(), rows.next_obs, next_action.unsqueeze(1));
    return CriticTargets{
        rows.act.unsqueeze(1),
        rows.reward + c.gamma * (1.0 - rows.done) * (next_q - alpha * next_log_prob),
        {}};
  };
  model_.fit_critics(b, targets_at, nullptr, stats);
  const double mean_logp = model_.actor_step(b, noise_now, alpha, {}, stats);
  ++updates_;
  model_.temperature_step(mean_logp);
  model_.follow_online_networks();
  stats.entropy = -mean_logp;
  return stats;
}

}  // namespace auvnav::learning
