// Offline training from a dataset (data/dataset.hpp; `auvnav train-offline --algorithm
// cql|iql|bc`, or train-cql, train-iql, train-bc): no environment in the loop except for the
// periodic evaluation in the simulator, which never feeds the learner. Checkpoints and --resume
// as for SAC: the same result as an uninterrupted run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <auvnav/learning/agents/algorithm.hpp>
#include <auvnav/learning/policies/selector_controller.hpp>
#include <auvnav/learning/training/training.hpp>

namespace auvnav::learning {

// An offline training run: what trains (the algorithm, its networks and settings), how the
// dataset is read, how long and how often it evaluates and checkpoints, and the validation
// suite it evaluates on.
struct TrainOfflineConfig {
  std::string source;     // the config file ("" for the defaults)
  std::string algorithm;  // "cql", "iql" or "bc" (the config's `algorithm:` or the command's)
  std::string validation_suite;  // evaluation only
  int validation_episodes = 50;
  std::uint64_t seed = 1;
  long total_updates = 100000;
  long eval_every = 10000;
  long checkpoint_every = 10000;
  int threads = 1;
  SacConfig sac;             // action_repeat > 1 groups the dataset's steps into decisions
  OfflineSettings settings;  // the cql: and iql: sections
  DatasetHandling dataset;   // the dataset: section
  LearningRateSchedule lr_schedule;
  // The sources (the dataset's controller names) whose logged actions the actor may clone, in
  // every cloning term (CQL's warm start and bc_weight, IQL's weighted regression and max-Q
  // cloning term, BC); the critics and value still learn from every row. Empty: all sources.
  std::vector<std::string> clone_sources;
  // The sources of each actor head (ActorHeads; CQL only), two or more heads, each source in at
  // most one; rows of sources in none train only the critics. Empty: the one actor of the paper.
  std::vector<std::vector<std::string>> heads;
  // With heads: how much more another head must be worth to take over from the one flying, in
  // training's evaluation and as the saved folder flies (its select.json).
  double switch_margin = kDefaultSwitchMargin;
};

// Reads an offline training config (docs/learning.md), its base: chain and the overrides;
// `algorithm` (from the command line; empty: the config's, else cql) names what trains. An
// empty path gives the defaults (Table 2, CQL's beta 5) and the validation suite installed with
// auvnav. The validation suite is read here, so that a bad one fails before anything trains.
// @throws std::runtime_error naming the file, line and key: an unknown key, a value of the wrong
// type or out of range, another algorithm than the command's, a section of an algorithm that
// does not train, heads for an algorithm other than cql, a validation suite that cannot be read
// (missions::MissionError); with an empty path, any --set.
TrainOfflineConfig load_train_offline_config(const std::string& path,
                                             const std::string& algorithm = "",
                                             const ConfigOverrides& overrides = {});

// Trains into out_dir (checkpoints/, train.csv, eval.csv, policy/) from the dataset file, to
// total_updates or Ctrl-C; `start` says whether a checkpoint there is resumed. `command_line`
// goes into the policy's provenance.
// @throws std::runtime_error naming the file and key when the dataset cannot be read or cannot
// train this config (fewer transitions than a batch, a source it does not hold), or a
// checkpoint was trained otherwise (other dataset, rewards, heads, algorithm or network sizes).
TrainResult train_offline(const TrainOfflineConfig& config, const std::string& dataset,
                          const std::string& out_dir, Start start, const std::string& command_line);

}  // namespace auvnav::learning
