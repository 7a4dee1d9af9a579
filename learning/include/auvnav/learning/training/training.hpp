// What every training command shares: the result it reports, the command line's overrides of a
// config, the learning-rate schedule, the compute threads.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <auvnav/learning/mdp/reward.hpp>

namespace auvnav::learning {

class ActorCritic;  // agents/actor_critic.hpp

// How a training run begins: afresh (an earlier run's logs in the folder are removed), or from
// the newest complete checkpoint in the folder (afresh when there is none).
enum class Start { kAfresh, kFromCheckpoint };

// What a training run reports: its progress (env_steps, updates and episodes; the offline
// trainer counts updates only), its wall time over every resumption, the last evaluation's
// success and collision rates, and whether Ctrl-C stopped it (it resumes from there).
struct TrainResult {
  long env_steps = 0, updates = 0, episodes = 0;
  double wall_seconds = 0;
  double validation_success = 0, validation_collision = 0;
  bool interrupted = false;
};

// The command line's changes to a config file, applied after its `base:` chain: `--seed N`
// and `--set key.path=value` (value in YAML, e.g. sac.actor_lr=3e-4 or heads=[[a],[b]]).
struct ConfigOverrides {
  std::optional<std::uint64_t> seed;
  std::vector<std::string> sets;
};

// The actor's and critics' learning rates over a run (the temperature's stays). kSteps: the
// rates from `at[i]` (updates) on are actor_lr[i] and critic_lr[i]; kCosine: from the config's
// rates down to final_factor times them at the run's end, along half a cosine.
struct LearningRateSchedule {
  enum class Kind { kConstant, kSteps, kCosine };
  Kind kind = Kind::kConstant;
  std::vector<long> at;
  std::vector<double> actor_lr, critic_lr;
  double final_factor = 0.1;
  // The (actor, critic) rates at update `n` of `total`, from the config's `actor_lr` and
  // `critic_lr`: kSteps the rates of the last `at` <= n (the config's before the first), kCosine
  // the config's scaled by the cosine at n / total (past the end, final_factor).
  std::pair<double, double> rates(long n, long total, double actor_lr, double critic_lr) const;
};

// Keeps freed memory in the process for reuse (glibc's mmap and trim thresholds raised): LibTorch
// allocates and frees the same few hundred kilobyte tensors thousands of times a second, and
// glibc by default returns such blocks to the kernel, so every update pays fresh page faults
// (in a VM, two thirds of a SAC update: 17 ms -> 6 ms, docs/learning.md). Call once, early, in
// a process that trains or benchmarks; memory is still freed at exit.
void keep_freed_memory_for_reuse();

// Sets LibTorch's intra-op threads and, when the BLAS is OpenBLAS, its pool too; threads >= 1
// (LibTorch refuses fewer with c10::Error).
void set_compute_threads(int threads);
// A training's `threads` for a model: with one batch shard (SacConfig::batch_shards), LibTorch's
// own threads; with several, up to one thread a shard, each LibTorch operation single-threaded
// on its shard's thread (LibTorch's and OpenBLAS's pools would only wait on each other).
void use_threads(ActorCritic& model, int threads);

// The reward: section of a config file (a training config, or a file with only that section),
// its base: chain merged. @throws std::runtime_error naming the file, line and key: a file that
// cannot be read or parsed, no reward: section, an unknown key or a value of the wrong type.
RewardSettings load_reward_config(const std::string& path);

}  // namespace auvnav::learning
