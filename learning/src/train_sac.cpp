#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <dlfcn.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <auvnav/learning/environment.hpp>
#include <auvnav/learning/train_sac.hpp>
#include <auvnav/missions/scenario.hpp>
#include <auvnav/sim/files.hpp>

#include "training_common.hpp"

namespace auvnav::learning {

namespace detail {

RewardSettings read_reward(const YAML::Node& r, const std::string& path) {
  check_keys(
      r,
      {"scale", "goal_bonus", "k1", "k21", "k22", "k3", "rho_o", "obstacle_floor", "k41", "k42",
       "k_turn", "turn_error", "k51", "k52", "k53", "tau1", "collision_penalty", "k_progress"},
      path, "reward");
  RewardSettings w;
  read(r, "scale", w.scale, path), read(r, "goal_bonus", w.goal_bonus, path),
      read(r, "k1", w.k1, path);
  read(r, "k21", w.k21, path), read(r, "k22", w.k22, path), read(r, "k3", w.k3, path);
  read(r, "rho_o", w.rho_o, path), read(r, "obstacle_floor", w.obstacle_floor, path);
  read(r, "k41", w.k41, path), read(r, "k42", w.k42, path),
      read(r, "turn_error", w.turn_error, path);
  read(r, "k_turn", w.k_turn, path), read(r, "k_progress", w.k_progress, path);
  read(r, "k51", w.k51, path), read(r, "k52", w.k52, path), read(r, "k53", w.k53, path);
  read(r, "tau1", w.tau1, path), read(r, "collision_penalty", w.collision_penalty, path);
  return w;
}

}  // namespace detail

using namespace detail;

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct EnvSlot {
  std::unique_ptr<Environment> env;
  long mission_index = 0;
  std::vector<Action> actions;  // of the current episode: replayed on resume
  Observation obs{};
  double episode_return = 0;
  // Action repeat: the decision being held, the observation it was taken on, the reward since.
  Observation decision_obs{};
  Action held{};
  int repeat_left = 0;
  double decision_reward = 0;
};

}  // namespace

void set_compute_threads(int threads) {
  torch::set_num_threads(threads);
  // LibTorch links the system BLAS; OpenBLAS keeps its own thread pool, which
  // torch::set_num_threads does not reach and which spins against a busy second core.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    f(threads);
}

RewardSettings load_reward_config(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(path + ": " + e.msg);
  }
  if (!root["reward"].IsDefined())
    throw std::runtime_error(path + ": no reward: section (expected the reward constants)");
  return read_reward(root["reward"], path);
}

