#include <cmath>
#include <filesystem>

#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/mdp/observation.hpp>

#include "nn/torch_files.hpp"

namespace auvnav::learning {

namespace fs = std::filesystem;

Cql::Cql(const SacConfig& config, const CqlConfig& cql, std::uint64_t seed, int heads)
    : Algorithm(config, seed, heads), cql_(cql) {
  log_weight_ = torch::full({1}, std::log(cql.weight), torch::requires_grad());
  weight_opt_ = std::make_unique<OptimizedParameters>(std::vector<torch::Tensor>{log_weight_},
                                                      config.critic_lr);
  at_critic_rate(*weight_opt_);
}

Cql::~Cql() = default;

UpdateStats Cql::update(const Batch& b, sim::Rng& rng, const std::vector<Batch>& head_batches) {
  if (model_.heads() > 1 && head_batches.size() != static_cast<std::size_t>(model_.heads()))
    throw std::invalid_argument("Cql::update: one batch per head expected");
  const long n = b.obs.size(0);
  const torch::Tensor noise_next = normal_noise(n, kActionWidth, rng);
  const torch::Tensor noise_now = normal_noise(n, kActionWidth, rng);
  const double alpha = model_.alpha();
  UpdateStats stats;
  stats.alpha = alpha;
  const SampledNoise sampled = draw_sampled_noise(n, rng);
  model_.fit_critics(
      b,
      [&](const Batch& rows, long first) {
        return critic_targets(rows, first, noise_next, sampled, alpha);
      },
      this, stats);
  const double mean_logp = model_.heads() == 1
                               ? model_.actor_step(b, noise_now, alpha, objective(), stats)
                               : heads_step(head_batches, alpha, rng, stats);
  ++updates_;
  model_.temperature_step(mean_logp);
  model_.follow_online_networks();
  stats.entropy = -mean_logp;
  return stats;
}

ActorObjective Cql::objective() const {
  if (updates_ < cql_.bc_steps) return {ActorObjective::Kind::kCloneData, 0};  // warm start
  return {ActorObjective::Kind::kMaximizeQ, cql_.bc_weight};
}

// Each head from its own rows; the logged figures are the heads' means.
double Cql::heads_step(const std::vector<Batch>& head_batches, double alpha, sim::Rng& rng,
                       UpdateStats& stats) {
  const int heads = model_.heads();
  double mean_logp = 0;
  for (int k = 0; k < heads; ++k) {
    const Batch& own = head_batches[static_cast<std::size_t>(k)];
    UpdateStats one;
    mean_logp += model_.actor_step(own, normal_noise(own.obs.size(0), kActionWidth, rng), alpha,
                                   objective(), one, k) /
                 heads;
    stats.actor_loss += one.actor_loss / heads;
    stats.q_mean += one.q_mean / heads;
  }
  return mean_logp;
}

Cql::SampledNoise Cql::draw_sampled_noise(long n, sim::Rng& rng) const {
  const long k = cql_.sampled_actions;
  SampledNoise noise;
  noise.uniform = torch::empty({n, k, kActionWidth});
  float* p = noise.uniform.data_ptr<float>();
  for (long i = 0; i < n * k * kActionWidth; ++i)
    p[i] = static_cast<float>(rng.uniform(-1, 1));
  noise.now = normal_noise(n * k, kActionWidth, rng);
  noise.later = normal_noise(n * k, kActionWidth, rng);
  return noise;
}

// The backup from the target critics' minimum (with SAC's entropy term only if backup_entropy),
// all M = 1 + 3k actions of a state in one pass through every critic.
CriticTargets Cql::critic_targets(const Batch& rows, long first, const torch::Tensor& noise_next,
                                  const SampledNoise& noise, double alpha) {
  const double gamma = model_.config().gamma;
  const long n = rows.obs.size(0);
  EnsembleMlpImpl& target_critics = *model_.target_critics();
  const ProposalValues values = [&](const torch::Tensor& obs, const torch::Tensor& proposals) {
    return model_.proposal_values(target_critics, obs, proposals);
  };
  const torch::Tensor next_noise = noise_next.narrow(0, first, n);
  torch::Tensor next_value, next_log_prob, head_now, head_next;
  if (model_.heads() == 1) {
    const auto [action, log_prob] = model_.actors().draw_of(rows.next_obs, next_noise, {});
    next_value = values(rows.next_obs, action.unsqueeze(1));
    next_log_prob = log_prob;
  } else {
    // The switching policy at s': each head's draw, the one the target critics value most.
    const ActorHeads::Choice next = model_.actors().draw_best(rows.next_obs, next_noise, values);
    next_value = next.value;
    next_log_prob = next.log_prob;
    head_next = next.head;
    head_now = std::get<1>(values(rows.obs, model_.actors().greedy(rows.obs)).max(1));
  }
  CriticTargets in;
  in.target =
      rows.reward + gamma * (1.0 - rows.done) *
                        (cql_.backup_entropy ? next_value - alpha * next_log_prob : next_value);
  std::tie(in.actions, in.log_density) =
      with_sampled_actions(rows, first, noise, head_now, head_next);
  return in;
}

// The logged actions [R, 1, A] followed by k uniform, k pi(s) and k pi(s') actions at each
// state [R, 1 + 3k, A], and the sampled ones' log densities [R, 3k]. With several heads,
// `head_now` and `head_next` [R] say which head is the policy at s and s'.
std::pair<torch::Tensor, torch::Tensor> Cql::with_sampled_actions(const Batch& rows, long first,
                                                                  const SampledNoise& noise,
                                                                  const torch::Tensor& head_now,
                                                                  const torch::Tensor& head_next) {
  const long n = rows.obs.size(0), k = cql_.sampled_actions;
  ActorHeads& actors = model_.actors();
  const auto [now, now_log_prob] =
      actors.draw_of(rows.obs, noise.now.narrow(0, first * k, n * k), head_now);
  const auto [later, later_log_prob] =
      actors.draw_of(rows.next_obs, noise.later.narrow(0, first * k, n * k), head_next);
  torch::Tensor actions =
      torch::cat({rows.act.unsqueeze(1), noise.uniform.narrow(0, first, n),
                  now.view({n, k, kActionWidth}), later.view({n, k, kActionWidth})},
                 1);
  torch::Tensor log_density = torch::cat({torch::full({n, k}, kActionWidth * std::log(0.5)),
                                          now_log_prob.view({n, k}), later_log_prob.view({n, k})},
                                         1);
  return {actions, log_density};
}

// The CQL(H) term for every critic, summed: weight * (logsumexp_a Q(s, a) - Q(s, a_data)).
// Each sampled action enters the log-sum-exp divided by its proposal density (uniform: 0.5^3,
// policy: pi(a|.)), so the sum estimates log of the integral of exp Q over the action box.
// `q` [E, R, 1 + 3k] holds Q of the logged action, then of k uniform, k pi(s) and k pi(s')
// actions at each state.
torch::Tensor Cql::row_values(const torch::Tensor& q, const CriticTargets& in,
                              torch::Tensor& kept) {
  kept = q.narrow(2, 1, q.size(2) - 1) - in.log_density;  // the logits [E, R, 3k]
  return kept.logsumexp(2) - q.select(2, 0);              // [E, R]
}

std::optional<double> Cql::fixed_weight() const {
  if (cql_.lagrange) return std::nullopt;
  return cql_.weight;
}

double Cql::weigh(const torch::Tensor& values, double& weight, UpdateStats& stats) {
  const torch::Tensor gap = values.mean(1);  // [E]
  stats.cql_gap = gap.mean().item<double>();
  weight = cql_.weight;
  double offset = 0;
  if (cql_.lagrange) {
    // The weight grows while the gap exceeds its target and shrinks below it.
    const torch::Tensor w = log_weight_.exp().clamp(0.0, 1e6);
    const torch::Tensor weight_loss = -(w * (gap - cql_.target_gap)).sum();
    weight_opt_->zero_grad();
    weight_loss.backward();
    weight_opt_->step();
    weight = w.item<double>();
    offset = cql_.target_gap;
  }
  stats.cql_weight = weight;
  return weight * (gap - offset).sum().item<double>();
}

// d/dq of weight * mean_B(lse - q_data): the softmax over the samples, minus one on the data.
void Cql::add_gradient(const torch::Tensor& kept, double weight, long batch_rows,
                       torch::Tensor& grad_q) const {
  const double scale = weight / static_cast<double>(batch_rows);
  grad_q.narrow(2, 1, grad_q.size(2) - 1).add_(torch::softmax(kept, 2), scale);
  grad_q.select(2, 0).sub_(scale);
}

void Cql::save(const std::string& dir) const {
  Algorithm::save(dir);
  save_tensor_file(log_weight_, (fs::path(dir) / "log_cql_weight.pt").string());
  weight_opt_->save_optimizer((fs::path(dir) / "cql_weight_adam.pt").string());
}

void Cql::load(const std::string& dir) {
  Algorithm::load(dir);
  torch::Tensor w;
  detail::load_torch_file(w, (fs::path(dir) / "log_cql_weight.pt").string(), "a CQL weight");
  torch::NoGradGuard guard;
  log_weight_.copy_(w);
  weight_opt_->load_optimizer((fs::path(dir) / "cql_weight_adam.pt").string());
}

}  // namespace auvnav::learning
