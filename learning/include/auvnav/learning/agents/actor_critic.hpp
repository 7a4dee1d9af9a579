// The actor-critic core every algorithm (agents/sac.hpp, cql.hpp, iql.hpp,
// behaviour_cloning.hpp) trains: the actor heads, the critic ensemble and its target, SAC's
// temperature, the averaged policy, each with its optimizer, and the steps they share. An
// algorithm is an update rule over this model; the model holds no algorithm's switches.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/agents/actor_heads.hpp>
#include <auvnav/learning/agents/settings.hpp>
#include <auvnav/learning/data/replay.hpp>
#include <auvnav/learning/nn/networks.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::learning {

class FlatParameters;  // nn/flat_adam.hpp, private
struct FlatOptimizer;
class GradientSink;
class BatchShards;  // nn/batch_shards.hpp, private

// What one update reports (the trainer's train.csv columns).
struct UpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, q_mean = 0, entropy = 0;
  double cql_gap = 0, cql_weight = 0;  // CQL only: log-sum-exp minus data Q, and beta
  double value_loss = 0;               // IQL only: the expectile loss of V
};

// What the actor's loss asks of the logged action, besides alpha log pi.
struct ActorObjective {
  enum class Kind {
    kCloneData,  // - log pi(a_data): cloning (CQL's warm start)
    kMaximizeQ,  // - min Q(s, pi(s)) - bc_weight mean|Q| log pi(a_data)
  };
  Kind kind = Kind::kMaximizeQ;
  double bc_weight = 0;  // kMaximizeQ only; 0 = SAC's actor
};

// What the critics learn from at some rows of the update's batch (one batch shard): the actions
// [R, M, A], the logged action first, and the Bellman target of the logged one [R, 1].
struct CriticTargets {
  torch::Tensor actions, target;
  torch::Tensor log_density;  // CQL: the sampled actions' proposal log densities [R, M - 1]
};
// The targets at `rows`, the batch's rows from `first` on: the update's draws for those rows are
// the ones from `first` on.
using CriticTargetsAt = std::function<CriticTargets(const Batch& rows, long first)>;

// A CQL-style penalty on the critics, computed a batch shard at a time: a value per row, one
// weight for the whole batch, then each shard's gradient.
class CriticPenalty {
 public:
  virtual ~CriticPenalty() = default;
  // The penalty's value at each row of a shard for each critic [E, R], from Q [E, R, M] at the
  // shard's targets' actions; `kept` receives what add_gradient needs of the shard.
  virtual torch::Tensor row_values(const torch::Tensor& q, const CriticTargets& in,
                                   torch::Tensor& kept) = 0;
  // The weight, when it does not depend on the batch (the shards then need no pause for it).
  virtual std::optional<double> fixed_weight() const = 0;
  // Once per update, from every row's value [E, B]: sets `weight` (and takes its own step when it
  // learns it), the penalty's stats, and returns the penalty's value.
  virtual double weigh(const torch::Tensor& values, double& weight, UpdateStats& stats) = 0;
  // Adds the gradient of weight * (the mean of the values over the B rows of the batch) to a
  // shard's grad_q [E, R, M].
  virtual void add_gradient(const torch::Tensor& kept, double weight, long batch_rows,
                            torch::Tensor& grad_q) const = 0;
};

class ActorCritic {
 public:
  // The networks of `config`, initialized from torch's generator seeded with `seed`: the first
  // actor head, the critics, then the other heads (so a one-head model starts as before).
  // @throws std::invalid_argument when heads < 1.
  ActorCritic(const SacConfig& config, std::uint64_t seed, int heads = 1);
  ~ActorCritic();
  ActorCritic(const ActorCritic&) = delete;
  ActorCritic& operator=(const ActorCritic&) = delete;

  const SacConfig& config() const { return config_; }
  ActorHeads& actors() { return actors_; }
  int heads() const { return actors_.size(); }
  // What evaluation flies and training ships: the averaged head (SacConfig::policy_average)
  // or the trained head itself.
  Actor& policy(int head = 0);
  EnsembleMlp& critics() { return critics_.online; }
  EnsembleMlp& target_critics() { return critics_.target; }
  double alpha() const;

  // The switching policy's greedy actions [N, A] (ActorHeads::switch_greedy) over the online
  // critics and the shipped heads; the one head's greedy action when there is one.
  torch::Tensor switch_greedy(const torch::Tensor& obs, std::vector<std::int64_t>* flying = nullptr,
                              double margin = 0, const AppliedActions& applied = {});
  // The first head's actions for a batch of observations [N, 30]: a draw (exploration) or its
  // mean (greedy).
  torch::Tensor explore(const torch::Tensor& obs, sim::Rng& rng);
  torch::Tensor greedy(const torch::Tensor& obs);

