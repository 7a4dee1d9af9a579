#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include <auvnav/learning/actor_pass.hpp>
#include <auvnav/learning/critic_pass.hpp>
#include <auvnav/learning/sac.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

// torch::save into memory, then an atomic file write.
template <class T>
void save_atomically(const T& thing, const fs::path& path) {
  std::ostringstream out(std::ios::binary);
  torch::save(thing, out);
  sim::write_file_atomically(path, out.str());
}

// torch::load into a built module, refusing a file of other sizes: torch::load itself swaps in
// whatever shapes the file holds and the mismatch surfaces later, far from its cause.
template <class Module>
void load_same_sizes(Module& module, const fs::path& path, const std::string& sizes) {
  std::vector<std::vector<std::int64_t>> built;
  for (const torch::Tensor& p : module->parameters())
    built.push_back(p.sizes().vec());
  torch::load(module, path.string());
  const auto loaded = module->parameters();
  for (std::size_t i = 0; i < loaded.size(); ++i)
    if (i >= built.size() || loaded[i].sizes().vec() != built[i])
      throw std::runtime_error(
          path.string() + ": parameter " + std::to_string(i) + " is " +
          c10::str(loaded[i].sizes()) + ", this configuration's is " +
          (i < built.size() ? c10::str(c10::IntArrayRef(built[i])) : "absent") + " (" + sizes +
          " must be those it was written with)");
}

}  // namespace

nlohmann::json SacConfig::to_json() const {
  return {{"hidden", hidden},
          {"layers", layers},
          {"actor_lr", actor_lr},
          {"critic_lr", critic_lr},
          {"alpha_lr", alpha_lr},
          {"gamma", gamma},
          {"tau", tau},
          {"target_entropy", target_entropy},
          {"initial_alpha", initial_alpha},
          {"batch", batch},
          {"critics", critics},
          {"action_repeat", action_repeat},
          {"bfloat16", bfloat16},
          {"policy_average", policy_average}};
}

SacConfig SacConfig::from_json(const nlohmann::json& j) {
  SacConfig c;
  for (const auto& [key, value] : j.items()) {
    if (key == "bfloat16") {
      if (!value.is_boolean()) throw std::runtime_error("sac.bfloat16: expected true or false");
      c.bfloat16 = value.get<bool>();
      continue;
    }
    if (!value.is_number()) throw std::runtime_error("sac." + key + ": expected a number");
    if (key == "hidden")
      c.hidden = value.get<int>();
    else if (key == "layers")
      c.layers = value.get<int>();
    else if (key == "actor_lr")
      c.actor_lr = value.get<double>();
    else if (key == "critic_lr")
      c.critic_lr = value.get<double>();
    else if (key == "alpha_lr")
      c.alpha_lr = value.get<double>();
    else if (key == "gamma")
      c.gamma = value.get<double>();
    else if (key == "tau")
      c.tau = value.get<double>();
    else if (key == "target_entropy")
      c.target_entropy = value.get<double>();
    else if (key == "initial_alpha")
      c.initial_alpha = value.get<double>();
    else if (key == "batch")
      c.batch = value.get<int>();
    else if (key == "critics")
      c.critics = value.get<int>();
    else if (key == "action_repeat")
      c.action_repeat = value.get<int>();
    else if (key == "policy_average")
      c.policy_average = value.get<double>();
    else
      throw std::runtime_error("sac." + key + ": unknown key");
  }
  if (c.critics < 2) throw std::runtime_error("sac.critics: expected at least 2 (the twins)");
  if (c.hidden < 1 || c.layers < 1 || c.batch < 1 || c.action_repeat < 1 || c.gamma <= 0 ||
      c.gamma >= 1 || c.tau <= 0 || c.tau > 1 || c.actor_lr <= 0 || c.critic_lr <= 0 ||
      c.alpha_lr <= 0 || c.initial_alpha <= 0 || c.policy_average < 0 || c.policy_average > 1) {
    throw std::runtime_error(
        "sac: sizes must be >= 1, 0 < gamma < 1, 0 < tau <= 1, rates and alpha > 0, "
        "0 <= policy_average <= 1");
  }
  if (c.bfloat16 && !cpu_has_bf16_matmul())
    throw std::runtime_error(
        "sac.bfloat16: this CPU has no bfloat16 matrix instructions (AMX-BF16 or "
        "AVX512-BF16), where bfloat16 would only be slower; set it to false");
  return c;
}

nlohmann::json CqlConfig::to_json() const {
  nlohmann::json j = {
      {"weight", weight},         {"sampled_actions", sampled_actions}, {"lagrange", lagrange},
      {"target_gap", target_gap}, {"backup_entropy", backup_entropy},   {"bc_steps", bc_steps},
      {"bc_weight", bc_weight},   {"reward_scale", reward_scale}};
  if (collision_penalty) j["collision_penalty"] = *collision_penalty;
  if (heads > 1) j["heads"] = heads;  // single-actor runs keep the provenance they had
  return j;
}

