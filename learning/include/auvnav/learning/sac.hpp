// Soft Actor-Critic (Haarnoja et al. 2018) with twin (or more) critics, target networks and
// automatic entropy tuning; the paper's Table 2 as defaults. CQL (Learning II) builds on the same
// pieces.
#pragma once

#include <functional>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include <auvnav/learning/actor_pass.hpp>
#include <auvnav/learning/flat_adam.hpp>
#include <auvnav/learning/networks.hpp>
#include <auvnav/learning/replay.hpp>

namespace auvnav::learning {

struct SacConfig {
  int hidden = 128, layers = 4;
  double actor_lr = 1e-4, critic_lr = 1e-4, alpha_lr = 1e-4;
  double gamma = 0.99, tau = 0.01;
  double target_entropy = -3.0;
  double initial_alpha = 1.0;
  int batch = 256;
  // Critics in the ensemble; targets and the actor take their minimum. 2 = SAC's twins (the
  // paper); more is SAC-N's pessimism (An et al. 2021), which grows with N. The logged critic
  // loss and CQL term are sums over the critics.
  int critics = 2;
  // Not in the paper: each decision is held for this many 0.1 s steps (an increment a step,
  // as in eq. 23-24), so one action moves a fin up to this many degrees and the credit of a
  // decision is not lost in the noise of a single step. 1 = the paper. Stored in actor.json.
  int action_repeat = 1;
  // The critics' passes in bfloat16 (critic_pass.hpp); refused on a CPU without bfloat16
  // matrix instructions. The actor and every stored weight stay float32.
  bool bfloat16 = false;
  // Not in the paper: the policy that is evaluated and shipped is an exponential moving average
  // of the actor's weights, each update moving it this fraction of the way (0 = the actor
  // itself). Offline, the actor keeps changing as much at the end as in the middle; the average
  // over the last ~1/rate updates changes less between evaluations.
  double policy_average = 0.0;

  nlohmann::json to_json() const;
  static SacConfig from_json(const nlohmann::json& j);  // throws naming a bad key
};

// CQL(H) (Kumar et al. 2020, the paper's eq. 22) on top of SAC: the critics also minimize
// weight * (log sum_a exp Q(s, a) - Q(s, a_data)), the log-sum-exp estimated by importance
// sampling over uniform actions and actions of the current policy at s and at s'.
struct CqlConfig {
  bool enabled = false;
  double weight = 5.0;          // beta (the paper's Table 2)
  int sampled_actions = 10;     // of each kind: uniform, pi(s), pi(s')
  bool lagrange = false;        // learn the weight so that the gap stays near target_gap
  double target_gap = 10.0;     // Lagrange variant only
  bool backup_entropy = false;  // subtract alpha log pi in the Bellman target (SAC's backup)
  long bc_steps = 0;  // the actor's first updates clone the data: alpha log pi - log pi(a_data)
  // Not CQL: after the warm start, the actor keeps cloning the data with this weight relative to
  // the size of Q (TD3+BC's normalization, Fujimoto & Gu 2021): actor loss
  // alpha log pi - Q - bc_weight mean|Q| log pi(a_data). 0 = the paper's CQL.
  double bc_weight = 0.0;
  // Dataset rewards are multiplied by this when loaded (CORL's reward_scale). The penalty's
  // weight only means something relative to the rewards' size: beta 5 was tuned on D4RL's
  // rewards of a few units a step, ours are about 0.02 (docs/learning.md).
  double reward_scale = 1.0;
  // The reward's collision_penalty to train with, in place of the one the dataset was logged
  // with (with_collision_penalty); unset = the dataset's. Success is what is measured, and the
  // logged penalty prices a collision at about as much as flying slowly enough to avoid it.
  std::optional<double> collision_penalty;
  // Not in the paper: the actor is this many Gaussian heads, each cloning and improving on the
  // rows of its own sources (TrainCqlConfig::heads), and the policy flies, at each decision, the
  // head whose action the critics value most (a mixture whose weights are the critics' argmax).
  // The backup takes the same choice at s', so the critics value that switching policy, and the
  // CQL term samples "the current policy" from the chosen head. 1 = the paper's single actor.
  // Set from the trainer's `heads` list, not from the cql section.
  int heads = 1;

