#include <algorithm>
#include <deque>
#include <unistd.h>

#include <auvnav/learning/dataset.hpp>
#include <auvnav/learning/replay.hpp>
#include <auvnav/learning/selector_controller.hpp>
#include <auvnav/learning/train_cql.hpp>
#include <auvnav/missions/scenario.hpp>

#include "training_common.hpp"

namespace auvnav::learning {

using namespace detail;
namespace fs = std::filesystem;

TrainCqlConfig load_train_cql_config(const std::string& path) {
  TrainCqlConfig c;
  c.cql.enabled = true;
  c.validation_suite = AUVNAV_DATA_DIR "/examples/suites/validation.yaml";
  if (path.empty()) return c;
  const YAML::Node root = load_config_file(path);
  c.source = path;
  check_keys(root,
             {"validation", "seed", "total_updates", "eval_every", "checkpoint_every", "threads",
              "sac", "cql", "iql", "clone_sources", "heads", "switch_margin"},
             path, "");
  read_validation(root, path, c.validation_suite, c.validation_episodes);
  read(root, "seed", c.seed, path);
  read(root, "total_updates", c.total_updates, path);
  read(root, "eval_every", c.eval_every, path);
  read(root, "checkpoint_every", c.checkpoint_every, path);
  read(root, "threads", c.threads, path);
  read(root, "switch_margin", c.switch_margin, path);
  if (c.total_updates < 1 || c.eval_every < 1 || c.checkpoint_every < 1 || c.threads < 1)
    throw std::runtime_error(path + ": counts must be >= 1");
  if (const YAML::Node names = root["clone_sources"]; names.IsDefined()) {
    const std::string where =
        path + ":" + std::to_string(names.Mark().line + 1) + ": clone_sources: ";
    if (!names.IsSequence() || names.size() == 0)
      throw std::runtime_error(where + "expected a list of the dataset's source names");
    for (const auto& n : names) {
      if (!n.IsScalar() || n.Scalar().empty())
        throw std::runtime_error(where + "expected source names (e.g. [sac, pid_apf])");
      c.clone_sources.push_back(n.Scalar());
    }
  }
  if (const YAML::Node list = root["heads"]; list.IsDefined()) {
    const std::string where = path + ":" + std::to_string(list.Mark().line + 1) + ": heads: ";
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
  }
  // Numbers and booleans, and words for the keys that name a choice.
  auto section = [&](const char* name, std::initializer_list<std::string> word_keys = {}) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& kv : root[name]) {
      const std::string key = kv.first.as<std::string>();
      const std::string text = kv.second.Scalar();
      if (std::find(word_keys.begin(), word_keys.end(), key) != word_keys.end())
        j[key] = text;
      else if (text == "true" || text == "false")
        j[key] = text == "true";
      else
        try {
          j[key] = kv.second.as<double>();
        } catch (const YAML::Exception&) {
          throw std::runtime_error(path + ":" + std::to_string(kv.second.Mark().line + 1) + ": " +
                                   name + "." + key + ": '" + text + "' is not a number");
        }
    }
    return j;
  };
  try {
    if (root["sac"].IsDefined()) c.sac = SacConfig::from_json(section("sac"));
    if (root["cql"].IsDefined()) c.cql = CqlConfig::from_json(section("cql"));
    if (root["iql"].IsDefined()) {
      c.iql = IqlConfig::from_json(section("iql", {"extraction"}));
      c.cql.enabled = false;
      const nlohmann::json cql =
          root["cql"].IsDefined() ? section("cql") : nlohmann::json::object();
      for (const auto& [key, value] : cql.items())
        if (key != "reward_scale" && key != "collision_penalty")
          throw std::runtime_error("cql." + key +
                                   ": not used with an iql section (only reward_scale and "
                                   "collision_penalty are, the dataset's handling)");
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!c.heads.empty()) {
    if (c.iql.enabled)
      throw std::runtime_error(path + ": heads: a CQL option, not used with an iql section");
    if (!c.clone_sources.empty())
      throw std::runtime_error(path +
                               ": heads and clone_sources: each head clones its own sources; "
                               "give one of the two");
    c.cql.heads = static_cast<int>(c.heads.size());
  }
  if (const YAML::Node m = root["switch_margin"]; m.IsDefined()) {
    const std::string where = path + ":" + std::to_string(m.Mark().line + 1) + ": switch_margin: ";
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

// IQL's settings and how the dataset was read for it (the cql section's reward_scale and
// collision_penalty).
nlohmann::json iql_provenance(const TrainCqlConfig& c) {
  nlohmann::json j = c.iql.to_json();
  j["reward_scale"] = c.cql.reward_scale;
  if (c.cql.collision_penalty) j["collision_penalty"] = *c.cql.collision_penalty;
  return j;
}

namespace {

// The index of source `name` in `data`; refused naming the config key, the file and its sources.
std::size_t source_index(const Dataset& data, const std::string& name, const std::string& key,
                         const std::string& dataset_path) {
  const auto it = std::find(data.sources.begin(), data.sources.end(), name);
  if (it != data.sources.end()) return static_cast<std::size_t>(it - data.sources.begin());
  std::string known;
  for (const std::string& s : data.sources)
    known += (known.empty() ? "" : ", ") + s;
  throw std::runtime_error(key + ": '" + name + "' is not a source of " + dataset_path +
                           " (its sources: " + known + ")");
}

// Per source of `data`, whether the actor may clone its actions: all when `names` is empty.
std::vector<bool> clonable_sources(const Dataset& data, const std::vector<std::string>& names,
                                   const std::string& dataset_path) {
  std::vector<bool> out(data.sources.size(), names.empty());
  for (const std::string& name : names)
    out[source_index(data, name, "clone_sources", dataset_path)] = true;
  return out;
}

// Per source of `data`, the actor head that learns from its rows (-1: none).
std::vector<int> head_of_sources(const Dataset& data,
                                 const std::vector<std::vector<std::string>>& heads,
                                 const std::string& dataset_path) {
  std::vector<int> out(data.sources.size(), -1);
  for (std::size_t k = 0; k < heads.size(); ++k)
    for (const std::string& name : heads[k]) {
      int& head = out[source_index(data, name, "heads", dataset_path)];
      if (head >= 0)
        throw std::runtime_error("heads: '" + name + "' is in heads " + std::to_string(head) +
                                 " and " + std::to_string(k) + "; a source belongs to one head");
      head = static_cast<int>(k);
    }
  return out;
}

}  // namespace

TrainResult train_cql(const TrainCqlConfig& c, const std::string& dataset_path,
                      const std::string& out_dir, bool resume, const std::string& command_line) {
  set_compute_threads(c.threads);
  const fs::path out(out_dir);
  fs::create_directories(out / "checkpoints");
  // Validated before anything trains; repriced if asked; grouped into decisions when the
  // policy holds them.
  const Dataset data = [&] {
    Dataset logged = read_dataset(dataset_path);
    if (c.cql.collision_penalty) try {
        logged = with_collision_penalty(std::move(logged), *c.cql.collision_penalty);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error(dataset_path + ": " + e.what());
      }
    return group_decisions(logged, c.sac.action_repeat);
  }();
  // The reward's constants, repricing included: a checkpoint resumes only on the same.
  const nlohmann::json rewards = data.metadata.value("reward", nlohmann::json());
  if (data.size() < static_cast<std::size_t>(c.sac.batch))
    throw std::runtime_error(dataset_path + ": " + std::to_string(data.size()) +
                             " transitions, fewer than one batch");
  const std::vector<bool> clonable = clonable_sources(data, c.clone_sources, dataset_path);
  const std::vector<int> head_of = head_of_sources(data, c.heads, dataset_path);
  ReplayBuffer replay(data.size());
  // Several heads: besides every row for the critics, each head's batches of its own rows.
  std::vector<std::vector<std::size_t>> head_rows(c.heads.size());
  for (std::size_t i = 0; i < data.size(); ++i)
    if (const int k = head_of[static_cast<std::size_t>(data.step_sources[i])]; k >= 0)
      head_rows[static_cast<std::size_t>(k)].push_back(i);
  for (std::size_t k = 0; k < c.heads.size(); ++k)
    if (head_rows[k].size() < static_cast<std::size_t>(c.sac.batch))
      throw std::runtime_error(dataset_path + ": head " + std::to_string(k) + "'s sources have " +
                               std::to_string(head_rows[k].size()) +
                               " transitions, fewer than a batch");
  for (std::size_t i = 0; i < data.size(); ++i) {
    const float* obs = &data.observations[i * kObservationWidth];
    const float* act = &data.actions[i * kActionWidth];
    const float* next = &data.next_observations[i * kObservationWidth];
    const auto reward = static_cast<float>(c.cql.reward_scale * data.rewards[i]);
    const auto source = static_cast<std::size_t>(data.step_sources[i]);
    replay.add(obs, act, reward, next, data.terminals[i] != 0, clonable[source]);
  }

  SacAgent agent(c.sac, c.seed, c.cql, c.iql);
  const char* method = c.iql.enabled ? "iql" : "cql";
  sim::Rng rng(sim::mix_seed(c.seed, 7));
  TrainResult result;
  double previous_wall = 0;
  if (const std::string name = latest_checkpoint(out); resume && !name.empty()) {
    const fs::path dir = out / "checkpoints" / name;
    agent.load(dir.string());
    std::ifstream in(dir / "state.json");
    const nlohmann::json st = nlohmann::json::parse(in);
    if (st.at("dataset_transitions").get<std::size_t>() != data.size())
      throw std::runtime_error(dataset_path + ": " + std::to_string(data.size()) +
                               " transitions, but the checkpoint was trained on " +
                               st.at("dataset_transitions").dump());
    // Checkpoints written before the rewards were recorded resume as before.
    if (st.contains("reward") && st.at("reward") != rewards)
      throw std::runtime_error(dataset_path + ": rewards " + rewards.dump() +
                               ", but the checkpoint was trained on " + st.at("reward").dump() +
                               " (cql.collision_penalty must be the one it was trained with)");
    // Checkpoints written before the heads were recorded resume as before.
    if (st.contains("heads") && st.at("heads") != nlohmann::json(c.heads))
      throw std::runtime_error((c.source.empty() ? std::string("the config") : c.source) +
                               ": heads " + nlohmann::json(c.heads).dump() +
                               ", but the checkpoint was trained with " + st.at("heads").dump() +
                               " (heads must be the ones it was trained with)");
    result.updates = st.at("updates");
    previous_wall = st.at("wall_seconds");
    rng.set_state(st.at("rng"));
    for (const char* log : {"train.csv", "eval.csv"})
      drop_rows_after(out / log, result.updates);
    std::fprintf(stderr, "resumed from %s at %ld updates\n", dir.c_str(), result.updates);
  } else {  // from the start, --resume or not: no rows of an earlier run stay
    fs::remove(out / "train.csv");
    fs::remove(out / "eval.csv");
  }

  std::signal(SIGINT, on_sigint);
  g_interrupted = false;
  const bool tty = ::isatty(STDERR_FILENO);
  const auto t0 = std::chrono::steady_clock::now();
  const auto wall = [&] {
    return previous_wall +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const long updates_at_start = result.updates;
  auto save_checkpoint = [&] {
    const std::string name = "update-" + std::to_string(result.updates);
    const fs::path dir = out / "checkpoints" / name;
    agent.save(dir.string());
    const nlohmann::json st = {{"updates", result.updates}, {"wall_seconds", wall()},
                               {"rng", rng.state()},        {"dataset_transitions", data.size()},
                               {"reward", rewards},         {"heads", c.heads}};
    sim::write_file_atomically(dir / "state.json", st.dump() + "\n");
    commit_checkpoint(out, name);
  };
  auto export_policy = [&](const EvalResult& eval) {
    nlohmann::json prov = {{"algorithm", method},
                           {"config", c.source},
                           {method, c.iql.enabled ? iql_provenance(c) : c.cql.to_json()},
                           {"seed", c.seed},
                           {"command", command_line},
                           {"dataset", dataset_path},
                           {"dataset_command", data.metadata.value("command", "")},
                           {"dataset_merge_command", data.metadata.value("merge_command", "")},
                           {"dataset_transitions", data.size()},
                           {"updates", result.updates},
                           {"wall_seconds", wall()},
                           {"written", hostname_free_time()},
                           {"validation",
                            {{"episodes", eval.episodes},
                             {"success", eval.successes},
                             {"collisions", eval.collisions}}}};
    if (!c.clone_sources.empty()) prov["clone_sources"] = c.clone_sources;
    if (c.heads.empty()) {
      save_actor(agent.policy(), c.sac, prov, (out / "policy").string());
      save_critics(agent.critics(), (out / "policy").string());
      return;
    }
    prov["heads"] = c.heads;
    prov["switch_margin"] = c.switch_margin;
    std::vector<Actor*> heads;
    for (int k = 0; k < agent.heads(); ++k)
      heads.push_back(&agent.policy(k));
    save_switching_policy(heads, agent.critics(), c.sac, prov, c.switch_margin,
                          (out / "policy").string());
  };

  UpdateStats last;
  while (result.updates < c.total_updates && !g_interrupted) {
    const Batch batch = replay.sample(static_cast<std::size_t>(c.sac.batch), rng);
    std::vector<Batch> head_batches;
    for (const std::vector<std::size_t>& own : head_rows)
      head_batches.push_back(replay.sample_among(own, static_cast<std::size_t>(c.sac.batch), rng));
    last = agent.update(batch, rng, head_batches);
    ++result.updates;
    result.wall_seconds = wall();
    if (result.updates % 1000 == 0) {
      // IQL's rows add the value's loss; CQL's keep the layout older runs resume into.
      char row[256];
      std::snprintf(row, sizeof row, "%ld,%.5f,%.5f,%.5f,%.4f,%.4f,%.4f,%.4f,", result.updates,
                    last.critic_loss, last.actor_loss, last.alpha, last.q_mean, last.entropy,
                    last.cql_gap, last.cql_weight);
      std::string line = row;
      if (c.iql.enabled) {
        std::snprintf(row, sizeof row, "%.5f,", last.value_loss);
        line += row;
      }
      std::snprintf(row, sizeof row, "%.1f", result.wall_seconds);
      line += row;
      append_csv_row(out / "train.csv",
                     std::string("updates,critic_loss,actor_loss,alpha,q_mean,entropy,cql_gap,"
                                 "cql_weight,") +
                         (c.iql.enabled ? "value_loss," : "") + "wall_s",
                     line);
      if (tty) {
        const double rate = (result.updates - updates_at_start) /
                            std::max(1e-9, result.wall_seconds - previous_wall);
        std::fprintf(
            stderr, "\r[train-%s] %ld/%ld updates  %.1f updates/s  Q %.2f  %s %.2f  ETA %s   ",
            method, result.updates, c.total_updates, rate, last.q_mean,
            c.iql.enabled ? "V loss" : "gap", c.iql.enabled ? last.value_loss : last.cql_gap,
            fmt_duration((c.total_updates - result.updates) / std::max(rate, 1e-9)).c_str());
      }
    }
    if (result.updates % c.eval_every == 0 || result.updates == c.total_updates) {
      // Flown as `select` flies the saved policy: a head keeps the vehicle until another is
      // worth the margin more, each head's action valued as the vehicle would apply it.
      std::vector<std::int64_t> flying;
      const EvalResult e = evaluate_decision(
          [&](const torch::Tensor& obs, const AppliedActions& applied) {
            return agent.switch_greedy(obs, &flying, c.switch_margin, applied);
          },
          c.validation_suite, c.validation_episodes, {}, c.sac.action_repeat);
      char row[256];
      std::snprintf(row, sizeof row, "%ld,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.1f", result.updates,
                    e.episodes, e.successes, e.collisions, e.timeouts, e.mean_path_length,
                    e.mean_min_clearance, e.mean_return, wall());
      append_csv_row(
          out / "eval.csv",
          "updates,episodes,successes,collisions,timeouts,mean_path_m,mean_min_clearance_m,"
          "mean_return,wall_s",
          row);
      result.validation_success = static_cast<double>(e.successes) / e.episodes;
      result.validation_collision = static_cast<double>(e.collisions) / e.episodes;
      export_policy(e);
    }
    if (result.updates % c.checkpoint_every == 0) save_checkpoint();
  }
  if (tty) std::fprintf(stderr, "\n");
  if (g_interrupted) {
    save_checkpoint();
    result.interrupted = true;
  }
  result.wall_seconds = wall();
  return result;
}

}  // namespace auvnav::learning
