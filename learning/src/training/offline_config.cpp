#include <algorithm>

#include <auvnav/learning/training/offline.hpp>
#include <auvnav/missions/scenario.hpp>
#include <auvnav/sim/data_files.hpp>

#include "config_reading.hpp"

namespace auvnav::learning {

using namespace detail;

namespace {

// clone_sources: [names] and heads: [[names], [names], ...].
void read_sources(const YAML::Node& root, const std::string& path, TrainOfflineConfig& c) {
  if (const YAML::Node names = root["clone_sources"]; names.IsDefined()) {
    const std::string where = place(path, names) + ": clone_sources: ";
    if (!names.IsSequence() || names.size() == 0)
      throw std::runtime_error(where + "expected a list of the dataset's source names");
    for (const auto& n : names) {
      if (!n.IsScalar() || n.Scalar().empty())
        throw std::runtime_error(where + "expected source names (e.g. [sac, pid_apf])");
      c.clone_sources.push_back(n.Scalar());
    }
  }
  const YAML::Node list = root["heads"];
  if (!list.IsDefined()) return;
  const std::string where = place(path, list) + ": heads: ";
  const std::string expected =
      "expected a list of two or more heads, each a list of the dataset's source names (e.g. "
      "[[pid_apf], [sac, \"sac:explore=true\"]])";
  if (!list.IsSequence() || list.size() < 2) throw std::runtime_error(where + expected);
  for (const auto& head : list) {
    if (!head.IsSequence() || head.size() == 0) throw std::runtime_error(where + expected);
    c.heads.emplace_back();
    for (const auto& n : head) {
      if (!n.IsScalar() || n.Scalar().empty()) throw std::runtime_error(where + expected);
      c.heads.back().push_back(n.Scalar());
    }
  }
  if (c.algorithm != "cql")
    throw std::runtime_error(where + "an actor of several heads is trained by cql, not " +
                             c.algorithm);
  if (!c.clone_sources.empty())
    throw std::runtime_error(path +
                             ": heads and clone_sources: each head clones its own "
                             "sources; give one of the two");
}

// lr_schedule: {kind: steps, at: [N, ...], actor_lr: [...], critic_lr: [...]} or
// {kind: cosine, final_factor: F}.
LearningRateSchedule read_schedule(const YAML::Node& n, const std::string& path) {
  check_keys(n, {"kind", "at", "actor_lr", "critic_lr", "final_factor"}, path, "lr_schedule");
  const std::string where = place(path, n) + ": lr_schedule: ";
  LearningRateSchedule s;
  std::string kind;
  read(n, "kind", kind, path);
  if (kind == "cosine") {
    s.kind = LearningRateSchedule::Kind::kCosine;
    read(n, "final_factor", s.final_factor, path);
    if (!(s.final_factor >= 0 && s.final_factor <= 1))
      throw std::runtime_error(where + "final_factor: expected a number in [0, 1]");
    return s;
  }
  if (kind != "steps") throw std::runtime_error(where + "kind: expected steps or cosine");
  s.kind = LearningRateSchedule::Kind::kSteps;
  read(n, "at", s.at, path), read(n, "actor_lr", s.actor_lr, path);
  read(n, "critic_lr", s.critic_lr, path);
  if (s.at.empty() || s.actor_lr.size() != s.at.size() || s.critic_lr.size() != s.at.size())
    throw std::runtime_error(where + "expected at, actor_lr and critic_lr, lists of one length");
  for (std::size_t i = 0; i < s.at.size(); ++i)
    if (s.at[i] < 1 || (i > 0 && s.at[i] <= s.at[i - 1]) || !(s.actor_lr[i] > 0) ||
        !(s.critic_lr[i] > 0))
      throw std::runtime_error(where + "expected increasing updates >= 1 and rates > 0");
  return s;
}

// The algorithm's sections: only the named algorithm's may be given.
void read_settings(const YAML::Node& root, const std::string& path, TrainOfflineConfig& c) {
  try {
    if (root["sac"].IsDefined())
      c.sac = read_section_settings(root, "sac", path, SacConfig::from_json);
    for (const char* section : {"cql", "iql"})
      if (root[section].IsDefined() && c.algorithm != section)
        throw std::runtime_error(std::string(section) + ": a section of " + section +
                                 ", which this run (" + c.algorithm + ") does not train");
    if (c.algorithm == "cql")
      c.settings.cql = read_section_settings(root, "cql", path, CqlConfig::from_json);
    if (c.algorithm == "iql")
      c.settings.iql =
          read_section_settings(root, "iql", path, IqlConfig::from_json, {"extraction"});
    if (root["dataset"].IsDefined())
      c.dataset = read_section_settings(root, "dataset", path, DatasetHandling::from_json);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    throw std::runtime_error(what.rfind(path, 0) == 0 ? what : path + ": " + what);
  }
}

// The algorithm: the command's if it names one, else the config's, else cql.
std::string choose_algorithm(const YAML::Node& root, const std::string& path,
                             const std::string& commanded) {
  std::string configured;
  read(root, "algorithm", configured, path);
  const std::string name = !commanded.empty() ? commanded : configured.empty() ? "cql" : configured;
  const auto& names = offline_algorithm_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw std::runtime_error(path + ": algorithm: '" + name + "', expected cql, iql or bc");
  if (!commanded.empty() && !configured.empty() && configured != commanded)
    throw std::runtime_error(path + ": algorithm: " + configured + ", but the command trains " +
                             commanded);
  return name;
}

}  // namespace

TrainOfflineConfig load_train_offline_config(const std::string& path, const std::string& algorithm,
                                             const ConfigOverrides& overrides) {
  TrainOfflineConfig c;
  c.validation_suite = sim::find_data_file("examples/suites/validation.yaml")
                           .value_or("examples/suites/validation.yaml")
                           .string();
  c.algorithm = algorithm.empty() ? "cql" : algorithm;
  if (path.empty()) {
    if (overrides.seed) c.seed = *overrides.seed;
    if (!overrides.sets.empty())
      throw std::runtime_error("--set needs a config file (--config) to change");
    return c;
  }
  const YAML::Node root = load_config_file(path, overrides);
  c.source = path;
  check_keys(root,
             {"algorithm", "validation", "seed", "total_updates", "eval_every", "checkpoint_every",
              "threads", "sac", "cql", "iql", "dataset", "lr_schedule", "clone_sources", "heads",
              "switch_margin"},
             path, "");
  c.algorithm = choose_algorithm(root, path, algorithm);
  read_validation(root, path, c.validation_suite, c.validation_episodes);
  read(root, "seed", c.seed, path);
  read_in(root, "total_updates", c.total_updates, path, 1, 1e12);
  read_in(root, "eval_every", c.eval_every, path, 1, 1e12);
  read_in(root, "checkpoint_every", c.checkpoint_every, path, 1, 1e12);
  read_in(root, "threads", c.threads, path, 1, 256);
  read(root, "switch_margin", c.switch_margin, path);
  read_settings(root, path, c);
  read_sources(root, path, c);
  if (const YAML::Node s = root["lr_schedule"]; s.IsDefined())
    c.lr_schedule = read_schedule(s, path);
  if (const YAML::Node m = root["switch_margin"]; m.IsDefined()) {
    const std::string where = place(path, m) + ": switch_margin: ";
    if (c.heads.empty())
      throw std::runtime_error(where + "given without heads (only a switching policy has one)");
    if (!(c.switch_margin >= 0 && c.switch_margin <= kMaxSwitchMargin))
      throw std::runtime_error(where +
                               "expected a number in [0, 1e9] (critics' units), as "
                               "select's margin");
  }
  missions::load_suite(c.validation_suite);  // fail now, not an hour in
  return c;
}

}  // namespace auvnav::learning
