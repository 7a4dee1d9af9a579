// The learning commands: `auvnav train-sac`, `train-offline` (and its shorthands train-cql,
// train-iql, train-bc), `evaluate` and `export`.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

// What every training command takes: the config, its overrides, the output folder, --resume.
struct TrainOptions {
  std::string config, out;
  bool resume = false;
  std::vector<std::string> sets;
  long long seed = -1;  // -1: the config's
};

struct TrainOfflineOptions : TrainOptions {
  std::string dataset, algorithm;  // algorithm "": the config's
};

struct ExportOptions {
  std::string model, out;
};

struct EvaluateOptions {
  std::string model, suite;
  int episodes = 100;
};

void add_learning_commands(CLI::App& app, TrainOptions& train, TrainOfflineOptions& offline,
                           ExportOptions& export_options, EvaluateOptions& evaluate);
int run_export(const ExportOptions& o);
// train-offline, train-cql, train-iql or train-bc, whichever was parsed.
int run_train_offline(CLI::App& app, TrainOfflineOptions& o, const std::string& command_line);
// Whether one of the offline training commands was parsed.
bool got_offline_command(const CLI::App& app);
int run_train_sac(const TrainOptions& o, const std::string& command_line);
int run_evaluate(const EvaluateOptions& o);

}  // namespace auvnav::apps