CqlConfig CqlConfig::from_json(const nlohmann::json& j) {
  CqlConfig c;
  c.enabled = true;
  for (const auto& [key, value] : j.items()) {
    const bool flag = key == "lagrange" || key == "backup_entropy";
    if (flag ? !value.is_boolean() : !value.is_number())
      throw std::runtime_error("cql." + key +
                               (flag ? ": expected true or false" : ": expected a number"));
    if (key == "weight")
      c.weight = value.get<double>();
    else if (key == "sampled_actions")
      c.sampled_actions = value.get<int>();
    else if (key == "lagrange")
      c.lagrange = value.get<bool>();
    else if (key == "target_gap")
      c.target_gap = value.get<double>();
    else if (key == "backup_entropy")
      c.backup_entropy = value.get<bool>();
    else if (key == "reward_scale")
      c.reward_scale = value.get<double>();
    else if (key == "bc_steps")
      c.bc_steps = static_cast<long>(value.get<double>());
    else if (key == "bc_weight")
      c.bc_weight = value.get<double>();
    else if (key == "collision_penalty") {
      c.collision_penalty = value.get<double>();
      if (!std::isfinite(*c.collision_penalty))
        throw std::runtime_error("cql.collision_penalty: expected a finite number");
    } else
      throw std::runtime_error("cql." + key + ": unknown key");
  }
  if (c.weight <= 0 || c.sampled_actions < 1 || c.reward_scale <= 0 || c.bc_weight < 0)
    throw std::runtime_error(
        "cql: weight and reward_scale must be > 0, sampled_actions >= 1, bc_weight >= 0");
  return c;
}

nlohmann::json IqlConfig::to_json() const {
  nlohmann::json j = {
      {"expectile", expectile}, {"temperature", temperature}, {"max_weight", max_weight}};
  // Written only for kMaxQ: weighted-cloning runs keep the provenance they had before.
  if (extraction == Extraction::kMaxQ) {
    j["extraction"] = "max_q";
    j["bc_weight"] = bc_weight;
  }
  if (conservative_weight > 0) {
    j["conservative_weight"] = conservative_weight;
    j["sampled_actions"] = sampled_actions;
  }
  return j;
}

IqlConfig IqlConfig::from_json(const nlohmann::json& j) {
  IqlConfig c;
  c.enabled = true;
  bool bc_weight_set = false;
  for (const auto& [key, value] : j.items()) {
    if (key == "extraction") {
      const std::string name = value.is_string() ? value.get<std::string>() : "";
      if (name == "weighted_cloning")
        c.extraction = Extraction::kWeightedCloning;
      else if (name == "max_q")
        c.extraction = Extraction::kMaxQ;
      else
        throw std::runtime_error("iql.extraction: expected weighted_cloning or max_q, got " +
                                 value.dump());
      continue;
    }
    if (!value.is_number()) throw std::runtime_error("iql." + key + ": expected a number");
    if (key == "bc_weight") {
      c.bc_weight = value.get<double>();
      bc_weight_set = true;
    } else if (key == "conservative_weight") {
      c.conservative_weight = value.get<double>();
    } else if (key == "sampled_actions") {
      const double count = value.get<double>();
      if (count != std::floor(count) || count < 1 || count > 1024)
        throw std::runtime_error("iql.sampled_actions: expected a whole number from 1 to 1024");
      c.sampled_actions = static_cast<int>(count);
    } else if (key == "expectile")
      c.expectile = value.get<double>();
    else if (key == "temperature")
      c.temperature = value.get<double>();
    else if (key == "max_weight")
      c.max_weight = value.get<double>();
    else
      throw std::runtime_error("iql." + key + ": unknown key");
  }
  if (!(c.expectile > 0 && c.expectile < 1) || !(c.temperature >= 0) || !(c.max_weight > 0) ||
      !std::isfinite(c.temperature) || !std::isfinite(c.max_weight))
    throw std::runtime_error(
        "iql: expected 0 < expectile < 1, a finite temperature >= 0 and max_weight > 0");
  if (!(c.bc_weight >= 0) || !std::isfinite(c.bc_weight))
    throw std::runtime_error("iql.bc_weight: expected a finite number >= 0");
  if (!(c.conservative_weight >= 0) || !std::isfinite(c.conservative_weight))
    throw std::runtime_error("iql.conservative_weight: expected a finite number >= 0");
  if (bc_weight_set && c.extraction != Extraction::kMaxQ)
    throw std::runtime_error("iql.bc_weight: only used with extraction: max_q");
  return c;
}

