#include <ATen/CPUGeneratorImpl.h>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <auvnav/learning/agents/actor_critic.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/sim/files.hpp>

#include "nn/actor_pass.hpp"
#include "nn/batch_shards.hpp"
#include "nn/critic_pass.hpp"
#include "nn/flat_adam.hpp"
#include "nn/torch_files.hpp"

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
  ActorHeads copies(heads.size(), c.observation->width, c.hidden, c.layers);
  generator.set_state(state);
  for (Actor& a : copies)
    freeze(*a);
  return copies;
}

// Rows [first, first + size) of every tensor of the batch (views).
Batch batch_rows(const Batch& b, const BatchShards::Rows& r) {
  const auto part = [&](const torch::Tensor& t) {
    return t.defined() ? t.narrow(0, r.first, r.size) : t;
  };
  return {part(b.obs), part(b.act), part(b.reward), part(b.next_obs), part(b.done), part(b.clone)};
}

// The shards' `field` side by side along `dim`: the whole batch's, for the reductions that
// need every row (with one shard, the tensor itself).
template <class Part>
torch::Tensor joined(const std::vector<Part>& parts, torch::Tensor Part::*field, long dim) {
  if (parts.size() == 1 || !(parts[0].*field).defined()) return parts[0].*field;
  std::vector<torch::Tensor> all;
  for (const Part& p : parts)
    all.push_back(p.*field);
  return torch::cat(all, dim);
}

