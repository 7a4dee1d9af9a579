// `auvnav train-sac` and `auvnav evaluate`.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct TrainOptions {
  std::string config, out;
  bool resume = false;
};

struct TrainCqlOptions {
  std::string config, dataset, out;
  bool resume = false;
};

struct ExportOptions {
  std::string model, out;
};

struct EvaluateOptions {
  std::string model, suite;
  int episodes = 100;
};

void add_learning_commands(CLI::App& app, TrainOptions& train, TrainCqlOptions& cql,
                           ExportOptions& export_options, EvaluateOptions& evaluate);
int run_export(const ExportOptions& o);
int run_train_cql(const TrainCqlOptions& o, const std::string& command_line);
int run_train_sac(const TrainOptions& o, const std::string& command_line);
int run_evaluate(const EvaluateOptions& o);

}  // namespace auvnav::apps
