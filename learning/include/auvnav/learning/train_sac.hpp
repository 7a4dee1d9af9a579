// Online SAC training over a scenario family: several environments stepped together, a seeded
// generator for every draw, periodic evaluation on a fixed validation suite, a CSV of training
// curves, atomic checkpoints, and --resume that continues exactly where a run stopped.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <auvnav/learning/reward.hpp>
#include <auvnav/learning/sac.hpp>

namespace auvnav::learning {

// The first `episodes` training missions come from `suite` (stages follow one another).
struct CurriculumStage {
  std::string suite;
  long episodes = 0;
};

struct TrainSacConfig {
  std::string source;                       // the config file, for messages and provenance
  std::string suite;                        // training scenario family (suite file)
  std::string validation_suite;             // evaluation family (suite file)
  std::vector<CurriculumStage> curriculum;  // before `suite`
  int validation_episodes = 50;
  std::uint64_t seed = 1;
  long total_env_steps = 300000;
  int parallel_envs = 16;
  long start_steps = 10000;  // uniform random actions before the policy acts
  long warmup_hold = 20;     // steps each random warm-up action is held
  double updates_per_step = 1.0;
  long eval_every = 25000;
  long checkpoint_every = 25000;
  std::size_t replay_capacity = 1000000;
  int threads = 1;  // LibTorch intra-op threads
  SacConfig sac;
  RewardSettings reward;
};

// Sets LibTorch's intra-op threads and, when the BLAS is OpenBLAS, its pool too.
void set_compute_threads(int threads);

// The reward: section of a config file (a training config, or a file with only that section).
RewardSettings load_reward_config(const std::string& path);

// Reads a training config (docs/learning.md); throws std::runtime_error naming the key.
TrainSacConfig load_train_sac_config(const std::string& path);

struct TrainResult {
  long env_steps = 0, updates = 0, episodes = 0;
  double wall_seconds = 0;
  double validation_success = 0, validation_collision = 0;
  bool interrupted = false;
};

// Trains into `out_dir` (checkpoints/, train.csv, eval.csv, policy/). With resume, continues from
// the newest complete checkpoint there. `command_line` goes into the policy's provenance.
TrainResult train_sac(const TrainSacConfig& config, const std::string& out_dir, bool resume,
                      const std::string& command_line);

struct EvalResult {
  int episodes = 0, successes = 0, collisions = 0, timeouts = 0;
  double mean_path_length = 0, mean_min_clearance = 0, mean_return = 0;
};

// Flies the greedy policy over missions [0, episodes) of a suite file, all environments stepped
// together (one batched forward a step).
// `action_repeat` as the policy was trained with (actor.json).
EvalResult evaluate_policy(Actor& actor, const std::string& suite, int episodes,
                           const RewardSettings& reward, int action_repeat = 1);
// The same for any batched greedy decision, observations [N, 30] to actions [N, 3], given what
// each episode's vehicle would apply of candidate actions [N, K, 3] (a switch values those).
using GreedyDecision = std::function<torch::Tensor(const torch::Tensor&, const AppliedActions&)>;
EvalResult evaluate_decision(const GreedyDecision& decide, const std::string& suite, int episodes,
                             const RewardSettings& reward, int action_repeat = 1);

}  // namespace auvnav::learning
