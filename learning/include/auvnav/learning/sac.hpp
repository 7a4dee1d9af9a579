// Soft Actor-Critic (Haarnoja et al. 2018) with twin critics, target networks and automatic
// entropy tuning; the paper's Table 2 as defaults. CQL (Learning II) builds on the same pieces.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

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

  nlohmann::json to_json() const;
  static SacConfig from_json(const nlohmann::json& j);  // throws naming a bad key
};

struct UpdateStats {
  double critic_loss = 0, actor_loss = 0, alpha = 0, q_mean = 0, entropy = 0;
};

class SacAgent {
 public:
  explicit SacAgent(const SacConfig& config, std::uint64_t seed);

  // One gradient step on each of critics, actor and temperature, then the target update.
  // All sampling noise comes from `rng`, so a run is reproducible and resumable.
  UpdateStats update(const Batch& batch, sim::Rng& rng);

  // Actions for a batch of observations [N, 30]: sampled (exploration) or greedy.
  torch::Tensor explore(const torch::Tensor& obs, sim::Rng& rng);
  torch::Tensor greedy(const torch::Tensor& obs);

  Actor& actor() { return actor_; }
  const SacConfig& config() const { return config_; }
  double alpha() const { return log_alpha_.exp().item<double>(); }

  // Networks, optimizers and temperature into / from a folder (files written atomically).
  void save(const std::string& dir) const;
  void load(const std::string& dir);

 private:
  SacConfig config_;
  Actor actor_;
  Critics critics_;
  torch::Tensor log_alpha_;
  std::unique_ptr<torch::optim::Adam> actor_opt_, critic_opt_, alpha_opt_;
};

torch::Tensor normal_noise(long rows, long cols, sim::Rng& rng);

// The actor alone, as policies ship: actor.pt (LibTorch archive) and actor.json (layout,
// network size, provenance). save_actor writes both atomically; load_actor refuses a layout
// other than this build's.
void save_actor(Actor& actor, const SacConfig& config, const nlohmann::json& provenance,
                const std::string& dir);
Actor load_actor(const std::string& dir);

}  // namespace auvnav::learning
