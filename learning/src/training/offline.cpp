#include <algorithm>

#include <auvnav/learning/data/dataset.hpp>
#include <auvnav/learning/data/replay.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/missions/scenario.hpp>
#include <auvnav/sim/rng.hpp>

#include "config_reading.hpp"
#include "offline_data.hpp"
#include "trainer.hpp"

namespace auvnav::learning {

using namespace detail;
namespace fs = std::filesystem;

namespace {

TrainOfflineConfig with_layout(TrainOfflineConfig c, const ObservationLayout& layout) {
  c.sac.observation = &layout;
  return c;
}

// An offline run as the trainer drives it: one update a step, from the dataset's rows.
class OfflineTask : public TrainingTask {
 public:
  OfflineTask(const TrainOfflineConfig& c, const std::string& dataset_path, const std::string& out,
              const std::string& command_line)
      : dataset_path_(dataset_path),
        command_line_(command_line),
        out_(out),
        data_(load_offline_data(c, dataset_path)),
        c_(with_layout(c, data_.replay.layout())),
        algorithm_(make_offline_algorithm(c.algorithm, c_.sac, c.settings, c.seed,
                                          std::max<int>(1, static_cast<int>(c.heads.size())))),
        rng_(sim::stream_seed(c.seed, sim::RngStream::kOfflineTraining)) {
    use_threads(algorithm_->model(), c.threads);
  }

  std::string command() const override { return "train-" + c_.algorithm; }
  std::string unit() const override { return "updates"; }
  long progress() const override { return algorithm_->updates(); }
  long total() const override { return c_.total_updates; }
  void start() override {}

  void advance() override {
    const auto [actor_lr, critic_lr] =
        c_.lr_schedule.rates(progress(), c_.total_updates, c_.sac.actor_lr, c_.sac.critic_lr);
    algorithm_->set_learning_rates(actor_lr, critic_lr);
    const auto batch = static_cast<std::size_t>(c_.sac.batch);
    const Batch rows = data_.replay.sample(batch, rng_);
    std::vector<Batch> head_batches;
    for (const std::vector<std::size_t>& own : data_.head_rows)
      head_batches.push_back(data_.replay.sample_among(own, batch, rng_));
    last_ = algorithm_->update(rows, rng_, head_batches);
  }

  // IQL's rows add the value's loss.
  CsvRow train_row(double wall_seconds) override {
    CsvRow row;
    row.add("updates", progress())
        .add("critic_loss", last_.critic_loss, 5)
        .add("actor_loss", last_.actor_loss, 5)
        .add("alpha", last_.alpha, 5)
        .add("q_mean", last_.q_mean, 4)
        .add("entropy", last_.entropy, 4)
        .add("cql_gap", last_.cql_gap, 4)
        .add("cql_weight", last_.cql_weight, 4);
    if (c_.algorithm == "iql") row.add("value_loss", last_.value_loss, 5);
    return row.add("wall_s", wall_seconds, 1);
  }

  std::string status() const override {
    char text[96];
    std::snprintf(text, sizeof text, "Q %.2f  %s %.2f", last_.q_mean,
                  c_.algorithm == "iql" ? "V loss" : "gap",
                  c_.algorithm == "iql" ? last_.value_loss : last_.cql_gap);
    return text;
  }

  // Flown as `select` flies the saved policy: a head keeps the vehicle until another is worth
  // the margin more, each head's action valued as the vehicle would apply it.
  EvalResult evaluate() override {
    std::vector<std::int64_t> flying;
    ActorCritic& model = algorithm_->model();
    return evaluate_decision(
        [&](const torch::Tensor& obs, const AppliedActions& applied) {
          return model.switch_greedy(obs, &flying, c_.switch_margin, applied);
        },
        c_.validation_suite, c_.validation_episodes, reward_settings_from_json(data_.rewards),
        *c_.sac.observation, c_.sac.action_repeat);
  }