TrainSacConfig load_train_sac_config(const std::string& path) {
  const YAML::Node root = load_config_file(path);
  TrainSacConfig c;
  c.source = path;
  check_keys(root,
             {"suite", "validation", "seed", "total_env_steps", "parallel_envs", "start_steps",
              "warmup_hold", "updates_per_step", "eval_every", "checkpoint_every",
              "replay_capacity", "threads", "sac", "reward", "curriculum"},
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
  read(root, "total_env_steps", c.total_env_steps, path);
  read(root, "parallel_envs", c.parallel_envs, path);
  read(root, "start_steps", c.start_steps, path);
  read(root, "warmup_hold", c.warmup_hold, path);
  read(root, "updates_per_step", c.updates_per_step, path);
  read(root, "eval_every", c.eval_every, path);
  read(root, "checkpoint_every", c.checkpoint_every, path);
  read(root, "replay_capacity", c.replay_capacity, path);
  read(root, "threads", c.threads, path);
  if (c.parallel_envs < 1 || c.total_env_steps < 1 || c.eval_every < 1 || c.checkpoint_every < 1 ||
      c.replay_capacity < 1 || c.threads < 1 || c.warmup_hold < 1 || c.updates_per_step < 0) {
    throw std::runtime_error(path + ": counts must be >= 1 and updates_per_step >= 0");
  }
  if (const YAML::Node s = root["sac"]; s.IsDefined()) {
    nlohmann::json j = nlohmann::json::object();
    check_keys(s,
               {"hidden", "layers", "actor_lr", "critic_lr", "alpha_lr", "gamma", "tau",
                "target_entropy", "initial_alpha", "batch", "action_repeat", "bfloat16"},
               path, "sac");
    for (const auto& kv : s) {
      const std::string key = kv.first.as<std::string>();
      if (key == "bfloat16")
        j[key] = kv.second.as<bool>();
      else
        j[key] = kv.second.as<double>();
    }
    c.sac = SacConfig::from_json(j);
  }
  if (const YAML::Node r = root["reward"]; r.IsDefined()) c.reward = read_reward(r, path);
  missions::load_suite(c.suite);  // fail now, not an hour in
  missions::load_suite(c.validation_suite);
  return c;
}

EvalResult evaluate_policy(Actor& actor, const std::string& suite, int episodes,
                           const RewardSettings& reward, int action_repeat) {
  return evaluate_decision(
      [&](const torch::Tensor& in, const AppliedActions&) { return actor->greedy(in); }, suite,
      episodes, reward, action_repeat);
}

EvalResult evaluate_decision(const GreedyDecision& decide, const std::string& suite, int episodes,
                             const RewardSettings& reward, int action_repeat) {
  const missions::ScenarioFamily family = missions::load_suite(suite);
  auto vehicle = std::make_shared<const sim::Remus100>();
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Observation> obs;
  std::vector<double> returns(static_cast<std::size_t>(episodes), 0.0);
  for (int i = 0; i < episodes; ++i) {
    envs.push_back(std::make_unique<Environment>(vehicle, reward));
    obs.push_back(envs.back()->reset(missions::generate_mission(family, i)));
  }
  std::vector<bool> done(static_cast<std::size_t>(episodes), false);
  const AppliedActions applied = [&](const torch::Tensor& actions) {
    torch::Tensor out = actions.contiguous().clone();
    auto v = out.accessor<float, 3>();  // [episode, candidate, channel]
    for (long i = 0; i < out.size(0); ++i)
      for (long k = 0; k < out.size(1); ++k) {
        const Action x =
            envs[static_cast<std::size_t>(i)]->applied_action({v[i][k][0], v[i][k][1], v[i][k][2]});
        for (int j = 0; j < kActionWidth; ++j)
          v[i][k][j] = x[static_cast<std::size_t>(j)];
      }
    return out;
  };
  torch::NoGradGuard guard;
  torch::Tensor a;
  for (int step = 0, remaining = episodes; remaining > 0; ++step) {
    if (step % action_repeat == 0) {  // every episode starts together, so decide together
      torch::Tensor in = torch::empty({episodes, kObservationWidth});
      for (int i = 0; i < episodes; ++i)
        std::copy(obs[i].begin(), obs[i].end(), in[i].data_ptr<float>());
      a = decide(in, applied).contiguous();
    }
    const float* av = a.data_ptr<float>();
    for (int i = 0; i < episodes; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      const EnvStep st =
          envs[static_cast<std::size_t>(i)]->step({av[3 * i], av[3 * i + 1], av[3 * i + 2]});
      obs[static_cast<std::size_t>(i)] = st.observation;
      returns[static_cast<std::size_t>(i)] += st.reward;
      if (st.terminated || st.truncated) done[static_cast<std::size_t>(i)] = true, --remaining;
    }
  }
  EvalResult r;
  r.episodes = episodes;
  for (int i = 0; i < episodes; ++i) {
    const missions::EpisodeSummary& s = envs[static_cast<std::size_t>(i)]->episode().summary();
    r.successes += s.status == missions::EpisodeStatus::success;
    r.collisions += s.status == missions::EpisodeStatus::collision;
    r.timeouts += s.status == missions::EpisodeStatus::timeout;
    r.mean_path_length += s.path_length / episodes;
    r.mean_min_clearance += s.min_clearance / episodes;
    r.mean_return += returns[static_cast<std::size_t>(i)] / episodes;
  }
  return r;
}

TrainResult train_sac(const TrainSacConfig& c, const std::string& out_dir, bool resume,
                      const std::string& command_line) {
  set_compute_threads(c.threads);
  const fs::path out(out_dir);
  fs::create_directories(out / "checkpoints");
  // Mission index -> family: the curriculum's stages first, then the training suite. The index
  // alone decides, so a resumed episode is regenerated from the same family.
  std::vector<std::pair<long, missions::ScenarioFamily>> families;
  long stage_end = 0;
  for (const CurriculumStage& stage : c.curriculum)
    families.emplace_back(stage_end += stage.episodes, missions::load_suite(stage.suite));
  families.emplace_back(std::numeric_limits<long>::max(), missions::load_suite(c.suite));
  auto mission_at = [&](long index) {
    long first = 0;
    for (const auto& [end, family] : families) {
      if (index < end) return missions::generate_mission(family, static_cast<int>(index - first));
      first = end;
    }
    throw std::logic_error("mission index beyond every family");
  };
  auto vehicle = std::make_shared<const sim::Remus100>();
  SacAgent agent(c.sac, c.seed);
  ReplayBuffer replay(c.replay_capacity);
  sim::Rng rng(sim::mix_seed(c.seed, 77));
  TrainResult result;
  long next_mission = 0;
  std::vector<EnvSlot> slots(static_cast<std::size_t>(c.parallel_envs));
  std::deque<double> recent_returns, recent_success;
  double previous_wall = 0;
  double update_debt = 0;  // fractional updates owed (updates_per_step * env steps)

  auto start_slot = [&](EnvSlot& slot, long index) {
    slot.mission_index = index;
    slot.actions.clear();
    slot.episode_return = 0;
    slot.obs = slot.env->reset(mission_at(index));
  };
  for (EnvSlot& slot : slots)
    slot.env = std::make_unique<Environment>(vehicle, c.reward);

  if (const std::string name = latest_checkpoint(out); resume && !name.empty()) {
    const fs::path dir = out / "checkpoints" / name;
    agent.load(dir.string());
    replay.load((dir / "replay.bin").string());
    std::ifstream state_in(dir / "state.json");
    const nlohmann::json st = nlohmann::json::parse(state_in);
    result.env_steps = st.at("env_steps");
    result.updates = st.at("updates");
    result.episodes = st.at("episodes");
    previous_wall = st.at("wall_seconds");
    next_mission = st.at("next_mission");
    update_debt = st.at("update_debt");
    rng.set_state(st.at("rng"));
    for (double x : st.at("recent_returns"))
      recent_returns.push_back(x);
    for (double x : st.at("recent_success"))
      recent_success.push_back(x);
    const auto& envs = st.at("envs");
    for (std::size_t i = 0; i < slots.size(); ++i) {
      // Re-fly the episode in progress with the same actions: the simulation is deterministic,
      // so the environment ends up exactly where it was.
      start_slot(slots[i], envs[i].at("mission"));
      slots[i].episode_return = envs[i].at("return");
      for (const auto& a : envs[i].at("actions")) {
        const Action act{a[0].get<float>(), a[1].get<float>(), a[2].get<float>()};
        slots[i].obs = slots[i].env->step(act).observation;
        slots[i].actions.push_back(act);
      }
      slots[i].decision_obs = envs[i].at("decision_obs").get<Observation>();
      slots[i].held = envs[i].at("held").get<Action>();
      slots[i].repeat_left = envs[i].at("repeat_left");
      slots[i].decision_reward = envs[i].at("decision_reward");
    }
    for (const char* log : {"train.csv", "eval.csv"})
      drop_rows_after(out / log, result.env_steps);
    std::fprintf(stderr, "resumed from %s at %ld env steps\n", dir.c_str(), result.env_steps);
  } else {  // from the start, --resume or not: no rows of an earlier run stay
    fs::remove(out / "train.csv");
    fs::remove(out / "eval.csv");
    for (EnvSlot& slot : slots)
      start_slot(slot, next_mission++);
  }

  auto save_checkpoint = [&] {
    const std::string name = "step-" + std::to_string(result.env_steps);
    const fs::path dir = out / "checkpoints" / name;
    agent.save(dir.string());
    replay.save((dir / "replay.bin").string());
    nlohmann::json envs = nlohmann::json::array();
    for (const EnvSlot& s : slots) {
      nlohmann::json acts = nlohmann::json::array();
      for (const Action& a : s.actions)
        acts.push_back({a[0], a[1], a[2]});
      envs.push_back({{"mission", s.mission_index},
                      {"return", s.episode_return},
                      {"actions", acts},
                      {"decision_obs", s.decision_obs},
                      {"held", s.held},
                      {"repeat_left", s.repeat_left},
                      {"decision_reward", s.decision_reward}});
    }
    const nlohmann::json st = {{"env_steps", result.env_steps},
                               {"updates", result.updates},
                               {"episodes", result.episodes},
                               {"next_mission", next_mission},
                               {"update_debt", update_debt},
                               {"wall_seconds", result.wall_seconds},
                               {"rng", rng.state()},
                               {"recent_returns", recent_returns},
                               {"recent_success", recent_success},
                               {"envs", envs}};
    sim::write_file_atomically(dir / "state.json", st.dump() + "\n");
    commit_checkpoint(out, name);
  };

  const nlohmann::json provenance_base = {
      {"config", c.source}, {"seed", c.seed}, {"command", command_line}, {"suite", c.suite}};
  auto export_policy = [&](const EvalResult* eval) {
    nlohmann::json prov = provenance_base;
    prov["env_steps"] = result.env_steps;
    prov["updates"] = result.updates;
    prov["wall_seconds"] = result.wall_seconds;
    prov["written"] = hostname_free_time();
    if (eval)
      prov["validation"] = {{"episodes", eval->episodes},
                            {"success", eval->successes},
                            {"collisions", eval->collisions}};
    save_actor(agent.policy(), c.sac, prov, (out / "policy").string());
    save_critics(agent.critics(), (out / "policy").string());
  };

  std::signal(SIGINT, on_sigint);
  g_interrupted = false;
  const bool tty = ::isatty(STDERR_FILENO);
  const auto t0 = Clock::now();
  const auto wall = [&] {
    return previous_wall + std::chrono::duration<double>(Clock::now() - t0).count();
  };
  UpdateStats last;
  RewardTerms term_sum;  // per-term sums since the last log line, for inspecting the shaping
  long term_count = 0;
  long next_log = (result.env_steps / 5000 + 1) * 5000;
  long next_eval = (result.env_steps / c.eval_every + 1) * c.eval_every;
  long next_ckpt = (result.env_steps / c.checkpoint_every + 1) * c.checkpoint_every;
  const long steps_at_start = result.env_steps;
  const double wall_at_start = previous_wall;

  while (result.env_steps < c.total_env_steps && !g_interrupted) {
    const long n = static_cast<long>(slots.size());
    torch::Tensor actions;
    if (result.env_steps < c.start_steps) {
      // Each random action is held for warmup_hold steps: an increment drawn afresh every step
      // only random-walks the fins (about 6 deg in 100 steps), a held one sweeps them. The draw
      // depends only on (seed, env, block), so a resumed run needs no extra state.
      actions = torch::empty({n, kActionWidth});
      float* p = actions.data_ptr<float>();
      const long block = result.env_steps / n / c.warmup_hold;
      for (long i = 0; i < n; ++i) {
        sim::Rng draw(sim::mix_seed(sim::mix_seed(c.seed, 1000 + static_cast<std::uint64_t>(i)),
                                    static_cast<std::uint64_t>(block)));
        for (long k = 0; k < kActionWidth; ++k)
          p[i * kActionWidth + k] = static_cast<float>(draw.uniform(-1, 1));
      }
    } else {
      torch::Tensor in = torch::empty({n, kObservationWidth});
      for (long i = 0; i < n; ++i)
        std::copy(slots[i].obs.begin(), slots[i].obs.end(), in[i].data_ptr<float>());
      actions = agent.explore(in, rng).contiguous();
    }
    const float* av = actions.data_ptr<float>();
    for (long i = 0; i < n; ++i) {
      EnvSlot& s = slots[static_cast<std::size_t>(i)];
      if (s.repeat_left == 0) {  // a decision is due: take this step's action
        s.held = {av[3 * i], av[3 * i + 1], av[3 * i + 2]};
        s.decision_obs = s.obs;
        s.decision_reward = 0;
        s.repeat_left = c.sac.action_repeat;
      }
      const EnvStep st = s.env->step(s.held);
      s.actions.push_back(s.held);
      s.episode_return += st.reward;
      s.decision_reward += st.reward;
      if (--s.repeat_left == 0 || st.terminated || st.truncated) {
        // One transition per decision: the reward summed over the steps it was held.
        replay.add(s.decision_obs.data(), s.held.data(), static_cast<float>(s.decision_reward),
                   st.observation.data(), st.terminated);
        s.repeat_left = 0;
      }
      const RewardTerms& t = st.terms;
      term_sum.goal += t.goal, term_sum.progress += t.progress, term_sum.los += t.los,
          term_sum.obstacle += t.obstacle;
      term_sum.pitch_rate += t.pitch_rate, term_sum.yaw_rate += t.yaw_rate;
      term_sum.thrust += t.thrust + t.stern + t.rudder, term_sum.collision += t.collision;
      ++term_count;
      s.obs = st.observation;
      if (st.terminated || st.truncated) {
        recent_returns.push_back(s.episode_return);
        recent_success.push_back(st.status == missions::EpisodeStatus::success ? 1.0 : 0.0);
        if (recent_returns.size() > 100) recent_returns.pop_front(), recent_success.pop_front();
        ++result.episodes;
        start_slot(s, next_mission++);
      }
    }
    result.env_steps += n;
    if (result.env_steps >= c.start_steps &&
        replay.size() >= static_cast<std::size_t>(c.sac.batch)) {
      update_debt += c.updates_per_step * static_cast<double>(n);
      while (update_debt >= 1.0) {
        last = agent.update(replay.sample(static_cast<std::size_t>(c.sac.batch), rng), rng);
        ++result.updates;
        update_debt -= 1.0;
      }
    }
    result.wall_seconds = wall();
    const double mean_return = recent_returns.empty() ? 0.0
                                                      : std::accumulate(recent_returns.begin(),
                                                                        recent_returns.end(), 0.0) /
                                                            recent_returns.size();
    const double success = recent_success.empty() ? 0.0
                                                  : std::accumulate(recent_success.begin(),
                                                                    recent_success.end(), 0.0) /
                                                        recent_success.size();
    if (result.env_steps >= next_log) {
      next_log += 5000;
      const double n_terms = static_cast<double>(std::max<long>(term_count, 1));
      char row[768];
      std::snprintf(row, sizeof row,
                    "%ld,%ld,%ld,%.4f,%.4f,%.5f,%.5f,%.5f,%.4f,%.4f,%.1f,%.5f,%.5f,%.5f,%.5f,%.5f,%"
                    ".5f,%.5f,%.5f",
                    result.env_steps, result.updates, result.episodes, mean_return, success,
                    last.critic_loss, last.actor_loss, last.alpha, last.q_mean, last.entropy,
                    result.wall_seconds, term_sum.goal / n_terms, term_sum.progress / n_terms,
                    term_sum.los / n_terms, term_sum.obstacle / n_terms,
                    term_sum.pitch_rate / n_terms, term_sum.yaw_rate / n_terms,
                    term_sum.thrust / n_terms, term_sum.collision / n_terms);
      // Raw reward terms (before the scale k), averaged over the steps since the last line.
      append_csv_row(
          out / "train.csv",
          "env_steps,updates,episodes,return_mean100,success_mean100,critic_loss,actor_loss,"
          "alpha,q_mean,entropy,wall_s,r_goal,r_progress,r_los,r_obs,r_q,r_r,r_smooth,r_collision",
          row);
      term_sum = {};
      term_count = 0;
      if (tty) {
        const double rate = (result.env_steps - steps_at_start) /
                            std::max(1e-9, result.wall_seconds - wall_at_start);
        const double eta = (c.total_env_steps - result.env_steps) / std::max(rate, 1e-9);
        std::fprintf(stderr,
                     "\r[train-sac] %ld/%ld steps  %.0f steps/s  %ld updates  return %.2f  success "
                     "%.0f%%  alpha %.3f  ETA %s   ",
                     result.env_steps, c.total_env_steps, rate, result.updates, mean_return,
                     100 * success, last.alpha, fmt_duration(eta).c_str());
        std::fflush(stderr);
      }
    }
    if (result.env_steps >= next_eval) {
      next_eval += c.eval_every;
      const EvalResult e = evaluate_policy(agent.policy(), c.validation_suite,
                                           c.validation_episodes, c.reward, c.sac.action_repeat);
      result.validation_success = static_cast<double>(e.successes) / e.episodes;
      result.validation_collision = static_cast<double>(e.collisions) / e.episodes;
      char row[256];
      std::snprintf(row, sizeof row, "%ld,%d,%d,%d,%d,%.3f,%.3f,%.3f,%.1f", result.env_steps,
                    e.episodes, e.successes, e.collisions, e.timeouts, e.mean_path_length,
                    e.mean_min_clearance, e.mean_return, result.wall_seconds);
      append_csv_row(
          out / "eval.csv",
          "env_steps,episodes,successes,collisions,timeouts,mean_path_m,mean_min_clearance_m,"
          "mean_return,wall_s",
          row);
      export_policy(&e);
      if (tty)
        std::fprintf(stderr, "\n[eval] %ld steps: success %d/%d, collisions %d, timeouts %d\n",
                     result.env_steps, e.successes, e.episodes, e.collisions, e.timeouts);
    }
    if (result.env_steps >= next_ckpt) {
      next_ckpt += c.checkpoint_every;
      save_checkpoint();
    }
  }
  result.interrupted = g_interrupted;
  result.wall_seconds = wall();
  save_checkpoint();
  const EvalResult e = evaluate_policy(agent.policy(), c.validation_suite, c.validation_episodes,
                                       c.reward, c.sac.action_repeat);
  result.validation_success = static_cast<double>(e.successes) / e.episodes;
  result.validation_collision = static_cast<double>(e.collisions) / e.episodes;
  export_policy(&e);
  std::signal(SIGINT, SIG_DFL);
  if (tty) std::fprintf(stderr, "\n");
  return result;
}

}  // namespace auvnav::learning
