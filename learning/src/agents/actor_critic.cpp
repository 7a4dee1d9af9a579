#include <ATen/CPUGeneratorImpl.h>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <auvnav/learning/agents/actor_critic.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/sim/files.hpp>

#include "nn/actor_pass.hpp"
#include "nn/critic_pass.hpp"
#include "nn/flat_adam.hpp"

namespace auvnav::learning {

namespace fs = std::filesystem;

OptimizedParameters::OptimizedParameters(std::vector<torch::Tensor> params, double lr)
    : impl_(std::make_unique<FlatOptimizer>(std::move(params), lr)) {}
OptimizedParameters::~OptimizedParameters() = default;
void OptimizedParameters::zero_grad() {
  impl_->params.zero_grad();
}
void OptimizedParameters::step() {
  impl_->adam.step();
}
void OptimizedParameters::set_learning_rate(double lr) {
  impl_->adam.set_learning_rate(lr);
}
void OptimizedParameters::rebind() {
  impl_->params.rebind();
}
void OptimizedParameters::save_optimizer(const std::string& path) const {
  impl_->adam.save(path);
}
void OptimizedParameters::load_optimizer(const std::string& path) {
  impl_->adam.load(path);
}

namespace {

void save_bytes(const std::function<void(std::ostream&)>& write, const std::string& path) {
  std::ostringstream out(std::ios::binary);
  write(out);
  sim::write_file_atomically(path, out.str());
}

// Head k's checkpoint file: the single actor's name for head 0.
std::string head_file(const std::string& dir, const std::string& stem, int k) {
  return (fs::path(dir) / (stem + (k == 0 ? "" : "-" + std::to_string(k)) + ".pt")).string();
}

// Copies of `heads` that draw nothing from torch's generator (their values are copied), so
// that networks built after them start as if they had not been built.
ActorHeads frozen_copies(ActorHeads& heads, const SacConfig& c) {
  auto generator = at::detail::getDefaultCPUGenerator();
  const at::Tensor state = generator.get_state();
  ActorHeads copies(heads.size(), c.hidden, c.layers);
  generator.set_state(state);
  for (Actor& a : copies)
    freeze(*a);
  return copies;
}

}  // namespace

void save_tensor_file(const torch::Tensor& t, const std::string& path) {
  save_bytes([&](std::ostream& out) { torch::save(t, out); }, path);
}

void save_module_file(const torch::nn::Module& module, const std::string& path) {
  save_bytes(
      [&](std::ostream& out) {
        torch::serialize::OutputArchive archive;
        module.save(archive);
        archive.save_to(out);
      },
      path);
}

// torch::load itself swaps in whatever shapes the file holds and the mismatch surfaces later,
// far from its cause: the sizes are compared here.
void load_module_file(torch::nn::Module& module, const std::string& path,
                      const std::string& sizes) {
  std::vector<std::vector<std::int64_t>> built;
  for (const torch::Tensor& p : module.parameters())
    built.push_back(p.sizes().vec());
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path + ": not a LibTorch archive of a network (" +
                             e.what_without_backtrace() + ")");
  }
  module.load(archive);
  const auto loaded = module.parameters();
  for (std::size_t i = 0; i < loaded.size(); ++i)
    if (i >= built.size() || loaded[i].sizes().vec() != built[i])
      throw std::runtime_error(
          path + ": parameter " + std::to_string(i) + " is " + c10::str(loaded[i].sizes()) +
          ", this configuration's is " +
          (i < built.size() ? c10::str(c10::IntArrayRef(built[i])) : "absent") + " (" + sizes +
          " must be those it was written with)");
}

torch::Tensor normal_noise(long rows, long cols, sim::Rng& rng) {
  torch::Tensor t = torch::empty({rows, cols});
  float* p = t.data_ptr<float>();
  for (long i = 0; i < rows * cols; ++i)
    p[i] = static_cast<float>(rng.normal());
  return t;
}

ActorCritic::ActorCritic(const SacConfig& c, std::uint64_t seed, int heads)
    : config_(c),
      actors_([&] {
        if (heads < 1) throw std::invalid_argument("ActorCritic: heads must be >= 1");
        torch::manual_seed(seed);  // initial weights only; every later draw is the run's Rng's
        return ActorHeads(1, c.hidden, c.layers);
      }()),
      critics_(kObservationWidth, kActionWidth, c.hidden, c.layers, c.critics) {
  for (int k = 1; k < heads; ++k)
    actors_.add(Actor(kObservationWidth, kActionWidth, c.hidden, c.layers));
  log_alpha_ = torch::full({1}, std::log(c.initial_alpha), torch::requires_grad());
  for (Actor& a : actors_)
    actor_opts_.push_back(std::make_unique<FlatOptimizer>(a->parameters(), c.actor_lr));
  critic_opt_ = std::make_unique<FlatOptimizer>(critics_.online->parameters(), c.critic_lr);
  alpha_opt_ = std::make_unique<FlatOptimizer>(std::vector<torch::Tensor>{log_alpha_}, c.alpha_lr);
  target_ = std::make_unique<FlatParameters>(critics_.target->parameters());
  if (c.policy_average > 0) {
    averaged_ = frozen_copies(actors_, c);
    for (int k = 0; k < heads; ++k) {
      averaged_params_.push_back(std::make_unique<FlatParameters>(averaged_[k]->parameters()));
      torch::NoGradGuard guard;
      averaged_params_.back()->values().copy_(
          actor_opts_[static_cast<std::size_t>(k)]->params.values());
    }
  }
}

