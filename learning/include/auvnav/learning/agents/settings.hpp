// The settings of the actor-critic algorithms (agents/): the networks and SAC's (the paper's
// Table 2 as defaults), CQL's and IQL's. Each reads from and writes to JSON (the training
// config's sections and the provenance of a policy folder); from_json throws naming the key.
#pragma once

#include <optional>

#include <nlohmann/json.hpp>

#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {

// The networks, the optimizers and SAC's temperature, shared by every algorithm.
struct SacConfig {
  // What the networks read: the training config's `observation:` layout (not a network key).
  const ObservationLayout* observation = &kPaperLayout;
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
  // The critics' passes in bfloat16; refused on a CPU without bfloat16 matrix instructions.
  // The actor and every stored weight stay float32.
  bool bfloat16 = false;
  // Not in the paper: the policy that is evaluated and shipped is an exponential moving average
  // of the actor's weights, each update moving it this fraction of the way (0 = the actor
  // itself). Offline, the actor keeps changing as much at the end as in the middle; the average
  // over the last ~1/rate updates changes less between evaluations.
  double policy_average = 0.0;
  // The update's passes run over this many contiguous shards of the batch's rows, each with its
  // own gradients, summed in shard order: the shards run in parallel on the training's threads
  // (up to one thread a shard), and one thread gives the same bits as several. 1 = the batch
  // in one pass (every shipped model); 2 lets both cores of a two-core machine share an update.
  int batch_shards = 1;

  nlohmann::json to_json() const;
  // @throws std::runtime_error naming the key ("sac.KEY: ...") on an unknown key or a bad value.
  static SacConfig from_json(const nlohmann::json& j);
};

// CQL(H) (Kumar et al. 2020, the paper's eq. 22): the critics also minimize
// weight * (log sum_a exp Q(s, a) - Q(s, a_data)), the log-sum-exp estimated by importance
// sampling over uniform actions and actions of the current policy at s and at s'.
struct CqlConfig {
  double weight = 5.0;          // beta (the paper's Table 2)
  int sampled_actions = 10;     // of each kind: uniform, pi(s), pi(s')
  bool lagrange = false;        // learn the weight so that the gap stays near target_gap
  double target_gap = 10.0;     // Lagrange form only
  bool backup_entropy = false;  // subtract alpha log pi in the Bellman target (SAC's backup)
  long bc_steps = 0;  // the actor's first updates clone the data: alpha log pi - log pi(a_data)
  // Not CQL: after the warm start, the actor keeps cloning the data with this weight relative to
  // the size of Q (TD3+BC's normalization, Fujimoto & Gu 2021): actor loss
  // alpha log pi - Q - bc_weight mean|Q| log pi(a_data). 0 = the paper's CQL.
  double bc_weight = 0.0;

  nlohmann::json to_json() const;
  // @throws std::runtime_error naming the key ("cql.KEY: ...").
  static CqlConfig from_json(const nlohmann::json& j);
};

// IQL (Kostrikov et al. 2022): no action outside the data is ever evaluated. A value V(s) is
// fitted to an upper expectile of the target critics' Q(s, a_data), the critics to
// r + gamma V(s'), and the actor by advantage-weighted regression (Peng et al. 2019): maximize
// exp(temperature (Q - V)) log pi(a_data | s), the weight capped.
struct IqlConfig {
  double expectile = 0.7;     // tau of the value's asymmetric loss (the IQL paper, MuJoCo)
  double temperature = 3.0;   // beta of the advantage weights (the IQL paper, MuJoCo)
  double max_weight = 100.0;  // the weights' cap (the authors' code)
  // How the actor is drawn from the critics. kWeightedCloning is the IQL paper's (above).
  // kMaxQ is the CQL / SAC actor on the IQL critics: alpha log pi - min Q(s, pi(s)) -
  // bc_weight mean|Q| log pi(a_data), with SAC's temperature tuning ("DDPG+BC" extraction, which
  // Park et al. 2024 found to extract more than weighted cloning from the same value).
  // temperature and max_weight then go unused.
  enum class Extraction { kWeightedCloning, kMaxQ };
  Extraction extraction = Extraction::kWeightedCloning;
  double bc_weight = 0.1;  // kMaxQ only

  nlohmann::json to_json() const;
  // @throws std::runtime_error naming the key ("iql.KEY: ...").
  static IqlConfig from_json(const nlohmann::json& j);
};

// How the offline trainer reads its dataset, whichever algorithm learns from it.
struct DatasetHandling {
  // Dataset rewards are multiplied by this when loaded (CORL's reward_scale). CQL's penalty
  // weight only means something relative to the rewards' size: beta 5 was tuned on D4RL's
  // rewards of a few units a step, ours are about 0.02 (docs/learning.md).
  double reward_scale = 1.0;
  // The reward's collision_penalty to train with, in place of the one the dataset was logged
  // with (with_collision_penalty); unset = the dataset's.
  std::optional<double> collision_penalty;

  nlohmann::json to_json() const;
  // @throws std::runtime_error naming the key ("dataset.KEY: ...").
  static DatasetHandling from_json(const nlohmann::json& j);
};

}  // namespace auvnav::learning
