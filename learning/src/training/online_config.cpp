#include <auvnav/learning/training/online.hpp>
#include <auvnav/missions/scenario.hpp>

#include "config_reading.hpp"

namespace auvnav::learning {

using namespace detail;
namespace fs = std::filesystem;

TrainSacConfig load_train_sac_config(const std::string& path, const ConfigOverrides& overrides) {
  const YAML::Node root = load_config_file(path, overrides);
  TrainSacConfig c;
  c.source = path;
  check_keys(root,
             {"suite", "validation", "seed", "total_env_steps", "parallel_envs", "start_steps",
              "warmup_hold", "updates_per_step", "eval_every", "checkpoint_every",
              "replay_capacity", "threads", "sac", "reward", "curriculum", "observation"},
             path, "");
  const fs::path base = fs::path(path).parent_path();
  std::string suite;
  read(root, "suite", suite, path);
  if (suite.empty())
    throw std::runtime_error(path + ": suite: missing (the training scenario family)");
  c.suite = (base / suite).string();
  read_validation(root, path, c.validation_suite, c.validation_episodes);
  if (c.validation_suite.empty()) c.validation_suite = c.suite;
  if (const YAML::Node cur = root["curriculum"]; cur.IsDefined()) {
    if (!cur.IsSequence())
      throw std::runtime_error(path + ": curriculum: expected a list of {suite, episodes}");
    for (std::size_t i = 0; i < cur.size(); ++i) {
      const std::string where = "curriculum[" + std::to_string(i) + "]";
      check_keys(cur[i], {"suite", "episodes"}, path, where);
      CurriculumStage stage;
      std::string file;
      read(cur[i], "suite", file, path);
      read(cur[i], "episodes", stage.episodes, path);
      if (file.empty() || stage.episodes < 1)
        throw std::runtime_error(path + ": " + where + ": needs a suite and episodes >= 1");
      stage.suite = (base / file).string();
      missions::load_suite(stage.suite);
      c.curriculum.push_back(stage);
    }
  }
  read(root, "seed", c.seed, path);
  // Ranges that keep a run finite: updates_per_step 1e9 trained for ever before its first step.
  read_in(root, "total_env_steps", c.total_env_steps, path, 1, 1e12);
  read_in(root, "parallel_envs", c.parallel_envs, path, 1, 4096);
  read_in(root, "start_steps", c.start_steps, path, 0, 1e12);
  read_in(root, "warmup_hold", c.warmup_hold, path, 1, 1e6);
  read_in(root, "updates_per_step", c.updates_per_step, path, 0, 1000);
  read_in(root, "eval_every", c.eval_every, path, 1, 1e12);
  read_in(root, "checkpoint_every", c.checkpoint_every, path, 1, 1e12);
  read_in(root, "replay_capacity", c.replay_capacity, path, 1, 1e9);
  read_in(root, "threads", c.threads, path, 1, 256);
  if (root["sac"].IsDefined())
    c.sac = read_section_settings(root, "sac", path, SacConfig::from_json);
  if (const YAML::Node o = root["observation"]; o.IsDefined()) {
    std::string name;
    read(root, "observation", name, path);
    try {
      c.sac.observation = &observation_layout(name, place(path, o) + ": observation");
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(e.what());
    }
  }
  if (const YAML::Node r = root["reward"]; r.IsDefined()) c.reward = read_reward(r, path);
  // A buffer smaller than a batch, or a run that ends within its random start, trains nothing
  // and would still write a policy.
  if (c.replay_capacity < static_cast<std::size_t>(c.sac.batch))
    throw std::runtime_error(path + ": replay_capacity " + std::to_string(c.replay_capacity) +
                             ": expected at least sac.batch (" + std::to_string(c.sac.batch) + ")");
  if (c.start_steps >= c.total_env_steps)
    throw std::runtime_error(path + ": start_steps " + std::to_string(c.start_steps) +
                             ": expected fewer than total_env_steps (" +
                             std::to_string(c.total_env_steps) + "), or nothing is trained");
  missions::load_suite(c.suite);  // fail now, not an hour in
  missions::load_suite(c.validation_suite);
  return c;
}

}  // namespace auvnav::learning