torch::Tensor normal_noise(long rows, long cols, sim::Rng& rng) {
  torch::Tensor t = torch::empty({rows, cols});
  float* p = t.data_ptr<float>();
  for (long i = 0; i < rows * cols; ++i)
    p[i] = static_cast<float>(rng.normal());
  return t;
}

SacAgent::SacAgent(const SacConfig& c, std::uint64_t seed, const CqlConfig& cql,
                   const IqlConfig& iql)
    : config_(c),
      cql_(cql),
      iql_(iql),
      actors_([&] {
        torch::manual_seed(seed);  // initial weights only; every later draw is our Rng's
        return std::vector<Actor>{Actor(kObservationWidth, kActionWidth, c.hidden, c.layers)};
      }()),
      critics_(kObservationWidth, kActionWidth, c.hidden, c.layers, c.critics) {
  if (cql.heads < 1 || (cql.heads > 1 && !cql.enabled))
    throw std::invalid_argument("SacAgent: several actor heads are a CQL option (heads >= 1)");
  // Heads after the first are drawn after the critics, so a one-head run starts as before.
  for (int k = 1; k < cql.heads; ++k)
    actors_.emplace_back(kObservationWidth, kActionWidth, c.hidden, c.layers);
  log_alpha_ = torch::full({1}, std::log(c.initial_alpha), torch::requires_grad());
  log_cql_weight_ = torch::full({1}, std::log(cql.weight), torch::requires_grad());
  for (Actor& a : actors_)
    actor_opts_.push_back(std::make_unique<Optimized>(a->parameters(), c.actor_lr));
  critic_opt_ = std::make_unique<Optimized>(critics_.online->parameters(), c.critic_lr);
  alpha_opt_ = std::make_unique<Optimized>(std::vector<torch::Tensor>{log_alpha_}, c.alpha_lr);
  cql_weight_opt_ =
      std::make_unique<Optimized>(std::vector<torch::Tensor>{log_cql_weight_}, c.critic_lr);
  target_params_ = FlatParameters(critics_.target->parameters());
  if (cql.enabled && iql.enabled)
    throw std::invalid_argument("SacAgent: CQL and IQL are two methods, enable one");
  if (iql.enabled) {
    value_ = EnsembleMlp(1, kObservationWidth, c.hidden, c.layers, 1);
    value_opt_ = std::make_unique<Optimized>(value_->parameters(), c.critic_lr);
  }
  if (c.policy_average > 0) {
    for (std::size_t k = 0; k < actors_.size(); ++k) {
      averaged_.emplace_back(kObservationWidth, kActionWidth, c.hidden, c.layers);
      freeze(*averaged_.back());
      averaged_params_.emplace_back(averaged_.back()->parameters());
      torch::NoGradGuard guard;
      averaged_params_.back().values().copy_(actor_opts_[k]->params.values());
    }
  }
}

// The CQL(H) term for every critic, summed: weight * (logsumexp_a Q(s, a) - Q(s, a_data)).
// Each sampled action enters the log-sum-exp divided by its proposal density (uniform: 0.5^3,
// policy: pi(a|.)), so the sum estimates log of the integral of exp Q over the action box.
// `q` [E, B, 1 + 3k] holds Q of the logged action, then of k uniform, k pi(s) and k pi(s')
// actions at each state; adds the term's gradient to `grad_q` and returns its value.
double SacAgent::conservative_penalty(const torch::Tensor& q, const torch::Tensor& log_density,
                                      torch::Tensor& grad_q, UpdateStats& stats) {
  const long n = q.size(1);
  const torch::Tensor q_data = q.select(2, 0);                               // [E, B]
  const torch::Tensor logits = q.narrow(2, 1, q.size(2) - 1) - log_density;  // [E, B, 3k]
  const torch::Tensor lse = logits.logsumexp(2);                             // [E, B]
  const torch::Tensor gap = (lse - q_data).mean(1);                          // [E]
  stats.cql_gap = gap.mean().item<double>();
  double weight = cql_.enabled ? cql_.weight : iql_.conservative_weight, offset = 0;
  if (cql_.enabled && cql_.lagrange) {
    // Lagrange: the weight grows while the gap exceeds its target and shrinks below it.
    const torch::Tensor w = log_cql_weight_.exp().clamp(0.0, 1e6);
    const torch::Tensor weight_loss = -(w * (gap - cql_.target_gap)).sum();
    cql_weight_opt_->params.zero_grad();
    weight_loss.backward();
    cql_weight_opt_->adam.step();
    weight = w.item<double>();
    offset = cql_.target_gap;
  }
  stats.cql_weight = weight;
  // d/dq of weight * mean_B(lse - q_data): the softmax over the samples, minus one on the data.
  const double scale = weight / static_cast<double>(n);
  grad_q.narrow(2, 1, q.size(2) - 1).add_(torch::softmax(logits, 2), scale);
  grad_q.select(2, 0).sub_(scale);
  return weight * (gap - offset).sum().item<double>();
}