ActorCritic::~ActorCritic() = default;

Actor& ActorCritic::policy(int head) {
  return config_.policy_average > 0 ? averaged_[head] : actors_[head];
}

double ActorCritic::alpha() const {
  return std::exp(log_alpha_.item<double>());
}

torch::Tensor ActorCritic::proposal_values(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                                           const torch::Tensor& proposals) {
  return std::get<0>(critic_forward(critics, obs, proposals, nullptr, config_.bfloat16).min(0));
}

torch::Tensor ActorCritic::switch_greedy(const torch::Tensor& obs,
                                         std::vector<std::int64_t>* flying, double margin,
                                         const AppliedActions& applied) {
  torch::NoGradGuard guard;
  ActorHeads& shipped = config_.policy_average > 0 ? averaged_ : actors_;
  return shipped.switch_greedy(
      obs,
      [&](const torch::Tensor& o, const torch::Tensor& p) {
        return proposal_values(*critics_.online, o, p);
      },
      flying, margin, applied);
}

torch::Tensor ActorCritic::explore(const torch::Tensor& obs, sim::Rng& rng) {
  torch::NoGradGuard guard;
  return actors_[0]->sample(obs, normal_noise(obs.size(0), kActionWidth, rng)).first;
}

torch::Tensor ActorCritic::greedy(const torch::Tensor& obs) {
  torch::NoGradGuard guard;
  return actors_[0]->greedy(obs);
}

void ActorCritic::fit_critics(const Batch& b, const torch::Tensor& actions,
                              const torch::Tensor& target, const CriticPenalty& penalty,
                              UpdateStats& stats) {
  const long n = b.obs.size(0);
  CriticTape tape;
  const torch::Tensor q =
      critic_forward(*critics_.online, b.obs, actions, &tape, config_.bfloat16);  // [E, B, M]
  const torch::Tensor diff = q.select(2, 0) - target.view({1, n});                // [E, B]
  stats.critic_loss = 0.5 * diff.pow(2).mean(1).sum().item<double>();
  torch::Tensor grad_q = torch::zeros_like(q);
  grad_q.select(2, 0).copy_(diff / static_cast<double>(n));
  if (penalty) stats.critic_loss += penalty(q, grad_q);
  critic_opt_->params.zero_grad();
  critic_backward(*critics_.online, tape, grad_q, CriticGradients::kParameters);
  critic_opt_->adam.step();
}

void ActorCritic::temperature_step(double mean_logp) {
  // Keep the policy's entropy near the target. The loss
  // -mean(log_alpha (log pi + target entropy)) has the gradient -mean(log pi) - target entropy.
  alpha_opt_->params.zero_grad();
  log_alpha_.mutable_grad().fill_(-(mean_logp + config_.target_entropy));
  alpha_opt_->adam.step();
}

// By the hand-written passes of both networks: dQ/da from the critics' backward pass enters the
// actor's.
double ActorCritic::actor_step(const Batch& b, const torch::Tensor& noise, double alpha,
                               const ActorObjective& objective, UpdateStats& stats, int head) {
  Actor& actor = actors_[head];
  FlatOptimizer& opt = *actor_opts_.at(static_cast<std::size_t>(head));
  const long n = b.obs.size(0);
  const bool cloning = objective.kind == ActorObjective::Kind::kCloneData;
  const bool clone_term = cloning || objective.bc_weight > 0;
  ActorTape actor_tape;
  const ActorSample pi =
      actor_forward(*actor, b.obs, noise, clone_term ? b.act : torch::Tensor(), &actor_tape);
  CriticTape pi_tape;
  const torch::Tensor q_pi =
      critic_forward(*critics_.online, b.obs, pi.action.unsqueeze(1), &pi_tape, config_.bfloat16);
  const auto [q_min, which] = q_pi.min(0);  // [B, 1]
  const double per_row = 1.0 / static_cast<double>(n),
               mean_logp = pi.log_prob.mean().item<double>();
  // The cloning terms' log pi(a_data), rows that may not be cloned counting 0.
  const torch::Tensor data_log_prob =
      b.clone.defined() && clone_term ? pi.data_log_prob * b.clone : pi.data_log_prob;
  double loss = alpha * mean_logp;
  torch::Tensor da;  // dL/daction
  double grad_data = 0;
  if (cloning) {
    // alpha log pi - log pi(a_data), before trusting the critics (CQL authors' code).
    loss -= data_log_prob.mean().item<double>();
    grad_data = -per_row;
  } else {
    // d(-mean_B min_E Q)/dQ: -1/B on the smallest critic of each state.
    const torch::Tensor grad_pi =
        -torch::one_hot(which.view({n}), q_pi.size(0)).t().to(torch::kFloat).view({-1, n, 1}) *
        per_row;
    da = critic_backward(*critics_.online, pi_tape, grad_pi, CriticGradients::kActions)
             .sum(0)
             .view({n, -1});
    loss -= q_min.mean().item<double>();
    if (clone_term) {
      // TD3+BC's term: - bc_weight mean|Q| log pi(a_data), |Q| held constant.
      const double weight = objective.bc_weight * q_min.abs().mean().item<double>();
      loss -= weight * data_log_prob.mean().item<double>();
      grad_data = -weight * per_row;
    }
  }
  opt.params.zero_grad();
  actor_backward(*actor, actor_tape, da, alpha * per_row, grad_data, b.clone);
  opt.adam.step();
  stats.actor_loss = loss;
  stats.q_mean = q_min.mean().item<double>();
  return mean_logp;
}

