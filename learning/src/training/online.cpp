#include <deque>
#include <filesystem>
#include <limits>
#include <numeric>

#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/missions/scenario.hpp>

#include "config_reading.hpp"
#include "trainer.hpp"

namespace auvnav::learning {

using namespace detail;

namespace {

namespace fs = std::filesystem;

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

double mean(const std::deque<double>& xs) {
  return xs.empty() ? 0.0
                    : std::accumulate(xs.begin(), xs.end(), 0.0) / static_cast<double>(xs.size());
}

// A SAC run as the trainer drives it: every slot's environment a step, then the updates owed.
class SacTask : public TrainingTask {
 public:
  SacTask(const TrainSacConfig& c, const std::string& out, const std::string& command_line)
      : c_(c),
        out_(out),
        command_line_(command_line),
        sac_(c.sac, c.seed),
        replay_(c.replay_capacity, *c.sac.observation),
        rng_(sim::stream_seed(c.seed, sim::RngStream::kOnlineTraining)),
        slots_(static_cast<std::size_t>(c.parallel_envs)) {
    use_threads(sac_.model(), c.threads);
    // Mission index -> family: the curriculum's stages first, then the training suite. The
    // index alone decides, so a resumed episode is regenerated from the same family.
    long stage_end = 0;
    for (const CurriculumStage& stage : c.curriculum)
      families_.emplace_back(stage_end += stage.episodes, missions::load_suite(stage.suite));
    families_.emplace_back(std::numeric_limits<long>::max(), missions::load_suite(c.suite));
    auto vehicle = std::make_shared<const sim::Remus100>();
    for (EnvSlot& slot : slots_)
      slot.env = std::make_unique<Environment>(vehicle, c.reward, *c.sac.observation);
  }

  std::string command() const override { return "train-sac"; }
  std::string unit() const override { return "env_steps"; }
  long progress() const override { return env_steps_; }
  long total() const override { return c_.total_env_steps; }
  long updates() const { return sac_.updates(); }
  long episodes() const { return episodes_; }

  void start() override {
    for (EnvSlot& slot : slots_)
      start_slot(slot, next_mission_++);
  }

  void advance() override {
    const torch::Tensor actions = decide().contiguous();
    const float* av = actions.data_ptr<float>();
    for (std::size_t i = 0; i < slots_.size(); ++i)
      step_slot(slots_[i], {av[3 * i], av[3 * i + 1], av[3 * i + 2]});
    const auto n = static_cast<long>(slots_.size());
    env_steps_ += n;
    if (env_steps_ >= c_.start_steps && replay_.size() >= static_cast<std::size_t>(c_.sac.batch)) {
      update_debt_ += c_.updates_per_step * static_cast<double>(n);
      while (update_debt_ >= 1.0) {
        last_ = sac_.update(replay_.sample(static_cast<std::size_t>(c_.sac.batch), rng_), rng_);
        update_debt_ -= 1.0;
      }
    }
  }

  // Raw reward terms (before the scale k), averaged over the steps since the last row.
  CsvRow train_row(double wall_seconds) override {
    const double n = static_cast<double>(std::max<long>(term_count_, 1));
    CsvRow row;
    row.add("env_steps", env_steps_)
        .add("updates", updates())
        .add("episodes", episodes_)
        .add("return_mean100", mean(recent_returns_), 4)
        .add("success_mean100", mean(recent_success_), 4)
        .add("critic_loss", last_.critic_loss, 5)
        .add("actor_loss", last_.actor_loss, 5)
        .add("alpha", last_.alpha, 5)
        .add("q_mean", last_.q_mean, 4)
        .add("entropy", last_.entropy, 4)
        .add("wall_s", wall_seconds, 1)
        .add("r_goal", terms_.goal / n, 5)
        .add("r_progress", terms_.progress / n, 5)
        .add("r_los", terms_.los / n, 5)
        .add("r_obs", terms_.obstacle / n, 5)
        .add("r_q", terms_.pitch_rate / n, 5)
        .add("r_r", terms_.yaw_rate / n, 5)
        .add("r_smooth", terms_.thrust / n, 5)
        .add("r_collision", terms_.collision / n, 5);
    terms_ = {};
    term_count_ = 0;
    return row;
  }

