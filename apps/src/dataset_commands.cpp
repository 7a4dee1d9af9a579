#include "dataset_commands.hpp"

#include <chrono>
#include <cstdio>

#include <auvnav/learning/collect.hpp>
#include <auvnav/learning/train_sac.hpp>

#include "all_controllers.hpp"

namespace auvnav::apps {

void add_dataset_commands(CLI::App& app, CollectOptions& c, DatasetOptions& d) {
  auto* collect = app.add_subcommand(
      "collect", "Fly controllers over a suite and log every step as an offline dataset (HDF5)");
  collect->add_option("--suite", c.suite, "Suite file (docs/mission-format.md)")->required();
  collect->add_option("--controllers", c.controllers, "Controllers, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  collect->add_option("--plugin", c.plugins, "Shared library registering more controllers");
  collect->add_option("--episodes", c.episodes, "Tasks 0..N-1, each flown by every controller");
  collect->add_option("--seed", c.seed, "Suite seed (default: the suite's)");
  collect->add_option("--threads", c.threads, "Parallel episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  collect->add_option("--shard", c.shard, "K/N: fly tasks t with t % N == K")
      ->capture_default_str();
  collect->add_option("--reward", c.reward, "Config file whose reward: section to use");
  collect->add_option("--out", c.out, "Dataset file (.h5, D4RL layout)")->required();

  auto* dataset = app.add_subcommand("dataset", "Inspect or merge offline datasets");
  dataset->require_subcommand(1);
  auto* info = dataset->add_subcommand("info", "Episodes, steps, success and return per source");
  info->add_option("file", d.inputs, "Dataset file(s)")->required();
  auto* merge = dataset->add_subcommand("merge", "Merge shards or several collections");
  merge->add_option("files", d.inputs, "Dataset files")->required();
  merge->add_option("--out", d.out, "Merged dataset file")->required();
}

namespace {

void print_info(const std::string& path, const learning::Dataset& d) {
  std::printf("%s: %zu episodes, %zu transitions, layout %s v%d\n", path.c_str(), d.episodes.size(),
              d.size(), learning::kPaperLayout.name, learning::kPaperLayout.version);
  std::printf("  %-16s %9s %10s %9s %12s\n", "source", "episodes", "steps", "success",
              "mean return");
  for (const learning::SourceSummary& s : learning::summarize_dataset(d)) {
    std::printf("  %-16s %9ld %10ld %8.1f%% %12.2f\n", s.source.c_str(), s.episodes, s.steps,
                s.episodes
                    ? 100.0 * static_cast<double>(s.successes) / static_cast<double>(s.episodes)
                    : 0.0,
                s.mean_return);
  }
}

int run_collect(const CollectOptions& o, const std::string& command_line) {
  missions::ScenarioFamily suite = missions::load_suite(o.suite);
  if (o.seed >= 0) suite.seed = static_cast<std::uint64_t>(o.seed);
  learning::CollectSettings s;
  s.controllers = o.controllers;
  s.episodes = o.episodes > 0 ? o.episodes : suite.episodes;
  s.threads = o.threads;
  s.shard = missions::parse_shard(o.shard, "--shard");
  if (!o.reward.empty()) s.reward = learning::load_reward_config(o.reward);
  learning::set_compute_threads(1);  // one LibTorch thread per episode thread
  const controllers::Registry registry = all_controllers(o.plugins);
  for (const std::string& name : s.controllers)
    registry.create(name, {});  // fail before flying
  const auto t0 = std::chrono::steady_clock::now();
  const learning::Dataset d = learning::collect_dataset(
      suite, s, [&](const std::string& name) { return registry.create(name, {}); },
      {{"suite", o.suite}, {"command", command_line}, {"reward_config", o.reward}});
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  learning::write_dataset(o.out, d);
  std::printf("collected %zu transitions in %.1f s (%.0f steps/s, %d threads)\n", d.size(), wall,
              static_cast<double>(d.size()) / wall, s.threads);
  print_info(o.out, d);
  if (const auto& skipped = d.metadata.at("skipped_episodes"); !skipped.empty())
    std::printf("skipped %zu episodes that ended before their first step: %s\n", skipped.size(),
                skipped.dump().c_str());
  return 0;
}

}  // namespace

int run_dataset_commands(const CLI::App& app, const CollectOptions& c, const DatasetOptions& d,
                         const std::string& command_line) {
  if (app.got_subcommand("collect")) return run_collect(c, command_line);
  const CLI::App* dataset = app.get_subcommand("dataset");
  if (!dataset->parsed()) return -1;
  if (dataset->got_subcommand("info")) {
    for (const std::string& path : d.inputs)
      print_info(path, learning::read_dataset(path));
    return 0;
  }
  std::vector<learning::Dataset> parts;
  for (const std::string& path : d.inputs)
    parts.push_back(learning::read_dataset(path));
  learning::Dataset merged = learning::merge_datasets(parts, d.inputs);
  merged.metadata["merge_command"] = command_line;
  learning::write_dataset(d.out, merged);
  print_info(d.out, merged);
  return 0;
}

}  // namespace auvnav::apps