UpdateStats SacAgent::update(const Batch& b, sim::Rng& rng,
                             const std::vector<Batch>& head_batches) {
  if (iql_.enabled) return iql_update(b, rng);
  if (heads() > 1 && head_batches.size() != actors_.size())
    throw std::invalid_argument("SacAgent::update: one batch per head expected");
  const long n = b.obs.size(0);
  const torch::Tensor noise_next = normal_noise(n, kActionWidth, rng);
  const torch::Tensor noise_now = normal_noise(n, kActionWidth, rng);
  const double alpha = std::exp(log_alpha_.item<double>());
  UpdateStats stats;
  stats.alpha = alpha;
  critic_step(b, noise_next, alpha, rng, stats);
  double mean_logp = 0;
  if (heads() == 1) {
    mean_logp = actor_step(b, noise_now, alpha, stats);
  } else {
    // Each head from its own rows; the logged figures are the heads' means.
    for (std::size_t k = 0; k < actors_.size(); ++k) {
      const Batch& own = head_batches[k];
      UpdateStats one;
      mean_logp +=
          actor_step(own, normal_noise(own.obs.size(0), kActionWidth, rng), alpha, one, k) /
          heads();
      stats.actor_loss += one.actor_loss / heads();
      stats.q_mean += one.q_mean / heads();
    }
  }
  ++updates_;
  temperature_step(mean_logp);
  follow_online_networks();
  stats.entropy = -mean_logp;
  return stats;
}

// Critics: soft Bellman backup from the target critics' minimum, and for CQL the penalty over
// sampled actions, all M = 1 + 3k actions of a state in one pass through every critic.
void SacAgent::critic_step(const Batch& b, const torch::Tensor& noise_next, double alpha,
                           sim::Rng& rng, UpdateStats& stats) {
  const long k = cql_.enabled ? cql_.sampled_actions : 0;
  torch::Tensor target, actions = b.act.unsqueeze(1), log_density;
  {
    torch::NoGradGuard guard;
    const bool entropy = !cql_.enabled || cql_.backup_entropy;
    if (heads() == 1) {
      const ActorSample next = actor_forward(*actors_[0], b.next_obs, noise_next, {}, nullptr);
      const torch::Tensor next_q =
          std::get<0>(critic_forward(*critics_.target, b.next_obs, next.action.unsqueeze(1),
                                     nullptr, config_.bfloat16)
                          .min(0));
      target = b.reward + config_.gamma * (1.0 - b.done) *
                              (entropy ? next_q - alpha * next.log_prob : next_q);  // [B, 1]
      if (cql_.enabled) std::tie(actions, log_density) = with_sampled_actions(b, k, rng);
    } else {
      // The switching policy at s': each head's draw, the one the target critics value most.
      const HeadChoice next = draw_best_head(*critics_.target, b.next_obs, noise_next);
      target = b.reward + config_.gamma * (1.0 - b.done) *
                              (entropy ? next.value - alpha * next.log_prob : next.value);
      const torch::Tensor now =
          best_proposal(*critics_.target, b.obs, heads_greedy(b.obs, false)).second;
      std::tie(actions, log_density) = with_sampled_actions(b, k, rng, now, next.head);
    }
  }
  fit_critics(b, actions, target, log_density, stats);
}

torch::Tensor SacAgent::proposal_values(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                                        const torch::Tensor& proposals) {
  return std::get<0>(critic_forward(critics, obs, proposals, nullptr, config_.bfloat16).min(0));
}

std::pair<torch::Tensor, torch::Tensor> SacAgent::best_proposal(EnsembleMlpImpl& critics,
                                                                const torch::Tensor& obs,
                                                                const torch::Tensor& proposals) {
  auto [value, index] = proposal_values(critics, obs, proposals).max(1);
  return {value.view({obs.size(0), 1}), index};
}

torch::Tensor SacAgent::heads_greedy(const torch::Tensor& obs, bool averaged) {
  std::vector<torch::Tensor> actions;
  for (int k = 0; k < heads(); ++k)
    actions.push_back((averaged ? policy(k) : actors_[static_cast<std::size_t>(k)])->greedy(obs));
  return torch::stack(actions, 1);  // [B, K, A]
}

SacAgent::HeadChoice SacAgent::draw_best_head(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                                              const torch::Tensor& noise) {
  std::vector<torch::Tensor> actions, log_probs;
  for (Actor& head : actors_) {
    const ActorSample s = actor_forward(*head, obs, noise, {}, nullptr);
    actions.push_back(s.action);
    log_probs.push_back(s.log_prob);
  }
  HeadChoice c;
  std::tie(c.value, c.head) = best_proposal(critics, obs, torch::stack(actions, 1));
  c.log_prob = torch::cat(log_probs, 1).gather(1, c.head.view({-1, 1}));
  return c;
}

