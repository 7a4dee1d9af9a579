#include <filesystem>

#include <auvnav/learning/agents/iql.hpp>
#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {

namespace fs = std::filesystem;

// The value is built after the model's networks, as it always was: a run starts from the same
// weights.
Iql::Iql(const SacConfig& config, const IqlConfig& iql, std::uint64_t seed)
    : Algorithm(config, seed, 1),
      iql_(iql),
      value_(1, config.observation->width, config.hidden, config.layers, 1),
      value_opt_(std::make_unique<OptimizedParameters>(value_->parameters(), config.critic_lr)) {
  at_critic_rate(*value_opt_);
}

Iql::~Iql() = default;

// In the authors' order: the value towards the expectile of the target critics' Q on the
// logged actions, the actor on the new value, the critics towards r + gamma V(s'), then the
// target critics. Weighted cloning draws nothing from `rng`.
UpdateStats Iql::update(const Batch& b, sim::Rng& rng, const std::vector<Batch>& head_batches) {
  if (!head_batches.empty()) throw std::invalid_argument("Iql::update: IQL has one actor head");
  const long n = b.obs.size(0);
  UpdateStats stats;
  torch::Tensor q_data;  // min over the target critics of Q(s, a_data) [B, 1]
  {
    torch::NoGradGuard guard;
    q_data = model_.proposal_values(*model_.target_critics(), b.obs, b.act.unsqueeze(1));
  }
  stats.value_loss = value_step(b, q_data);
  torch::Tensor v_now, v_next;
  {
    torch::NoGradGuard guard;
    v_now = value_->forward(b.obs).view({n, 1});
    v_next = value_->forward(b.next_obs).view({n, 1});
  }
  actor_step(b, q_data - v_now, rng, stats);
  const torch::Tensor target = b.reward + model_.config().gamma * (1.0 - b.done) * v_next;
  model_.fit_critics(b, target, stats);
  ++updates_;
  model_.follow_online_networks();
  stats.q_mean = q_data.mean().item<double>();
  return stats;
}

// The expectile loss mean(|tau - 1(u < 0)| u^2), u = Q(s, a_data) - V(s); returns its value.
double Iql::value_step(const Batch& b, const torch::Tensor& q_data) {
  const torch::Tensor u = q_data - value_->forward(b.obs).view({b.obs.size(0), 1});
  const torch::Tensor weight = torch::where(u < 0, 1.0 - iql_.expectile, iql_.expectile);
  const torch::Tensor loss = (weight * u.pow(2)).mean();
  value_opt_->zero_grad();
  loss.backward();
  value_opt_->step();
  return loss.item<double>();
}

void Iql::actor_step(const Batch& b, const torch::Tensor& advantage, sim::Rng& rng,
                     UpdateStats& stats) {
  const long n = b.obs.size(0);
  if (iql_.extraction == IqlConfig::Extraction::kMaxQ) {
    const double alpha = model_.alpha();
    stats.alpha = alpha;
    const double mean_logp =
        model_.actor_step(b, normal_noise(n, kActionWidth, rng), alpha,
                          {ActorObjective::Kind::kMaximizeQ, iql_.bc_weight}, stats);
    model_.temperature_step(mean_logp);
    stats.entropy = -mean_logp;
    return;
  }
  // -mean(w log pi(a_data | s)), w = min(exp(temperature A), max_weight), 0 on rows that may
  // not be cloned.
  torch::Tensor w = (advantage * iql_.temperature).exp().clamp_max(iql_.max_weight);
  if (b.clone.defined()) w = w * b.clone;  // [B, 1]
  const torch::Tensor log_prob = model_.cloning_step(b, -w / static_cast<double>(n));
  stats.actor_loss = -(w * log_prob).mean().item<double>();
  stats.entropy = -log_prob.mean().item<double>();  // of the logged actions
}

void Iql::save(const std::string& dir) const {
  Algorithm::save(dir);
  save_module_file(*value_, (fs::path(dir) / "value.pt").string());
  value_opt_->save_optimizer((fs::path(dir) / "value_adam.pt").string());
}

void Iql::load(const std::string& dir) {
  Algorithm::load(dir);
  const fs::path file = fs::path(dir) / "value.pt";
  if (!fs::exists(file))
    throw std::runtime_error(dir + ": no value.pt (not a checkpoint of an IQL run)");
  load_module_file(*value_, file.string(), "sac.hidden and sac.layers");
  value_opt_->rebind();
  value_opt_->load_optimizer((fs::path(dir) / "value_adam.pt").string());
}

}  // namespace auvnav::learning