  // Min over `critics` of Q at each state's proposals [B, K, A]: [B, K].
  torch::Tensor proposal_values(EnsembleMlpImpl& critics, const torch::Tensor& obs,
                                const torch::Tensor& proposals);
  // One step of the online critics towards each shard's target on its logged action, the first
  // of its actions; with a penalty, over all of them (critic_loss and the penalty's stats set).
  void fit_critics(const Batch& b, const CriticTargetsAt& targets, CriticPenalty* penalty,
                   UpdateStats& stats);
  // The same towards `target` [B, 1] on the logged actions, both given for the whole batch.
  void fit_critics(const Batch& b, const torch::Tensor& target, UpdateStats& stats);
  // One step of head `head` on alpha log pi and the objective, through the online critics;
  // returns the batch's mean log pi (for the temperature), sets actor_loss and q_mean.
  double actor_step(const Batch& b, const torch::Tensor& noise, double alpha,
                    const ActorObjective& objective, UpdateStats& stats, int head = 0);
  // One step of the first head on -sum_rows w log pi(a_data) (weighted cloning), `grad` [B, 1]
  // being d loss / d log pi(a_data) of each row; returns the rows' log pi(a_data) [B, 1].
  torch::Tensor cloning_step(const Batch& b, const torch::Tensor& grad);
  // The temperature's step from the actor's mean log pi at this update.
  void temperature_step(double mean_logp);
  // The target critics, and the averaged policy if there is one, a step towards the online ones.
  void follow_online_networks();
  // A learning-rate schedule's step: the actor heads' and the critics' optimizers take these
  // rates from the next update on (the temperature's keeps alpha_lr).
  void set_learning_rates(double actor_lr, double critic_lr);

  // The threads that run the update's batch shards (SacConfig::batch_shards), up to one a shard.
  void set_update_threads(int threads);

  // Networks, optimizers and temperature into / from a checkpoint folder (files written
  // atomically). @throws std::runtime_error naming the file when a size or head count differs.
  void save(const std::string& dir) const;
  void load(const std::string& dir);

 private:
  using ShardSinks = std::vector<std::unique_ptr<GradientSink>>;
  void step_with_shard_gradients(FlatOptimizer& opt, const ShardSinks& sinks);

  SacConfig config_;
  ActorHeads actors_;
  Critics critics_;
  torch::Tensor log_alpha_;
  std::vector<std::unique_ptr<FlatOptimizer>> actor_opts_;  // one per head
  std::unique_ptr<FlatOptimizer> critic_opt_, alpha_opt_;
  std::unique_ptr<FlatParameters> target_;  // the target critics, for Polyak
  ActorHeads averaged_;                     // policy_average > 0 only
  std::vector<std::unique_ptr<FlatParameters>> averaged_params_;
  std::unique_ptr<BatchShards> shards_;
  // Shards 1.. add their gradients here (shard 0 into the parameters' grads): the critics', and
  // each head's [head][shard - 1].
  ShardSinks critic_sinks_;
  std::vector<ShardSinks> actor_sinks_;
};

// Standard normal draws [rows, cols] from `rng` (every draw of training is the run's Rng's).
torch::Tensor normal_noise(long rows, long cols, sim::Rng& rng);

// One network's parameters in one flat buffer with an Adam over it, for an algorithm's own
// networks beside the model's (CQL's Lagrange weight, IQL's value).
class OptimizedParameters {
 public:
  OptimizedParameters(std::vector<torch::Tensor> params, double lr);
  ~OptimizedParameters();
  void zero_grad();
  void step();
  void set_learning_rate(double lr);
  // Again after torch::load replaced the parameters' storage.
  void rebind();
  void save_optimizer(const std::string& path) const;
  void load_optimizer(const std::string& path);

 private:
  std::unique_ptr<FlatOptimizer> impl_;
};

// torch::save of a module or tensor into a file, atomically.
void save_tensor_file(const torch::Tensor& t, const std::string& path);
// torch::load into a built module, refusing a file of other sizes (`sizes` names the settings
// that decide them, for the message). @throws std::runtime_error naming the file.
void load_module_file(torch::nn::Module& module, const std::string& path, const std::string& sizes);
void save_module_file(const torch::nn::Module& module, const std::string& path);

}  // namespace auvnav::learning