// Shard k's gradient sink: none for shard 0, which adds into the parameters' grads.
const GradientSink* sink_of(const std::vector<std::unique_ptr<GradientSink>>& sinks, int k) {
  return k == 0 ? nullptr : sinks[static_cast<std::size_t>(k - 1)].get();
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
namespace {

// The tensors an archive holds, its nested archives (submodules) included.
std::size_t tensors_in(torch::serialize::InputArchive& archive) {
  std::size_t n = 0;
  for (const std::string& key : archive.keys()) {
    c10::IValue value;
    if (archive.try_read(key, value) && value.isTensor()) {
      ++n;
      continue;
    }
    torch::serialize::InputArchive nested;
    if (archive.try_read(key, nested)) n += tensors_in(nested);
  }
  return n;
}

}  // namespace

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
  try {
    module.load(archive);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path + ": not the network " + sizes + " describe (" +
                             e.what_without_backtrace() + ")");
  }
  // Loading reads the tensors the module has: a file of more layers loaded their first ones.
  const std::size_t held = tensors_in(archive);
  const std::size_t wanted = module.parameters().size() + module.buffers().size();
  if (held != wanted)
    throw std::runtime_error(path + ": " + std::to_string(held) + " tensors, where " + sizes +
                             " make " + std::to_string(wanted) +
                             " (they must be those it was written with)");
  const auto loaded = module.parameters();
  for (std::size_t i = 0; i < loaded.size(); ++i)
    if (i >= built.size() || loaded[i].sizes().vec() != built[i])
      throw std::runtime_error(
          path + ": parameter " + std::to_string(i) + " is " + c10::str(loaded[i].sizes()) +
          ", this configuration's is " +
          (i < built.size() ? c10::str(c10::IntArrayRef(built[i])) : "absent") + " (" + sizes +
          " must be those it was written with)");
  // A NaN weight flies as a NaN action, which the episode reads as no increment at all.
  for (std::size_t i = 0; i < loaded.size(); ++i)
    if (!torch::isfinite(loaded[i]).all().item<bool>())
      throw std::runtime_error(path + ": parameter " + std::to_string(i) +
                               " holds values that are not finite (a damaged or diverged network)");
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
        return ActorHeads(1, c.observation->width, c.hidden, c.layers);
      }()),
      critics_(c.observation->width, kActionWidth, c.hidden, c.layers, c.critics) {
  for (int k = 1; k < heads; ++k)
    actors_.add(Actor(c.observation->width, kActionWidth, c.hidden, c.layers));
  log_alpha_ = torch::full({1}, std::log(c.initial_alpha), torch::requires_grad());
  for (Actor& a : actors_)
    actor_opts_.push_back(std::make_unique<FlatOptimizer>(a->parameters(), c.actor_lr));
  critic_opt_ = std::make_unique<FlatOptimizer>(critics_.online->parameters(), c.critic_lr);
  alpha_opt_ = std::make_unique<FlatOptimizer>(std::vector<torch::Tensor>{log_alpha_}, c.alpha_lr);
  target_ = std::make_unique<FlatParameters>(critics_.target->parameters());
  shards_ = std::make_unique<BatchShards>(c.batch_shards);
  actor_sinks_.resize(actor_opts_.size());
  for (int k = 1; k < c.batch_shards; ++k) {
    critic_sinks_.push_back(std::make_unique<GradientSink>(critic_opt_->params));
    for (std::size_t h = 0; h < actor_opts_.size(); ++h)
      actor_sinks_[h].push_back(std::make_unique<GradientSink>(actor_opts_[h]->params));
  }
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

void ActorCritic::set_update_threads(int threads) {
  shards_->set_threads(threads);
}

namespace {

// A shard's share of the critics' step.
struct CriticShard {
  CriticTargets in;
  CriticTape tape;
  torch::Tensor q, diff, penalty_values, kept;
};

}  // namespace

void ActorCritic::fit_critics(const Batch& b, const CriticTargetsAt& targets_at,
                              CriticPenalty* penalty, UpdateStats& stats) {
  const long n = b.obs.size(0);
  std::vector<CriticShard> parts(static_cast<std::size_t>(shards_->count()));
  const std::optional<double> fixed_weight =
      penalty ? penalty->fixed_weight() : std::optional<double>(0.0);
  double weight = fixed_weight.value_or(0.0);
  const auto forward = [&](int k) {
    const BatchShards::Rows r = shards_->rows(k, n);
    const Batch rows = batch_rows(b, r);
    CriticShard& p = parts[static_cast<std::size_t>(k)];
    p.in = targets_at(rows, r.first);
    p.q = critic_forward(*critics_.online, rows.obs, p.in.actions, &p.tape,
                         config_.bfloat16);  // [E, R, M]
    p.diff = p.q.select(2, 0) - p.in.target.view({1, r.size});
    if (penalty) p.penalty_values = penalty->row_values(p.q, p.in, p.kept);
  };
  const auto backward = [&](int k) {
    CriticShard& p = parts[static_cast<std::size_t>(k)];
    torch::Tensor grad_q = torch::zeros_like(p.q);
    grad_q.select(2, 0).copy_(p.diff / static_cast<double>(n));
    if (penalty) penalty->add_gradient(p.kept, weight, n, grad_q);
    // Each shard clears what it adds into, shard 0 the parameters' own grads.
    if (k > 0)
      critic_sinks_[static_cast<std::size_t>(k - 1)]->zero();
    else
      critic_opt_->params.zero_grad();
    critic_backward(*critics_.online, p.tape, grad_q, CriticGradients::kParameters,
                    sink_of(critic_sinks_, k));
  };
  if (fixed_weight) {
    shards_->run([&](int k) {
      forward(k);
      backward(k);
    });
  } else {
    shards_->run(forward);
  }
  const torch::Tensor diff = joined(parts, &CriticShard::diff, 1);  // [E, B]
  stats.critic_loss = 0.5 * diff.pow(2).mean(1).sum().item<double>();
  if (penalty)
    stats.critic_loss +=
        penalty->weigh(joined(parts, &CriticShard::penalty_values, 1), weight, stats);
  if (!fixed_weight) shards_->run(backward);
  step_with_shard_gradients(*critic_opt_, critic_sinks_);
}

// Adam on the sum of the shards' gradients (shard order), each shard's thread taking a slice of
// the parameters: elementwise, so the slices give the bits of one pass.
void ActorCritic::step_with_shard_gradients(FlatOptimizer& opt, const ShardSinks& sinks) {
  opt.adam.begin_step();
  const long size = opt.params.size();
  shards_->run([&](int k) {
    const BatchShards::Rows r = shards_->elements(k, size);
    for (const auto& sink : sinks)
      sink->add_to_owner(r.first, r.size);
    opt.adam.step_elements(r.first, r.size);
  });
}

void ActorCritic::fit_critics(const Batch& b, const torch::Tensor& target, UpdateStats& stats) {
  fit_critics(
      b,
      [&](const Batch& rows, long first) {
        return CriticTargets{rows.act.unsqueeze(1), target.narrow(0, first, rows.obs.size(0)), {}};
      },
      nullptr, stats);
}

void ActorCritic::temperature_step(double mean_logp) {
  // Keep the policy's entropy near the target. The loss
  // -mean(log_alpha (log pi + target entropy)) has the gradient -mean(log pi) - target entropy.
  alpha_opt_->params.zero_grad();
  log_alpha_.mutable_grad().fill_(-(mean_logp + config_.target_entropy));
  alpha_opt_->adam.step();
}

namespace {

// A shard's share of the actor's step.
struct ActorShard {
  Batch rows;
  ActorTape tape;
  CriticTape pi_tape;
  torch::Tensor log_prob, data_log_prob, q_min, which;
};

}  // namespace

// By the hand-written passes of both networks: dQ/da from the critics' backward pass enters the
// actor's.
double ActorCritic::actor_step(const Batch& b, const torch::Tensor& noise, double alpha,
                               const ActorObjective& objective, UpdateStats& stats, int head) {
  Actor& actor = actors_[head];
  FlatOptimizer& opt = *actor_opts_.at(static_cast<std::size_t>(head));
  const auto& sinks = actor_sinks_[static_cast<std::size_t>(head)];
  const long n = b.obs.size(0);
  const bool cloning = objective.kind == ActorObjective::Kind::kCloneData;
  const bool clone_term = cloning || objective.bc_weight > 0;
  const double per_row = 1.0 / static_cast<double>(n);
  std::vector<ActorShard> parts(static_cast<std::size_t>(shards_->count()));
  const auto forward = [&](int k) {
    const BatchShards::Rows r = shards_->rows(k, n);
    ActorShard& p = parts[static_cast<std::size_t>(k)];
    p.rows = batch_rows(b, r);
    const ActorSample pi = actor_forward(*actor, p.rows.obs, noise.narrow(0, r.first, r.size),
                                         clone_term ? p.rows.act : torch::Tensor(), &p.tape);
    const torch::Tensor q_pi = critic_forward(*critics_.online, p.rows.obs, pi.action.unsqueeze(1),
                                              &p.pi_tape, config_.bfloat16);
    std::tie(p.q_min, p.which) = q_pi.min(0);  // [R, 1]
    p.log_prob = pi.log_prob;
    // The cloning terms' log pi(a_data), rows that may not be cloned counting 0.
    p.data_log_prob =
        p.rows.clone.defined() && clone_term ? pi.data_log_prob * p.rows.clone : pi.data_log_prob;
  };
  double grad_data = cloning ? -per_row : 0;  // dL/dlog pi(a_data) of a row
  const auto backward = [&](int k) {
    ActorShard& p = parts[static_cast<std::size_t>(k)];
    torch::Tensor da;  // dL/daction
    if (!cloning) {
      // d(-mean_B min_E Q)/dQ: -1/B on the smallest critic of each state.
      const long rows = p.rows.obs.size(0), members = critics_.online->members();
      const torch::Tensor grad_pi =
          -torch::one_hot(p.which.view({rows}), members).t().to(torch::kFloat).view({-1, rows, 1}) *
          per_row;
      da = critic_backward(*critics_.online, p.pi_tape, grad_pi, CriticGradients::kActions)
               .sum(0)
               .view({rows, -1});
    }
    if (k > 0)
      sinks[static_cast<std::size_t>(k - 1)]->zero();
    else
      opt.params.zero_grad();
    actor_backward(*actor, p.tape, da, alpha * per_row, grad_data, p.rows.clone, sink_of(sinks, k));
  };
  // TD3+BC's weight depends on every row's Q: the shards pause for it.
  const bool q_weighted = clone_term && !cloning;
  if (q_weighted) {
    shards_->run(forward);
  } else {
    shards_->run([&](int k) {
      forward(k);
      backward(k);
    });
  }
  const torch::Tensor q_min = joined(parts, &ActorShard::q_min, 0);
  const torch::Tensor data_log_prob = joined(parts, &ActorShard::data_log_prob, 0);
  const double mean_logp = joined(parts, &ActorShard::log_prob, 0).mean().item<double>();
  double loss = alpha * mean_logp;
  if (cloning) {
    // alpha log pi - log pi(a_data), before trusting the critics (CQL authors' code).
    loss -= data_log_prob.mean().item<double>();
  } else {
    loss -= q_min.mean().item<double>();
    if (clone_term) {
      // TD3+BC's term: - bc_weight mean|Q| log pi(a_data), |Q| held constant.
      const double weight = objective.bc_weight * q_min.abs().mean().item<double>();
      loss -= weight * data_log_prob.mean().item<double>();
      grad_data = -weight * per_row;
    }
  }
  if (q_weighted) shards_->run(backward);
  step_with_shard_gradients(opt, sinks);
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
  shards_->run([&](int k) {
    const BatchShards::Rows r = shards_->elements(k, target_->size());
    polyak_update(*target_, critic_opt_->params, config_.tau, r.first, r.size);
  });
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
  detail::load_torch_file(la, (fs::path(dir) / "log_alpha.pt").string(), "a temperature");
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