  std::string status() const override {
    char text[128];
    std::snprintf(text, sizeof text, "%ld updates  return %.2f  success %.0f%%  alpha %.3f",
                  updates(), mean(recent_returns_), 100 * mean(recent_success_), last_.alpha);
    return text;
  }

  EvalResult evaluate() override {
    return evaluate_policy(sac_.model().policy(), c_.validation_suite, c_.validation_episodes,
                           c_.reward, *c_.sac.observation, c_.sac.action_repeat);
  }

  void export_policy(const EvalResult& eval, double wall_seconds) override {
    nlohmann::json prov = run_provenance(eval, wall_seconds);
    prov.update({{"algorithm", "sac"},
                 {"config", c_.source},
                 {"seed", c_.seed},
                 {"command", command_line_},
                 {"suite", c_.suite},
                 {"env_steps", env_steps_},
                 {"updates", updates()}});
    const std::string dir = (fs::path(out_) / "policy").string();
    save_actor(sac_.model().policy(), c_.sac, prov, dir);
    save_critics(sac_.model().critics(), dir);
  }

  void save(const fs::path& dir, nlohmann::json& state) const override {
    sac_.save(dir.string());
    replay_.save((dir / "replay.bin").string());
    nlohmann::json envs = nlohmann::json::array();
    for (const EnvSlot& s : slots_) {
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
    state.update({{"env_steps", env_steps_},
                  {"updates", updates()},
                  {"episodes", episodes_},
                  {"next_mission", next_mission_},
                  {"update_debt", update_debt_},
                  {"rng", rng_.state()},
                  {"recent_returns", recent_returns_},
                  {"recent_success", recent_success_},
                  {"envs", envs}});
  }

  void load(const fs::path& dir, const nlohmann::json& st) override {
    sac_.load(dir.string());
    sac_.set_updates(state_count(st, "updates"));
    replay_.load((dir / "replay.bin").string());
    env_steps_ = state_count(st, "env_steps");
    episodes_ = state_count(st, "episodes");
    next_mission_ = state_count(st, "next_mission");
    update_debt_ = state_amount(st, "update_debt");
    rng_.set_state(st.at("rng"));
    for (double x : st.at("recent_returns"))
      recent_returns_.push_back(x);
    for (double x : st.at("recent_success"))
      recent_success_.push_back(x);
    const auto& envs = st.at("envs");
    if (envs.size() != slots_.size())
      throw std::runtime_error("envs: " + std::to_string(envs.size()) +
                               " environments, this config's parallel_envs is " +
                               std::to_string(slots_.size()));
    for (std::size_t i = 0; i < slots_.size(); ++i)
      replay_slot(slots_[i], envs[i]);
  }

 private:
  // Re-flies the episode in progress with the same actions: the simulation is deterministic, so
  // the environment ends up exactly where it was.
  void replay_slot(EnvSlot& slot, const nlohmann::json& saved) {
    start_slot(slot, saved.at("mission"));
    slot.episode_return = saved.at("return");
    for (const auto& a : saved.at("actions")) {
      const Action act{a[0].get<float>(), a[1].get<float>(), a[2].get<float>()};
      slot.obs = slot.env->step(act).observation;
      slot.actions.push_back(act);
    }
    slot.decision_obs = saved.at("decision_obs").get<Observation>();
    slot.held = saved.at("held").get<Action>();
    slot.repeat_left = saved.at("repeat_left");
    slot.decision_reward = saved.at("decision_reward");
  }

  missions::Mission mission_at(long index) const {
    long first = 0;
    for (const auto& [end, family] : families_) {
      if (index < end) return missions::generate_mission(family, static_cast<int>(index - first));
      first = end;
    }
    throw std::logic_error("mission index beyond every family");
  }

  void start_slot(EnvSlot& slot, long index) {
    slot.mission_index = index;
    slot.actions.clear();
    slot.episode_return = 0;
    slot.obs = slot.env->reset(mission_at(index));
  }

  // Each random warm-up action is held for warmup_hold steps: an increment drawn afresh every
  // step only random-walks the fins (about 6 deg in 100 steps), a held one sweeps them. The draw
  // depends only on (seed, slot, block), so a resumed run needs no extra state.
  torch::Tensor decide() {
    const auto n = static_cast<long>(slots_.size());
    if (env_steps_ >= c_.start_steps) {
      torch::Tensor in = torch::empty({n, c_.sac.observation->width});
      for (long i = 0; i < n; ++i)
        std::copy(slots_[static_cast<std::size_t>(i)].obs.begin(),
                  slots_[static_cast<std::size_t>(i)].obs.end(), in[i].data_ptr<float>());
      return sac_.model().explore(in, rng_);
    }
    torch::Tensor actions = torch::empty({n, kActionWidth});
    float* p = actions.data_ptr<float>();
    const long block = env_steps_ / n / c_.warmup_hold;
    for (long i = 0; i < n; ++i) {
      sim::Rng draw(sim::mix_seed(
          sim::stream_seed(c_.seed, sim::RngStream::kWarmupActions, static_cast<std::uint64_t>(i)),
          static_cast<std::uint64_t>(block)));
      for (long k = 0; k < kActionWidth; ++k)
        p[i * kActionWidth + k] = static_cast<float>(draw.uniform(-1, 1));
    }
    return actions;
  }

  void step_slot(EnvSlot& s, const Action& action) {
    if (s.repeat_left == 0) {  // a decision is due: take this step's action
      s.held = action;
      s.decision_obs = s.obs;
      s.decision_reward = 0;
      s.repeat_left = c_.sac.action_repeat;
    }
    const EnvStep st = s.env->step(s.held);
    s.actions.push_back(s.held);
    s.episode_return += st.reward;
    s.decision_reward += st.reward;
    if (--s.repeat_left == 0 || st.terminated || st.truncated) {
      // One transition per decision: the reward summed over the steps it was held.
      replay_.add(s.decision_obs.data(), s.held.data(), static_cast<float>(s.decision_reward),
                  st.observation.data(), st.terminated);
      s.repeat_left = 0;
    }
    const RewardTerms& t = st.terms;
    terms_.goal += t.goal, terms_.progress += t.progress, terms_.los += t.los,
        terms_.obstacle += t.obstacle;
    terms_.pitch_rate += t.pitch_rate, terms_.yaw_rate += t.yaw_rate;
    terms_.thrust += t.thrust + t.stern + t.rudder, terms_.collision += t.collision;
    ++term_count_;
    s.obs = st.observation;
    if (st.terminated || st.truncated) {
      recent_returns_.push_back(s.episode_return);
      recent_success_.push_back(st.status == missions::EpisodeStatus::success ? 1.0 : 0.0);
      if (recent_returns_.size() > 100) recent_returns_.pop_front(), recent_success_.pop_front();
      ++episodes_;
      start_slot(s, next_mission_++);
    }
  }

  const TrainSacConfig& c_;
  std::string out_, command_line_;
  std::vector<std::pair<long, missions::ScenarioFamily>> families_;
  Sac sac_;
  ReplayBuffer replay_;
  sim::Rng rng_;
  std::vector<EnvSlot> slots_;
  long env_steps_ = 0, episodes_ = 0, next_mission_ = 0;
  double update_debt_ = 0;  // fractional updates owed (updates_per_step * env steps)
  std::deque<double> recent_returns_, recent_success_;
  RewardTerms terms_;  // per-term sums since the last row, for inspecting the shaping
  long term_count_ = 0;
  UpdateStats last_;
};

}  // namespace

TrainResult train_sac(const TrainSacConfig& c, const std::string& out_dir, Start start,
                      const std::string& command_line) {
  SacTask task(c, out_dir, command_line);
  TrainResult r = run_training(task, {5000, c.eval_every, c.checkpoint_every}, out_dir, start);
  r.env_steps = task.progress();
  r.updates = task.updates();
  r.episodes = task.episodes();
  return r;
}

}  // namespace auvnav::learning