ActorSample SacAgent::policy_draws(const torch::Tensor& obs, const torch::Tensor& noise,
                                   const torch::Tensor& head) {
  if (heads() == 1) return actor_forward(*actors_[0], obs, noise, {}, nullptr);
  const long rows = noise.size(0), per_state = rows / obs.size(0);
  std::vector<torch::Tensor> actions, log_probs;
  for (Actor& a : actors_) {
    const ActorSample s = actor_forward(*a, obs, noise, {}, nullptr);
    actions.push_back(s.action);
    log_probs.push_back(s.log_prob);
  }
  const torch::Tensor pick = head.repeat_interleave(per_state);  // [B k]
  const torch::Tensor row = torch::arange(rows, torch::kLong);
  ActorSample out;
  out.action = torch::stack(actions).index({pick, row});      // [B k, A]
  out.log_prob = torch::stack(log_probs).index({pick, row});  // [B k, 1]
  return out;
}

std::pair<torch::Tensor, torch::Tensor> SacAgent::with_sampled_actions(
    const Batch& b, long k, sim::Rng& rng, const torch::Tensor& head_now,
    const torch::Tensor& head_next) {
  torch::NoGradGuard guard;
  const long n = b.obs.size(0);
  torch::Tensor uniform = torch::empty({n, k, kActionWidth});
  float* p = uniform.data_ptr<float>();
  for (long i = 0; i < n * k * kActionWidth; ++i)
    p[i] = static_cast<float>(rng.uniform(-1, 1));
  const ActorSample now = policy_draws(b.obs, normal_noise(n * k, kActionWidth, rng), head_now);
  const ActorSample later =
      policy_draws(b.next_obs, normal_noise(n * k, kActionWidth, rng), head_next);
  torch::Tensor actions =
      torch::cat({b.act.unsqueeze(1), uniform, now.action.view({n, k, kActionWidth}),
                  later.action.view({n, k, kActionWidth})},
                 1);
  torch::Tensor log_density = torch::cat({torch::full({n, k}, kActionWidth * std::log(0.5)),
                                          now.log_prob.view({n, k}), later.log_prob.view({n, k})},
                                         1);
  return {actions, log_density};
}

void SacAgent::fit_critics(const Batch& b, const torch::Tensor& actions,
                           const torch::Tensor& target, const torch::Tensor& log_density,
                           UpdateStats& stats) {
  const long n = b.obs.size(0);
  CriticTape tape;
  const torch::Tensor q =
      critic_forward(*critics_.online, b.obs, actions, &tape, config_.bfloat16);  // [E, B, M]
  const torch::Tensor diff = q.select(2, 0) - target.view({1, n});                // [E, B]
  stats.critic_loss = 0.5 * diff.pow(2).mean(1).sum().item<double>();
  torch::Tensor grad_q = torch::zeros_like(q);
  grad_q.select(2, 0).copy_(diff / static_cast<double>(n));
  if (log_density.defined())
    stats.critic_loss += conservative_penalty(q, log_density, grad_q, stats);
  critic_opt_->params.zero_grad();
  critic_backward(*critics_.online, tape, grad_q, true, false);
  critic_opt_->adam.step();
}

// Actor: maximize min Q - alpha log pi (and, for CQL, clone the data), by the hand-written
// passes of both networks: dQ/da from the critics' backward pass enters the actor's. Returns
// the batch's mean log pi, for the temperature.
void SacAgent::temperature_step(double mean_logp) {
  // Keep the policy's entropy near the target. The loss
  // -mean(log_alpha (log pi + target entropy)) has the gradient -mean(log pi) - target entropy.
  alpha_opt_->params.zero_grad();
  log_alpha_.mutable_grad().fill_(-(mean_logp + config_.target_entropy));
  alpha_opt_->adam.step();
}

