// Online SAC training over a scenario family (`auvnav train-sac`): several environments stepped
// together, a seeded generator for every draw, periodic evaluation on a fixed validation
// suite, train.csv and eval.csv, atomic checkpoints, and --resume that continues exactly where a
// run stopped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <auvnav/learning/agents/settings.hpp>
#include <auvnav/learning/mdp/reward.hpp>
#include <auvnav/learning/training/training.hpp>

namespace auvnav::learning {

// The first `episodes` training missions come from `suite` (stages follow one another).
struct CurriculumStage {
  std::string suite;
  long episodes = 0;
};

// An online SAC run: the families it trains and evaluates on, its length and pace, the replay
// buffer, SAC's networks and settings, and the reward.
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

// Reads a training config (docs/learning.md), its base: chain and the overrides. Suite paths are
// relative to the config's folder; the validation suite defaults to the training suite. Every
// suite is read here, so that a bad one fails before anything trains.
// @throws std::runtime_error naming the file, line and key: no suite, an unknown key, a value of
// the wrong type, a count below 1 (updates_per_step below 0), a suite that cannot be read
// (missions::MissionError).
TrainSacConfig load_train_sac_config(const std::string& path,
                                     const ConfigOverrides& overrides = {});

// Trains into `out_dir` (checkpoints/, train.csv, eval.csv, policy/), to total_env_steps or
// Ctrl-C; `start` says whether a checkpoint there is resumed. `command_line` goes into the
// policy's provenance. @throws std::runtime_error naming the file or key when a suite cannot be
// read, or a checkpoint cannot continue this config: other network sizes or head count, another
// replay capacity or parallel_envs. Other settings (seed, suite, reward, batch) are not compared.
TrainResult train_sac(const TrainSacConfig& config, const std::string& out_dir, Start start,
                      const std::string& command_line);

}  // namespace auvnav::learning
