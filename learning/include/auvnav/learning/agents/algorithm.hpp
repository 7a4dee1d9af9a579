// An actor-critic learning algorithm: an update rule over an ActorCritic model
// (agents/actor_critic.hpp). One class per algorithm: Sac (online, the paper's source policy),
// Cql (offline, the paper's method, with its Lagrange form), Iql and BehaviourCloning (offline
// baselines). The trainers (training/) drive any of them the same way.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/agents/actor_critic.hpp>

namespace auvnav::learning {

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  Algorithm(const Algorithm&) = delete;
  Algorithm& operator=(const Algorithm&) = delete;

  // The name the command line and a policy's provenance give it: "sac", "cql", "iql" or "bc".
  virtual std::string name() const = 0;
  // Its own settings (the config section of its name), for the policy's provenance.
  virtual nlohmann::json settings() const = 0;
  // One update from `batch`. With several actor heads, `head_batches` holds one batch of each
  // head's own rows, from which that head learns. Every draw comes from `rng`, so a run is
  // reproducible and resumable. @throws std::invalid_argument on a head batch count that differs
  // from the heads.
  virtual UpdateStats update(const Batch& batch, sim::Rng& rng,
                             const std::vector<Batch>& head_batches = {}) = 0;

  ActorCritic& model() { return model_; }
  // Updates made (restored on resume with set_updates: the trainer's state holds the count).
  long updates() const { return updates_; }
  void set_updates(long n) { updates_ = n; }

  // A learning-rate schedule's step: the model's actor and critic rates, and the algorithm's
  // own networks' (CQL's Lagrange weight, IQL's value), which learn at the critics' rate.
  void set_learning_rates(double actor_lr, double critic_lr) {
    model_.set_learning_rates(actor_lr, critic_lr);
    for (OptimizedParameters* own : at_critic_rate_)
      own->set_learning_rate(critic_lr);
  }

  // The model and the algorithm's own networks into / from a checkpoint folder.
  virtual void save(const std::string& dir) const { model_.save(dir); }
  virtual void load(const std::string& dir) { model_.load(dir); }

 protected:
  Algorithm(const SacConfig& config, std::uint64_t seed, int heads) : model_(config, seed, heads) {}
  // An optimizer of the algorithm's own that follows the critics' rate (set_learning_rates).
  OptimizedParameters& at_critic_rate(OptimizedParameters& own) {
    at_critic_rate_.push_back(&own);
    return own;
  }
  ActorCritic model_;
  long updates_ = 0;

 private:
  std::vector<OptimizedParameters*> at_critic_rate_;
};

// The offline algorithms by name ("cql", "iql", "bc"), with the settings each reads.
struct OfflineSettings {
  CqlConfig cql;
  IqlConfig iql;
};
// @throws std::invalid_argument naming the algorithm when it is unknown or takes no heads.
std::unique_ptr<Algorithm> make_offline_algorithm(const std::string& name, const SacConfig& config,
                                                  const OfflineSettings& settings,
                                                  std::uint64_t seed, int heads);
// The offline algorithms' names, in the order the command line lists them.
const std::vector<std::string>& offline_algorithm_names();

}  // namespace auvnav::learning
