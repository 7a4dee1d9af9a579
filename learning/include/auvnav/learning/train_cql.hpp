// Offline CQL training from a dataset (learning/dataset.hpp): no environment in the loop except
// for periodic evaluation in the simulator, which never feeds the learner. Checkpoints and
// --resume as for SAC: the same result as an uninterrupted run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <auvnav/learning/sac.hpp>
#include <auvnav/learning/selector_controller.hpp>
#include <auvnav/learning/train_sac.hpp>

namespace auvnav::learning {

struct TrainCqlConfig {
  std::string source;            // the config file ("" for the defaults)
  std::string validation_suite;  // evaluation only
  int validation_episodes = 50;
  std::uint64_t seed = 1;
  long total_updates = 100000;
  long eval_every = 10000;
  long checkpoint_every = 10000;
  int threads = 1;
  SacConfig sac;  // action_repeat > 1 groups the dataset's steps into decisions
  CqlConfig cql;  // enabled, unless iql is
  // An `iql:` section trains IQL instead; `cql:` may then hold only the dataset's handling
  // (reward_scale, collision_penalty).
  IqlConfig iql;
  // The sources (the dataset's controller names) whose logged actions the actor may clone, in
  // every cloning term (CQL's warm start and bc_weight, IQL's weighted regression and max-Q
  // cloning term); the critics and value still learn from every row. Empty: all sources.
  std::vector<std::string> clone_sources;
  // The sources of each actor head (CqlConfig::heads), two or more heads, each source in at most
  // one; rows of sources in none train only the critics. Empty: the one actor of the paper.
  std::vector<std::vector<std::string>> heads;
  // With heads: how much more another head must be worth to take over from the one flying, in
  // training's evaluation and as the saved folder flies (its select.json).
  double switch_margin = kDefaultSwitchMargin;
};

// Reads a CQL config (docs/learning.md); an empty path gives the defaults (Table 2, beta 5).
TrainCqlConfig load_train_cql_config(const std::string& path);

// Trains into out_dir (checkpoints/, train.csv, eval.csv, policy/).
TrainResult train_cql(const TrainCqlConfig& config, const std::string& dataset,
                      const std::string& out_dir, bool resume, const std::string& command_line);

}  // namespace auvnav::learning