  nlohmann::json to_json() const;
  static CqlConfig from_json(const nlohmann::json& j);  // throws naming a bad key
};

// IQL (Kostrikov et al. 2022), the other offline method: no action outside the data is ever
// evaluated. A value V(s) is fitted to an upper expectile of the target critics' Q(s, a_data),
// the critics to r + gamma V(s'), and the actor by advantage-weighted regression (Peng et al.
// 2019): maximize exp(temperature (Q - V)) log pi(a_data | s), the weight capped. The actor
// clones the logged actions that beat the value, whichever controller logged them, rather than
// climbing the critics' gradient from its own actions.
struct IqlConfig {
  bool enabled = false;
  double expectile = 0.7;     // tau of the value's asymmetric loss (the IQL paper, MuJoCo)
  double temperature = 3.0;   // beta of the advantage weights (the IQL paper, MuJoCo)
  double max_weight = 100.0;  // the weights' cap (the authors' code)
  // How the actor is drawn from the critics. kWeightedCloning is the IQL paper's (above).
  // kMaxQ is the CQL / SAC actor on the IQL critics: alpha log pi - min Q(s, pi(s)) -
  // bc_weight mean|Q| log pi(a_data), with SAC's temperature tuning ("DDPG+BC" extraction, which
  // Park et al. 2024 found to extract more than weighted cloning from the same value). The critics
  // and the value are trained as for kWeightedCloning; temperature and max_weight go unused.
  enum class Extraction { kWeightedCloning, kMaxQ };
  Extraction extraction = Extraction::kWeightedCloning;
  double bc_weight = 0.1;  // kMaxQ only
  // Not IQL: CQL's penalty (eq. 22, the same sampled actions as CqlConfig::sampled_actions) on
  // the critics beside IQL's in-sample backup, weight beta; 0 = IQL. Meant for kMaxQ, whose
  // actor otherwise climbs the critics where no logged action went.
  double conservative_weight = 0.0;
  int sampled_actions = 5;

  nlohmann::json to_json() const;
  static IqlConfig from_json(const nlohmann::json& j);  // throws naming a bad key
};

struct UpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, q_mean = 0, entropy = 0;
  double cql_gap = 0, cql_weight = 0;  // CQL only: log-sum-exp minus data Q, and beta
  double value_loss = 0;               // IQL only: the expectile loss of V
};

// Maps actions [N, K, A] to the increments the vehicle would apply from each row's held
// actuators, after its limits.
using AppliedActions = std::function<torch::Tensor(const torch::Tensor&)>;

class SacAgent {
 public:
  // At most one of cql and iql enabled.
  SacAgent(const SacConfig& config, std::uint64_t seed, const CqlConfig& cql = {},
           const IqlConfig& iql = {});
  SacAgent(const SacAgent&) = delete;
  SacAgent& operator=(const SacAgent&) = delete;

  // One gradient step on each of critics, actor and temperature, then the target update.
  // All sampling noise comes from `rng`, so a run is reproducible and resumable. With several
  // heads (CqlConfig::heads), `head_batches` holds one batch of each head's own rows, from which
  // that head learns; the critics learn from `batch`.
  UpdateStats update(const Batch& batch, sim::Rng& rng,
                     const std::vector<Batch>& head_batches = {});
  long updates() const { return updates_; }

  // Actions for a batch of observations [N, 30]: sampled (exploration) or greedy.
  torch::Tensor explore(const torch::Tensor& obs, sim::Rng& rng);
  torch::Tensor greedy(const torch::Tensor& obs);

  Actor& actor() { return actors_[0]; }
  EnsembleMlp& critics() { return critics_.online; }
  EnsembleMlp& value() { return value_; }  // IQL's V(s); null for SAC and CQL
  // What evaluation flies and training ships: the averaged actor (SacConfig::policy_average)
  // or the actor itself.
  Actor& policy(int head = 0) {
    const auto k = static_cast<std::size_t>(head);
    return config_.policy_average > 0 ? averaged_.at(k) : actors_.at(k);
  }
  int heads() const { return static_cast<int>(actors_.size()); }
  // The switching policy's greedy actions [N, A]: each head's (policy(k)) mean, the one of
  // highest min over the online critics taken for each row. With `flying` (the head each row
  // flies, -1 or absent: none yet; updated), a row keeps its head unless another is worth more
  // than `margin`, as `select` flies the saved policy. With `applied` (proposals [N, K, A] to
  // the increments the vehicle would apply after its limits), the critics value those, as
  // `select` does; the head's own action is returned either way.
  torch::Tensor switch_greedy(const torch::Tensor& obs, std::vector<std::int64_t>* flying = nullptr,
                              double margin = 0, const AppliedActions& applied = {});
  const SacConfig& config() const { return config_; }
  double alpha() const { return log_alpha_.exp().item<double>(); }

  // Networks, optimizers and temperature into / from a folder (files written atomically).
  void save(const std::string& dir) const;
  void load(const std::string& dir);