double SacAgent::actor_step(const Batch& b, const torch::Tensor& noise, double alpha,
                            UpdateStats& stats, std::size_t head) {
  Actor& actor = actors_[head];
  Optimized& opt = *actor_opts_[head];
  const long n = b.obs.size(0);
  const bool cloning = cql_.enabled && updates_ < cql_.bc_steps;  // CQL's warm start
  const double bc_weight = cql_.enabled ? cql_.bc_weight : iql_.enabled ? iql_.bc_weight : 0.0;
  const bool clone_term = cloning || bc_weight > 0;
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
    da = critic_backward(*critics_.online, pi_tape, grad_pi, false, true).sum(0).view({n, -1});
    loss -= q_min.mean().item<double>();
    if (clone_term) {
      // TD3+BC's term: - bc_weight mean|Q| log pi(a_data), |Q| held constant.
      const double weight = bc_weight * q_min.abs().mean().item<double>();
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

namespace {

// Each row's flying head (-1: none yet) stays unless `best` is worth more than `margin` over it;
// `best` becomes the heads flown.
void keep_flying(const torch::Tensor& values, torch::Tensor& best,
                 std::vector<std::int64_t>& flying, double margin) {
  const torch::Tensor q = values.to(torch::kFloat).contiguous();
  best = best.contiguous();
  const auto v = q.accessor<float, 2>();
  auto b = best.accessor<std::int64_t, 1>();
  flying.resize(static_cast<std::size_t>(q.size(0)), -1);
  for (long i = 0; i < q.size(0); ++i) {
    std::int64_t& head = flying[static_cast<std::size_t>(i)];
    if (head < 0 || v[i][b[i]] > v[i][head] + margin) head = b[i];
    b[i] = head;
  }
}

}  // namespace

// The target critics, and the averaged policy if there is one, a step towards the online ones.
void SacAgent::follow_online_networks() {
  polyak_update(target_params_, critic_opt_->params, config_.tau);
  for (std::size_t k = 0; k < averaged_params_.size(); ++k)
    polyak_update(averaged_params_[k], actor_opts_[k]->params, config_.policy_average);
}

torch::Tensor SacAgent::switch_greedy(const torch::Tensor& obs, std::vector<std::int64_t>* flying,
                                      double margin, const AppliedActions& applied) {
  torch::NoGradGuard guard;
  if (heads() == 1) return policy()->greedy(obs);
  const torch::Tensor all = heads_greedy(obs, true);
  const torch::Tensor q = proposal_values(*critics_.online, obs, applied ? applied(all) : all);
  torch::Tensor best = std::get<1>(q.max(1));
  if (flying) keep_flying(q, best, *flying, margin);
  return all.index({torch::arange(obs.size(0), torch::kLong), best});
}

// IQL in the authors' order: the value towards the expectile of the target critics' Q on the
// logged actions, the actor by advantage-weighted regression on the new value, the critics
// towards r + gamma V(s'), then the target critics. No sampling: the update draws nothing.
UpdateStats SacAgent::iql_update(const Batch& b, sim::Rng& rng) {
  const long n = b.obs.size(0);
  UpdateStats stats;
  torch::Tensor q_data;  // min over the target critics of Q(s, a_data) [B, 1]
  {
    torch::NoGradGuard guard;
    q_data = std::get<0>(
        critic_forward(*critics_.target, b.obs, b.act.unsqueeze(1), nullptr, config_.bfloat16)
            .min(0));
  }
  {
    const torch::Tensor u = q_data - value_->forward(b.obs).view({n, 1});
    const torch::Tensor weight = torch::where(u < 0, 1.0 - iql_.expectile, iql_.expectile);
    const torch::Tensor loss = (weight * u.pow(2)).mean();
    value_opt_->params.zero_grad();
    loss.backward();
    value_opt_->adam.step();
    stats.value_loss = loss.item<double>();
  }
  torch::Tensor v_now, v_next;
  {
    torch::NoGradGuard guard;
    v_now = value_->forward(b.obs).view({n, 1});
    v_next = value_->forward(b.next_obs).view({n, 1});
  }
  if (iql_.extraction == IqlConfig::Extraction::kMaxQ) {
    const double alpha = std::exp(log_alpha_.item<double>());
    stats.alpha = alpha;
    const double mean_logp = actor_step(b, normal_noise(n, kActionWidth, rng), alpha, stats);
    temperature_step(mean_logp);
    stats.entropy = -mean_logp;
  } else {
    // -mean(w log pi(a_data | s)), w = min(exp(temperature (Q - V)), max_weight), 0 on rows
    // that may not be cloned.
    torch::Tensor w = ((q_data - v_now) * iql_.temperature).exp().clamp_max(iql_.max_weight);
    if (b.clone.defined()) w = w * b.clone;  // [B, 1]
    ActorTape tape;
    const ActorSample pi =
        actor_forward(*actors_[0], b.obs, torch::zeros({n, kActionWidth}), b.act, &tape);
    actor_opts_[0]->params.zero_grad();
    actor_backward_weighted(*actors_[0], tape, -w / static_cast<double>(n));
    actor_opts_[0]->adam.step();
    stats.actor_loss = -(w * pi.data_log_prob).mean().item<double>();
    stats.entropy = -pi.data_log_prob.mean().item<double>();  // of the logged actions
  }

  const torch::Tensor target = b.reward + config_.gamma * (1.0 - b.done) * v_next;
  if (iql_.conservative_weight > 0) {
    const auto [actions, log_density] = with_sampled_actions(b, iql_.sampled_actions, rng);
    fit_critics(b, actions, target, log_density, stats);
  } else {
    fit_critics(b, b.act.unsqueeze(1), target, torch::Tensor(), stats);
  }
  ++updates_;
  follow_online_networks();
  stats.q_mean = q_data.mean().item<double>();
  return stats;
}

torch::Tensor SacAgent::explore(const torch::Tensor& obs, sim::Rng& rng) {
  torch::NoGradGuard guard;
  return actors_[0]->sample(obs, normal_noise(obs.size(0), kActionWidth, rng)).first;
}

torch::Tensor SacAgent::greedy(const torch::Tensor& obs) {
  torch::NoGradGuard guard;
  return actors_[0]->greedy(obs);
}

namespace {
// Head k's file: the single actor's name for head 0, so one-head checkpoints are as before.
fs::path head_file(const std::string& dir, const std::string& stem, std::size_t k) {
  return fs::path(dir) / (stem + (k == 0 ? "" : "-" + std::to_string(k)) + ".pt");
}
}  // namespace

void SacAgent::save(const std::string& dir) const {
  fs::create_directories(dir);
  for (std::size_t k = 0; k < actors_.size(); ++k) {
    save_atomically(actors_[k], head_file(dir, "actor", k));
    actor_opts_[k]->adam.save(head_file(dir, "actor_adam", k).string());
    if (config_.policy_average > 0)
      save_atomically(averaged_[k], head_file(dir, "actor_average", k));
  }
  save_atomically(critics_.online, fs::path(dir) / "critics.pt");
  save_atomically(critics_.target, fs::path(dir) / "critics_target.pt");
  save_atomically(log_alpha_, fs::path(dir) / "log_alpha.pt");
  critic_opt_->adam.save((fs::path(dir) / "critic_adam.pt").string());
  alpha_opt_->adam.save((fs::path(dir) / "alpha_adam.pt").string());
  if (cql_.enabled) {
    save_atomically(torch::full({1}, static_cast<double>(updates_), torch::kFloat64),
                    fs::path(dir) / "updates.pt");
    save_atomically(log_cql_weight_, fs::path(dir) / "log_cql_weight.pt");
    cql_weight_opt_->adam.save((fs::path(dir) / "cql_weight_adam.pt").string());
  }
  if (iql_.enabled) {
    save_atomically(value_, fs::path(dir) / "value.pt");
    value_opt_->adam.save((fs::path(dir) / "value_adam.pt").string());
  }
}

void SacAgent::load(const std::string& dir) {
  const std::string sizes = "sac.hidden, sac.layers and sac.critics";
  // Fewer heads saved than configured cannot resume; more would drop the rest without a word.
  std::size_t saved = 0;
  while (fs::exists(head_file(dir, "actor", saved)))
    ++saved;
  if (saved != actors_.size())
    throw std::runtime_error(dir + ": a checkpoint of a run with " + std::to_string(saved) +
                             " actor heads (actor.pt, actor-1.pt, ...) cannot continue with " +
                             std::to_string(actors_.size()));
  for (std::size_t k = 0; k < actors_.size(); ++k)
    load_same_sizes(actors_[k], head_file(dir, "actor", k), sizes);
  load_same_sizes(critics_.online, fs::path(dir) / "critics.pt", sizes);
  load_same_sizes(critics_.target, fs::path(dir) / "critics_target.pt", sizes);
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
  target_params_.rebind();
  if (config_.policy_average > 0) {
    for (std::size_t k = 0; k < actors_.size(); ++k) {
      const fs::path file = head_file(dir, "actor_average", k);
      if (!fs::exists(file))
        throw std::runtime_error(dir + ": no " + file.filename().string() +
                                 " (a checkpoint of a run without sac.policy_average cannot "
                                 "continue with it)");
      load_same_sizes(averaged_[k], file, sizes);
      freeze(*averaged_[k]);
      averaged_params_[k].rebind();
    }
  }
  for (std::size_t k = 0; k < actors_.size(); ++k)
    actor_opts_[k]->adam.load(head_file(dir, "actor_adam", k).string());
  critic_opt_->adam.load((fs::path(dir) / "critic_adam.pt").string());
  alpha_opt_->adam.load((fs::path(dir) / "alpha_adam.pt").string());
  if (cql_.enabled) {
    torch::Tensor n;
    torch::load(n, (fs::path(dir) / "updates.pt").string());
    updates_ = static_cast<long>(n.item<double>());
    torch::Tensor w;
    torch::load(w, (fs::path(dir) / "log_cql_weight.pt").string());
    torch::NoGradGuard guard;
    log_cql_weight_.copy_(w);
    cql_weight_opt_->adam.load((fs::path(dir) / "cql_weight_adam.pt").string());
  }
  if (iql_.enabled) {
    const fs::path file = fs::path(dir) / "value.pt";
    if (!fs::exists(file))
      throw std::runtime_error(dir + ": no value.pt (not a checkpoint of an IQL run)");
    load_same_sizes(value_, file, "sac.hidden and sac.layers");
    value_opt_->params.rebind();
    value_opt_->adam.load((fs::path(dir) / "value_adam.pt").string());
  }
}

namespace {
nlohmann::json policy_meta(const SacConfig& config, const nlohmann::json& provenance) {
  return {{"observation_layout", kPaperLayout.name},
          {"observation_version", kPaperLayout.version},
          {"observation_width", kPaperLayout.width},
          {"action_width", kActionWidth},
          {"hidden", config.hidden},
          {"layers", config.layers},
          {"critics", config.critics},
          {"action_repeat", config.action_repeat},
          {"provenance", provenance}};
}
}  // namespace

void save_actor(Actor& actor, const SacConfig& config, const nlohmann::json& provenance,
                const std::string& dir) {
  fs::create_directories(dir);
  save_atomically(actor, fs::path(dir) / "actor.pt");
  sim::write_file_atomically(fs::path(dir) / "actor.json",
                             policy_meta(config, provenance).dump(2) + "\n");
}

void save_switching_policy(const std::vector<Actor*>& heads, EnsembleMlp& critics,
                           const SacConfig& config, const nlohmann::json& provenance, double margin,
                           const std::string& dir) {
  std::string among;
  for (std::size_t k = 0; k < heads.size(); ++k) {
    const std::string name = "head-" + std::to_string(k);
    nlohmann::json own = provenance;
    own["head"] = k;
    save_actor(*heads[k], config, own, (fs::path(dir) / name).string());
    among += (k == 0 ? "" : "+") + name;
  }
  save_critics(critics, dir);
  nlohmann::json meta = policy_meta(config, provenance);
  meta["heads"] = heads.size();
  // The meta last: a folder is a switching policy once its actor.json says so.
  sim::write_file_atomically(fs::path(dir) / "select.json",
                             nlohmann::json{{"among", among}, {"margin", margin}}.dump() + "\n");
  sim::write_file_atomically(fs::path(dir) / "actor.json", meta.dump(2) + "\n");
}

namespace {

nlohmann::json load_policy_meta(const std::string& dir) {
  const fs::path meta_path = fs::path(dir) / "actor.json";
  std::ifstream in(meta_path);
  if (!in)
    throw std::runtime_error(
        meta_path.string() +
        ": cannot open (expected a policy folder with actor.json and actor.pt)");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(in);
    require_layout(meta.at("observation_layout").get<std::string>(),
                   meta.at("observation_version").get<int>(),
                   meta.at("observation_width").get<int>(), meta_path.string());
    // Read here so that a missing or mistyped size is reported with the file's name.
    meta.at("hidden").get<int>();
    meta.at("layers").get<int>();
    meta.value("critics", 2);  // folders written before the count was recorded hold the twins
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(meta_path.string() + ": " + e.what());
  }
  return meta;
}

}  // namespace

void save_critics(EnsembleMlp& critics, const std::string& dir) {
  fs::create_directories(dir);
  save_atomically(critics, fs::path(dir) / "critics.pt");
}

EnsembleMlp load_critics(const std::string& dir) {
  const fs::path file = fs::path(dir) / "critics.pt";
  if (!fs::exists(file))
    throw std::runtime_error(file.string() +
                             ": no such file (a policy folder written before critics were "
                             "exported with the actor; train-cql and train-sac write it)");
  const nlohmann::json meta = load_policy_meta(dir);
  EnsembleMlp critics(meta.value("critics", 2), kObservationWidth + kActionWidth,
                      meta.at("hidden").get<int>(), meta.at("layers").get<int>(), 1);
  load_same_sizes(critics, file, "actor.json's hidden, layers and critics");
  freeze(*critics);
  return critics;
}

int load_action_repeat(const std::string& dir) {
  std::ifstream in(fs::path(dir) / "actor.json");
  if (!in) return 1;
  try {
    return nlohmann::json::parse(in).value("action_repeat", 1);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(dir + "/actor.json: " + e.what());
  }
}

Actor load_actor(const std::string& dir) {
  const nlohmann::json meta = load_policy_meta(dir);
  if (meta.contains("heads"))
    throw std::runtime_error(dir + "/actor.json: a switching policy of " + meta["heads"].dump() +
                             " heads, which has no single actor; fly it with select:model=" + dir);
  Actor actor(kObservationWidth, kActionWidth, meta.at("hidden").get<int>(),
              meta.at("layers").get<int>());
  torch::load(actor, (fs::path(dir) / "actor.pt").string());
  actor->eval();
  return actor;
}

}  // namespace auvnav::learning