torch::Tensor ActorCritic::cloning_step(const Batch& b, const torch::Tensor& grad) {
  const long n = b.obs.size(0);
  ActorTape tape;
  const ActorSample pi =
      actor_forward(*actors_[0], b.obs, torch::zeros({n, kActionWidth}), b.act, &tape);
  actor_opts_[0]->params.zero_grad();
  actor_backward_weighted(*actors_[0], tape, grad);
  actor_opts_[0]->adam.step();
  return pi.data_log_prob;
}

void ActorCritic::follow_online_networks() {
  polyak_update(*target_, critic_opt_->params, config_.tau);
  for (std::size_t k = 0; k < averaged_params_.size(); ++k)
    polyak_update(*averaged_params_[k], actor_opts_[k]->params, config_.policy_average);
}

void ActorCritic::set_learning_rates(double actor_lr, double critic_lr) {
  for (auto& opt : actor_opts_)
    opt->adam.set_learning_rate(actor_lr);
  critic_opt_->adam.set_learning_rate(critic_lr);
}

void ActorCritic::save(const std::string& dir) const {
  fs::create_directories(dir);
  for (int k = 0; k < actors_.size(); ++k) {
    save_module_file(*actors_[k], head_file(dir, "actor", k));
    actor_opts_[static_cast<std::size_t>(k)]->adam.save(head_file(dir, "actor_adam", k));
    if (averaged_.size() > 0) save_module_file(*averaged_[k], head_file(dir, "actor_average", k));
  }
  save_module_file(*critics_.online, (fs::path(dir) / "critics.pt").string());
  save_module_file(*critics_.target, (fs::path(dir) / "critics_target.pt").string());
  save_tensor_file(log_alpha_, (fs::path(dir) / "log_alpha.pt").string());
  critic_opt_->adam.save((fs::path(dir) / "critic_adam.pt").string());
  alpha_opt_->adam.save((fs::path(dir) / "alpha_adam.pt").string());
}

void ActorCritic::load(const std::string& dir) {
  const std::string sizes = "sac.hidden, sac.layers and sac.critics";
  // Fewer heads saved than configured cannot resume; more would drop the rest without a word.
  int saved = 0;
  while (fs::exists(head_file(dir, "actor", saved)))
    ++saved;
  if (saved != heads())
    throw std::runtime_error(dir + ": a checkpoint of a run with " + std::to_string(saved) +
                             " actor heads (actor.pt, actor-1.pt, ...) cannot continue with " +
                             std::to_string(heads()));
  for (int k = 0; k < heads(); ++k)
    load_module_file(*actors_[k], head_file(dir, "actor", k), sizes);
  load_module_file(*critics_.online, (fs::path(dir) / "critics.pt").string(), sizes);
  load_module_file(*critics_.target, (fs::path(dir) / "critics_target.pt").string(), sizes);
  torch::Tensor la;
  torch::load(la, (fs::path(dir) / "log_alpha.pt").string());
  {
    torch::NoGradGuard guard;
    log_alpha_.copy_(la);
  }
  freeze(*critics_.target);
  // torch::load gave the parameters new storage: back into the flat buffers.
  for (auto& opt : actor_opts_)
    opt->params.rebind();
  critic_opt_->params.rebind();
  target_->rebind();
  for (int k = 0; k < averaged_.size(); ++k) {
    const std::string file = head_file(dir, "actor_average", k);
    if (!fs::exists(file))
      throw std::runtime_error(dir + ": no " + fs::path(file).filename().string() +
                               " (a checkpoint of a run without sac.policy_average cannot "
                               "continue with it)");
    load_module_file(*averaged_[k], file, sizes);
    freeze(*averaged_[k]);
    averaged_params_[static_cast<std::size_t>(k)]->rebind();
  }
  for (int k = 0; k < heads(); ++k)
    actor_opts_[static_cast<std::size_t>(k)]->adam.load(head_file(dir, "actor_adam", k));
  critic_opt_->adam.load((fs::path(dir) / "critic_adam.pt").string());
  alpha_opt_->adam.load((fs::path(dir) / "alpha_adam.pt").string());
}

}  // namespace auvnav::learning
