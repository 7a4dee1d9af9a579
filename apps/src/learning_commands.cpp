#include "learning_commands.hpp"

#include <cstdio>
#include <fstream>

#include <auvnav/learning/torchscript.hpp>
#include <auvnav/learning/train_cql.hpp>
#include <auvnav/learning/train_sac.hpp>

namespace auvnav::apps {

void add_learning_commands(CLI::App& app, TrainOptions& t, TrainCqlOptions& q, ExportOptions& x,
                           EvaluateOptions& e) {
  auto* exp = app.add_subcommand(
      "export", "Write a policy as TorchScript (observation -> action), for Python's torch.jit");
  exp->add_option("model", x.model, "Policy folder (actor.json, actor.pt)")->required();
  exp->add_option("--out", x.out, "TorchScript file (default: MODEL/policy.ts.pt)");
  auto* train = app.add_subcommand("train-sac", "Train a SAC policy online over a scenario family");
  train->add_option("config", t.config, "Training config (YAML, docs/learning.md)")->required();
  train->add_option("--out", t.out, "Folder for checkpoints, curves and the policy")->required();
  train->add_flag("--resume", t.resume, "Continue from the newest checkpoint in --out");
  auto* cql = app.add_subcommand("train-cql", "Train a CQL policy offline from a dataset");
  cql->add_option("--dataset", q.dataset, "Dataset file (auvnav collect, D4RL layout)")->required();
  cql->add_option("--config", q.config, "Training config (YAML; default: Table 2, beta 5)");
  cql->add_option("--out", q.out, "Folder for checkpoints, curves and the policy")->required();
  cql->add_flag("--resume", q.resume, "Continue from the newest checkpoint in --out");
  auto* eval = app.add_subcommand("evaluate", "Fly a trained policy greedily over a suite");
  eval->add_option("model", e.model, "Policy folder (actor.json, actor.pt)")->required();
  eval->add_option("--suite", e.suite, "Suite file")->required();
  eval->add_option("--episodes", e.episodes, "Missions 0..N-1 of the suite")->capture_default_str();
}

int run_train_sac(const TrainOptions& o, const std::string& command_line) {
  const learning::TrainSacConfig config = learning::load_train_sac_config(o.config);
  const learning::TrainResult r = learning::train_sac(config, o.out, o.resume, command_line);
  std::printf(
      "train-sac: %ld env steps, %ld updates, %ld episodes in %.0f s%s; validation success "
      "%.1f %%, collisions %.1f %%; policy in %s/policy\n",
      r.env_steps, r.updates, r.episodes, r.wall_seconds,
      r.interrupted ? " (interrupted, checkpoint saved)" : "", 100 * r.validation_success,
      100 * r.validation_collision, o.out.c_str());
  return 0;
}

int run_train_cql(const TrainCqlOptions& o, const std::string& command_line) {
  const learning::TrainCqlConfig config = learning::load_train_cql_config(o.config);
  const learning::TrainResult r =
      learning::train_cql(config, o.dataset, o.out, o.resume, command_line);
  std::printf(
      "train-cql: %ld updates in %.0f s%s; validation success %.1f %%, collisions %.1f %%; "
      "policy in %s/policy\n",
      r.updates, r.wall_seconds, r.interrupted ? " (interrupted, checkpoint saved)" : "",
      100 * r.validation_success, 100 * r.validation_collision, o.out.c_str());
  return 0;
}

int run_export(const ExportOptions& o) {
  learning::Actor actor = learning::load_actor(o.model);
  const std::string out = o.out.empty() ? o.model + "/policy.ts.pt" : o.out;
  std::ifstream in(o.model + "/actor.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  learning::export_torchscript(actor, learning::load_action_repeat(o.model),
                               {{"source", o.model}, {"actor", meta}}, out);
  std::printf("wrote %s: observation [B, %d] (%s v%d) -> action [B, %d] in [-1, 1]\n", out.c_str(),
              learning::kObservationWidth, learning::kPaperLayout.name,
              learning::kPaperLayout.version, learning::kActionWidth);
  return 0;
}

int run_evaluate(const EvaluateOptions& o) {
  learning::Actor actor = learning::load_actor(o.model);
  const learning::EvalResult r = learning::evaluate_policy(actor, o.suite, o.episodes, {},
                                                           learning::load_action_repeat(o.model));
  std::printf(
      "%s on %s (%d missions): success %d, collisions %d, timeouts %d, mean path %.1f m, "
      "mean min clearance %.2f m\n",
      o.model.c_str(), o.suite.c_str(), r.episodes, r.successes, r.collisions, r.timeouts,
      r.mean_path_length, r.mean_min_clearance);
  return 0;
}

}  // namespace auvnav::apps