  void export_policy(const EvalResult& eval, double wall_seconds) override {
    nlohmann::json prov = provenance(eval, wall_seconds);
    ActorCritic& model = algorithm_->model();
    const std::string dir = (fs::path(out_) / "policy").string();
    if (c_.heads.empty()) {
      save_actor(model.policy(), c_.sac, prov, dir);
      if (c_.algorithm != "bc") save_critics(model.critics(), dir);
      return;
    }
    std::vector<Actor*> heads;
    for (int k = 0; k < model.heads(); ++k)
      heads.push_back(&model.policy(k));
    save_switching_policy(heads, model.critics(), c_.sac, prov, c_.switch_margin, dir);
  }

  void save(const fs::path& dir, nlohmann::json& state) const override {
    algorithm_->save(dir.string());
    state["updates"] = progress();
    state["rng"] = rng_.state();
    state["dataset_transitions"] = data_.transitions;
    state["reward"] = data_.rewards;
    state["heads"] = c_.heads;
    state["algorithm"] = c_.algorithm;
  }

  void load(const fs::path& dir, const nlohmann::json& state) override {
    require_same(state, "dataset_transitions", nlohmann::json(data_.transitions),
                 dataset_path_ + ": a dataset of other transitions");
    require_same(state, "reward", data_.rewards,
                 "dataset.collision_penalty must be the one it was trained with");
    require_same(state, "heads", nlohmann::json(c_.heads),
                 "heads must be the ones it was trained with");
    // Format 1 named no algorithm: its runs were cql or iql, told apart by IQL's value network.
    const std::string trained =
        state.value("algorithm", fs::exists(dir / "value.pt") ? "iql" : "cql");
    require_same({{"algorithm", trained}}, "algorithm", c_.algorithm,
                 "the algorithm must be the one it was trained with");
    algorithm_->load(dir.string());
    algorithm_->set_updates(state_count(state, "updates"));
    rng_.set_state(state.at("rng"));
  }

 private:
  static void require_same(const nlohmann::json& state, const char* key, const nlohmann::json& ours,
                           const std::string& why) {
    if (!state.contains(key))
      throw std::runtime_error(std::string("no '") + key +
                               "' (a checkpoint written before it was recorded cannot resume)");
    if (state.at(key) != ours)
      throw std::runtime_error(std::string(key) + " " + ours.dump() +
                               ", but the checkpoint was trained with " + state.at(key).dump() +
                               " (" + why + ")");
  }

  nlohmann::json provenance(const EvalResult& eval, double wall_seconds) const {
    nlohmann::json prov = run_provenance(eval, wall_seconds);
    prov.update({{"algorithm", c_.algorithm},
                 {"config", c_.source},
                 {"seed", c_.seed},
                 {"command", command_line_},
                 {"dataset", dataset_path_},
                 {"dataset_handling", c_.dataset.to_json()},
                 {"dataset_command", data_.metadata.value("command", "")},
                 {"dataset_merge_command", data_.metadata.value("merge_command", "")},
                 {"dataset_transitions", data_.transitions},
                 {"updates", progress()}});
    prov[c_.algorithm] = algorithm_->settings();
    if (!c_.clone_sources.empty()) prov["clone_sources"] = c_.clone_sources;
    if (!c_.heads.empty()) {
      prov["heads"] = c_.heads;
      prov["switch_margin"] = c_.switch_margin;
    }
    return prov;
  }

  std::string dataset_path_, command_line_, out_;
  OfflineData data_;
  const TrainOfflineConfig c_;  // as given, the networks reading the dataset's layout
  std::unique_ptr<Algorithm> algorithm_;
  sim::Rng rng_;
  UpdateStats last_;
};

}  // namespace

TrainResult train_offline(const TrainOfflineConfig& c, const std::string& dataset_path,
                          const std::string& out_dir, Start start,
                          const std::string& command_line) {
  OfflineTask task(c, dataset_path, out_dir, command_line);
  TrainResult r = run_training(task, {1000, c.eval_every, c.checkpoint_every}, out_dir, start);
  r.updates = task.progress();
  return r;
}

}  // namespace auvnav::learning