 private:
  void critic_step(const Batch& b, const torch::Tensor& noise_next, double alpha, sim::Rng& rng,
                   UpdateStats& stats);
  // Of K proposals [B, K, A] at `obs`, the min over `critics` of each one's value [B, K].
  torch::Tensor proposal_values(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                                const torch::Tensor& proposals);
  // Of K proposals [B, K, A] at `obs`, the one of highest min over `critics`: its value [B, 1]
  // and index [B].
  std::pair<torch::Tensor, torch::Tensor> best_proposal(EnsembleMlpImpl& critics,
                                                        const torch::Tensor& obs,
                                                        const torch::Tensor& proposals);
  // Each head's greedy action [B, K, A]: of the averaged heads (policy(k)) or the trained ones.
  torch::Tensor heads_greedy(const torch::Tensor& obs, bool averaged);
  // Each head's draw at `obs` from `noise` [B, A], and of these the one `critics` value most:
  // its value [B, 1], head [B] and log pi [B, 1].
  struct HeadChoice {
    torch::Tensor value, head, log_prob;
  };
  HeadChoice draw_best_head(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                            const torch::Tensor& noise);
  // The logged actions [B, 1, A] followed by k uniform, k pi(s) and k pi(s') actions at each
  // state [B, 1 + 3k, A], and the sampled ones' log densities [B, 3k].
  // With several heads, `head_now` and `head_next` [B] say which head is the policy at s, s'.
  std::pair<torch::Tensor, torch::Tensor> with_sampled_actions(const Batch& b, long k,
                                                               sim::Rng& rng,
                                                               const torch::Tensor& head_now = {},
                                                               const torch::Tensor& head_next = {});
  // k draws [B k, A] from the policy at each row: the one actor, or each row's head.
  ActorSample policy_draws(const torch::Tensor& obs, const torch::Tensor& noise,
                           const torch::Tensor& head);
  // One step of the online critics towards `target` [B, 1] on the logged actions, with the CQL
  // term when `actions` [B, M, A] holds sampled ones after them (log_density: theirs).
  void fit_critics(const Batch& b, const torch::Tensor& actions, const torch::Tensor& target,
                   const torch::Tensor& log_density, UpdateStats& stats);
  double actor_step(const Batch& b, const torch::Tensor& noise, double alpha, UpdateStats& stats,
                    std::size_t head = 0);
  double conservative_penalty(const torch::Tensor& q, const torch::Tensor& log_density,
                              torch::Tensor& grad_q, UpdateStats& stats);
  UpdateStats iql_update(const Batch& b, sim::Rng& rng);
  // The temperature's step from the actor's mean log pi at this update.
  void temperature_step(double mean_logp);
  void follow_online_networks();

  SacConfig config_;
  CqlConfig cql_;
  IqlConfig iql_;
  std::vector<Actor> actors_;  // one, or CqlConfig::heads
  Critics critics_;
  torch::Tensor log_alpha_;
  torch::Tensor log_cql_weight_;  // Lagrange variant
  long updates_ = 0;              // for bc_steps; saved with the networks
  // Parameters with their optimizer, boxed so that the optimizer's pointer stays valid.
  struct Optimized {
    FlatParameters params;
    FlatAdam adam;
    Optimized(std::vector<torch::Tensor> p, double lr) : params(std::move(p)), adam(params, lr) {}
  };
  std::vector<std::unique_ptr<Optimized>> actor_opts_;  // one per actor
  std::unique_ptr<Optimized> critic_opt_, alpha_opt_, cql_weight_opt_;
  EnsembleMlp value_{nullptr};  // IQL only: V(s), one member
  std::unique_ptr<Optimized> value_opt_;
  FlatParameters target_params_;  // the target critics, for the Polyak update
  std::vector<Actor> averaged_;   // policy_average > 0 only, one per actor
  std::vector<FlatParameters> averaged_params_;
};

torch::Tensor normal_noise(long rows, long cols, sim::Rng& rng);

// The actor alone, as policies ship: actor.pt (LibTorch archive) and actor.json (layout,
// network size, provenance). save_actor writes both atomically; load_actor refuses a layout
// other than this build's.
void save_actor(Actor& actor, const SacConfig& config, const nlohmann::json& provenance,
                const std::string& dir);
Actor load_actor(const std::string& dir);
// The critics beside a shipped actor (critics.pt; actor.json says how many), for controllers that
// choose among the actor's proposals by their value (critic_choice.hpp). load_critics throws naming
// the file.
void save_critics(EnsembleMlp& critics, const std::string& dir);
EnsembleMlp load_critics(const std::string& dir);
// A switching policy of several heads (CqlConfig::heads) as `select` flies it: head-K/ policy
// folders, the critics that choose (critics.pt), actor.json without an actor of its own (its
// "heads" says how many; load_actor refuses it) and select.json naming the heads as members and
// the margin a head must be worth to take over.
void save_switching_policy(const std::vector<Actor*>& heads, EnsembleMlp& critics,
                           const SacConfig& config, const nlohmann::json& provenance, double margin,
                           const std::string& dir);
// The action repeat a shipped policy was trained with (1 when actor.json does not say).
int load_action_repeat(const std::string& dir);

}  // namespace auvnav::learning
