#include "learning_commands.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/policies/torchscript.hpp>
#include <auvnav/learning/training/evaluation.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/learning/training/online.hpp>

#include "cli_checks.hpp"

namespace auvnav::apps {

namespace {

const char* const kOfflineCommands[] = {"train-offline", "train-cql", "train-iql", "train-bc"};

void add_overrides(CLI::App* cmd, TrainOptions& o) {
  cmd->add_option("--out", o.out, "Folder for checkpoints, curves and the policy")->required();
  cmd->add_flag("--resume", o.resume, "Continue from the newest checkpoint in --out");
  cmd->add_option("--seed", o.seed, "The run's seed, in place of the config's")
      ->check(seed_value());
  cmd->add_option("--set", o.sets,
                  "Change a config key, KEY.PATH=VALUE (YAML value; repeatable), e.g. "
                  "--set sac.actor_lr=3e-4");
}

learning::Start start_of(const TrainOptions& o) {
  return o.resume ? learning::Start::kFromCheckpoint : learning::Start::kAfresh;
}

learning::ConfigOverrides overrides_of(const TrainOptions& o) {
  learning::ConfigOverrides x;
  if (o.seed >= 0) x.seed = static_cast<std::uint64_t>(o.seed);
  x.sets = o.sets;
  return x;
}

}  // namespace

void add_learning_commands(CLI::App& app, TrainOptions& t, TrainOfflineOptions& q, ExportOptions& x,
                           EvaluateOptions& e) {
  auto* exp = app.add_subcommand(
      "export", "Write a policy as TorchScript (observation -> action), for Python's torch.jit");
  exp->add_option("model", x.model,
                  "Policy folder (actor.json, actor.pt), or a switching policy (actor.json with "
                  "\"heads\", select.json, head-K/, critics.pt)")
      ->required();
  exp->add_option("--out", x.out, "TorchScript file (default: MODEL/policy.ts.pt)");
  exp->footer(
      "An actor exports as forward(obs [B, 30]) -> action [B, 3]; one call is one decision, the\n"
      "caller holds the action for the module's action_repeat steps.\n"
      "A switching policy (e.g. models/cql_heads) exports as one module that chooses as\n"
      "select:model=MODEL does: forward(obs [B, 30]) -> action [B, 3] keeps the head flying in\n"
      "attribute `head` between calls (call reset() before each episode); decide(obs,\n"
      "previous_head [B], -1 for none) -> (action, head, values [B, heads]) is the same choice\n"
      "without state; proposals(obs) gives every head's action. The caller holds each action\n"
      "for action_repeat steps (docs/learning.md, \"A switching policy as TorchScript\").");
  auto* train = app.add_subcommand("train-sac", "Train a SAC policy online over a scenario family");
  train->add_option("config", t.config, "Training config (YAML, docs/learning.md)")->required();
  add_overrides(train, t);
  for (const char* name : kOfflineCommands) {
    const std::string algorithm = std::string(name).substr(6);  // after "train-"
    auto* cmd = app.add_subcommand(
        name, algorithm == "offline"
                  ? "Train a policy offline from a dataset (--algorithm cql, iql or bc)"
                  : "Train a policy offline from a dataset with " + algorithm +
                        " (train-offline --algorithm " + algorithm + ")");
    cmd->add_option("--dataset", q.dataset, "Dataset file (auvnav collect, D4RL layout)")
        ->required();
    cmd->add_option("--config", q.config,
                    "Training config (YAML; default: Table 2, CQL's beta 5, docs/learning.md)");
    if (algorithm == "offline")
      cmd->add_option("--algorithm", q.algorithm,
                      "cql (the paper's), iql or bc (default: the config's, else cql)")
          ->check(CLI::IsMember({"cql", "iql", "bc"}));
    add_overrides(cmd, q);
  }
  auto* eval = app.add_subcommand("evaluate", "Fly a trained policy greedily over a suite");
  eval->add_option("model", e.model, "Policy folder (actor.json, actor.pt)")->required();
  eval->add_option("--suite", e.suite, "Suite file")->required();
  eval->add_option("--episodes", e.episodes, "Missions 0..N-1 of the suite")
      ->capture_default_str()
      ->check(task_count());
}

int run_train_sac(const TrainOptions& o, const std::string& command_line) {
  const learning::TrainSacConfig config =
      learning::load_train_sac_config(o.config, overrides_of(o));
  const learning::TrainResult r = learning::train_sac(config, o.out, start_of(o), command_line);
  std::printf(
      "train-sac: %ld env steps, %ld updates, %ld episodes in %.0f s%s; validation success "
      "%.1f %%, collisions %.1f %%; policy in %s/policy\n",
      r.env_steps, r.updates, r.episodes, r.wall_seconds,
      r.interrupted ? " (interrupted, checkpoint saved)" : "", 100 * r.validation_success,
      100 * r.validation_collision, o.out.c_str());
  return 0;
}

bool got_offline_command(const CLI::App& app) {
  for (const char* name : kOfflineCommands)
    if (app.got_subcommand(name)) return true;
  return false;
}

int run_train_offline(CLI::App& app, TrainOfflineOptions& o, const std::string& command_line) {
  for (const char* name : kOfflineCommands)
    if (app.got_subcommand(name) && std::string(name) != "train-offline")
      o.algorithm = std::string(name).substr(6);
  const learning::TrainOfflineConfig config =
      learning::load_train_offline_config(o.config, o.algorithm, overrides_of(o));
  const learning::TrainResult r =
      learning::train_offline(config, o.dataset, o.out, start_of(o), command_line);
  std::printf(
      "train-%s: %ld updates in %.0f s%s; validation success %.1f %%, collisions %.1f %%; "
      "policy in %s/policy\n",
      config.algorithm.c_str(), r.updates, r.wall_seconds,
      r.interrupted ? " (interrupted, checkpoint saved)" : "", 100 * r.validation_success,
      100 * r.validation_collision, o.out.c_str());
  return 0;
}

namespace {

// Refuses an --out that would replace a file of the policy folder being exported (its actor.pt,
// critics.pt or a head's): the module is written, the folder it came from is lost.
void refuse_overwriting_the_folder(const std::string& model, const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(out, ec);
  const std::string module_suffix = ".ts.pt";
  for (const auto& entry : fs::recursive_directory_iterator(model, ec)) {
    const std::string name = entry.path().filename().string();
    const bool a_module =
        name.size() >= module_suffix.size() &&
        name.compare(name.size() - module_suffix.size(), module_suffix.size(), module_suffix) == 0;
    if (!entry.is_regular_file() || a_module) continue;
    if (fs::weakly_canonical(entry.path(), ec) == target)
      throw std::runtime_error("--out " + out + ": is " + entry.path().string() +
                               ", a file of the policy folder being exported; write the module "
                               "elsewhere (default " +
                               model + "/policy.ts.pt)");
  }
}

}  // namespace

int run_export(const ExportOptions& o) {
  const std::string out = o.out.empty() ? o.model + "/policy.ts.pt" : o.out;
  refuse_overwriting_the_folder(o.model, out);
  const learning::ObservationLayout& layout = learning::policy_layout(o.model);
  if (learning::is_switching_policy(o.model)) {
    std::ifstream in(o.model + "/actor.json");
    const nlohmann::json meta = nlohmann::json::parse(in);
    learning::export_switching_torchscript(o.model, {{"source", o.model}, {"actor", meta}}, out);
    std::printf(
        "wrote %s: a switch of %s heads, as select:model=%s chooses: observation [B, %d] (%s "
        "v%d) -> action [B, %d] in [-1, 1], the head kept between calls (reset() before each "
        "episode); decide(obs, previous_head) -> (action, head, values) without state; one call "
        "a decision, held for %d steps\n",
        out.c_str(), meta.at("heads").dump().c_str(), o.model.c_str(), layout.width, layout.name,
        layout.version, learning::kActionWidth, learning::load_action_repeat(o.model));
    return 0;
  }
  learning::Actor actor = learning::load_actor(o.model);
  std::ifstream in(o.model + "/actor.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  learning::export_torchscript(actor, layout, learning::load_action_repeat(o.model),
                               {{"source", o.model}, {"actor", meta}}, out);
  std::printf("wrote %s: observation [B, %d] (%s v%d) -> action [B, %d] in [-1, 1]\n", out.c_str(),
              layout.width, layout.name, layout.version, learning::kActionWidth);
  return 0;
}

int run_evaluate(const EvaluateOptions& o) {
  learning::Actor actor = learning::load_actor(o.model);
  const learning::EvalResult r =
      learning::evaluate_policy(actor, o.suite, o.episodes, {}, learning::policy_layout(o.model),
                                learning::load_action_repeat(o.model));
  std::printf(
      "%s on %s (%d missions): success %d, collisions %d, timeouts %d, mean path %.1f m, "
      "mean min clearance %.2f m\n",
      o.model.c_str(), o.suite.c_str(), r.episodes, r.successes, r.collisions, r.timeouts,
      r.mean_path_length, r.mean_min_clearance);
  return 0;
}

}  // namespace auvnav::apps
