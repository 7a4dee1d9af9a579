#include "dataset_commands.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>

#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/sim/files.hpp>

#include "all_controllers.hpp"
#include "cli_checks.hpp"

namespace auvnav::apps {

void add_dataset_commands(CLI::App& app, CollectOptions& c, DatasetOptions& d) {
  auto* collect = app.add_subcommand(
      "collect", "Fly controllers over a suite and log every step as an offline dataset (HDF5)");
  collect->add_option("--suite", c.suite, "Suite file (docs/mission-format.md)")->required();
  collect
      ->add_option("--controllers", c.controllers,
                   "Controllers, comma separated (parameters: name:key=value:...)")
      ->delimiter(',')
      ->capture_default_str();
  collect->add_option("--plugin", c.plugins, "Shared library registering more controllers");
  collect->add_option("--episodes", c.episodes, "Tasks 0..N-1, each flown by every controller")
      ->check(task_count());
  collect->add_option("--seed", c.seed, "Suite seed (default: the suite's)")->check(seed_value());
  collect->add_option("--threads", c.threads, "Parallel episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  collect->add_option("--shard", c.shard, "K/N: fly tasks t with t % N == K")
      ->capture_default_str();
  collect
      ->add_option("--parts", c.parts,
                   "Fly in N parts (default: one per MPI rank), each written to OUT.parts/ "
                   "and merged into OUT when all are done")
      ->check(CLI::Range(1, 100000));
  collect->add_flag("--resume", c.resume,
                    "Keep the parts in OUT.parts/ that an earlier run completed");
  collect->add_option("--reward", c.reward, "Config file whose reward: section to use");
  collect->add_option("--observation", c.observation,
                      "Observation layout of the transitions: auvnav-paper (default) or "
                      "auvnav-sonar (docs/learning.md)");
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
              d.size(), d.layout->name, d.layout->version);
  const std::vector<learning::SourceSummary> sources = learning::summarize_dataset(d);
  int width = 16;  // the source column fits the longest spec ("sac:explore=true:seed=1")
  for (const learning::SourceSummary& s : sources)
    width = std::max(width, static_cast<int>(s.source.size()));
  std::printf("  %-*s %9s %10s %9s %12s\n", width, "source", "episodes", "steps", "success",
              "mean return");
  for (const learning::SourceSummary& s : sources) {
    std::printf("  %-*s %9ld %10ld %8.1f%% %12.2f\n", width, s.source.c_str(), s.episodes, s.steps,
                s.episodes
                    ? 100.0 * static_cast<double>(s.successes) / static_cast<double>(s.episodes)
                    : 0.0,
                s.mean_return);
  }
}

struct CollectJob {
  missions::ScenarioFamily suite;
  learning::CollectSettings settings;
  controllers::Registry registry;
  nlohmann::json about;
};

CollectJob prepare_collect(const CollectOptions& o, const std::string& command_line) {
  CollectJob job{missions::load_suite(o.suite), {}, all_controllers(o.plugins), {}};
  if (o.seed >= 0) job.suite.seed = static_cast<std::uint64_t>(o.seed);
  learning::CollectSettings& s = job.settings;
  s.controllers = o.controllers;
  s.episodes = o.episodes > 0 ? o.episodes : job.suite.episodes;
  s.threads = o.threads;
  s.shard = task_shard(o.shard, s.episodes);
  require_distinct(s.controllers);
  if (!o.reward.empty()) s.reward = learning::load_reward_config(o.reward);
  s.layout = &learning::observation_layout(o.observation, "--observation");
  learning::set_compute_threads(1);  // one LibTorch thread per episode thread
  for (const std::string& name : s.controllers)
    job.registry.create_from_spec(name);  // fail before flying
  job.about = {{"suite", o.suite}, {"command", command_line}, {"reward_config", o.reward}};
  return job;
}

learning::Dataset fly(const CollectJob& job, const learning::CollectSettings& s) {
  return learning::collect_dataset(
      job.suite, s, [&](const std::string& name) { return job.registry.create_from_spec(name); },
      job.about);
}

void report(const std::string& path, const learning::Dataset& d) {
  print_info(path, d);
  const auto& skipped = d.metadata.at("skipped_episodes");
  if (skipped.empty()) return;
  // Tasks, not episodes: every controller skips the same ones. A few on the terminal, all in
  // the file.
  constexpr std::size_t kShown = 8;
  std::set<long> tasks;
  for (const auto& e : skipped)
    tasks.insert(e.at("task").get<long>());
  std::string listed;
  std::size_t shown = 0;
  for (auto t = tasks.begin(); t != tasks.end() && shown < kShown; ++t, ++shown)
    listed += (listed.empty() ? "" : ", ") + std::to_string(*t);
  if (tasks.size() > kShown) listed += " and " + std::to_string(tasks.size() - kShown) + " more";
  std::printf(
      "skipped %zu episodes that ended before their first step, on %zu tasks (%s); all are "
      "listed in the file's skipped_episodes metadata\n",
      skipped.size(), tasks.size(), listed.c_str());
}

// Whether `path` is a complete part k of n of this very collection (not one of another suite,
// seed, controller set or reward): only then may --resume keep it.
bool is_part_of(const std::string& path, const CollectJob& job, int k, int n) {
  if (!std::filesystem::exists(path)) return false;
  try {
    const nlohmann::json m = learning::read_dataset(path).metadata;
    const learning::CollectSettings& s = job.settings;
    return m.value("shard", nlohmann::json()) == nlohmann::json{k, n} &&
           m.value("suite", "") == job.about.at("suite") &&
           m.value("seed", 0ULL) == job.suite.seed &&
           m.value("controllers", nlohmann::json()) == nlohmann::json(s.controllers) &&
           m.value("episodes", 0) == s.episodes &&
           m.value("reward", nlohmann::json()) == learning::to_json(s.reward);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvnav: %s is not a complete part (%s): flying it again\n", path.c_str(),
                 e.what());
    return false;
  }
}

// Parts spread over the ranks, each written atomically to OUT.parts/, then merged by rank 0 into
// OUT: the same transitions as one process flying everything (merge_datasets of shards).
int collect_in_parts(const CollectOptions& o, const CollectJob& job, const ProcessGroup& group) {
  namespace fs = std::filesystem;
  if (job.settings.shard.count > 1)
    throw std::runtime_error("--shard: not with --parts or MPI, which shard the work themselves");
  const int n = o.parts > 0 ? o.parts : group.size();
  const fs::path dir = o.out + ".parts";
  const auto part_path = [&](int k) { return (dir / (part_name(k, n) + ".h5")).string(); };
  if (group.rank() == 0) {
    fs::create_directories(dir);
    for (const auto& entry : fs::directory_iterator(dir))  // a killed writer's leftovers
      if (entry.path().filename().string().find(".tmp.") != std::string::npos)
        fs::remove(entry.path());
  }
  group.barrier();
  const auto t0 = std::chrono::steady_clock::now();
  const bool complete = run_parts(
      group, n, o.resume, [&](int k) { return is_part_of(part_path(k), job, k, n); },
      [&](int k) {
        learning::CollectSettings s = job.settings;
        s.shard = {k, n};
        s.progress = false;
        const learning::Dataset d = fly(job, s);
        learning::write_dataset(part_path(k), d);
        std::printf("[rank %d] %s: %zu transitions\n", group.rank(), part_path(k).c_str(),
                    d.size());
        std::fflush(stdout);
      },
      "collect", dir.string());
  const double fly_wall =
      group.max(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!complete) return 1;
  if (group.rank() != 0) return 0;
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<learning::Dataset> parts;
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) {
    names.push_back(part_path(k));
    parts.push_back(learning::read_dataset(names.back()));
  }
  learning::Dataset merged = learning::merge_datasets(parts, names);
  merged.metadata.erase("merged_from");  // the parts are removed below
  merged.metadata["ranks"] = group.size();
  merged.metadata["parts"] = n;
  learning::write_dataset(o.out, merged);
  const double merge_wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  fs::remove_all(dir);
  std::printf(
      "collected %zu transitions in %.1f s (%.0f steps/s, %d ranks x %d threads, %d "
      "parts); merged in %.2f s\n",
      merged.size(), fly_wall, static_cast<double>(merged.size()) / fly_wall, group.size(),
      job.settings.threads, n, merge_wall);
  report(o.out, merged);
  return 0;
}

int run_collect(const CollectOptions& o, const std::string& command_line,
                const ProcessGroup& group) {
  sim::check_replaceable(o.out);  // before the flying, not after it
  const CollectJob job = prepare_collect(o, command_line);
  if (o.parts > 0 || o.resume || group.size() > 1) return collect_in_parts(o, job, group);
  const auto t0 = std::chrono::steady_clock::now();
  const learning::Dataset d = fly(job, job.settings);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  learning::write_dataset(o.out, d);
  std::printf("collected %zu transitions in %.1f s (%.0f steps/s, %d threads)\n", d.size(), wall,
              static_cast<double>(d.size()) / wall, job.settings.threads);
  report(o.out, d);
  return 0;
}

}  // namespace

int run_dataset_commands(const CLI::App& app, const CollectOptions& c, const DatasetOptions& d,
                         const std::string& command_line, const ProcessGroup& group) {
  if (app.got_subcommand("collect")) return run_collect(c, command_line, group);
  const CLI::App* dataset = app.get_subcommand("dataset");
  if (!dataset->parsed()) return -1;
  // Reading and merging files is one process's work: under an MPI launcher (a job script that
  // runs every line on every rank) only rank 0 does it, else each rank printed the table and
  // each wrote the merged file.
  if (group.rank() != 0) return 0;
  if (dataset->got_subcommand("info")) {
    for (const std::string& path : d.inputs)
      print_info(path, learning::read_dataset(path));
    return 0;
  }
  // One file named twice (a.h5 a.h5, or by two paths) would double its episodes.
  for (std::size_t i = 0; i < d.inputs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (std::filesystem::equivalent(d.inputs[i], d.inputs[j], ec))
        throw std::runtime_error("dataset merge: " + d.inputs[i] + " and " + d.inputs[j] +
                                 " are the same file: expected each collection once");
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
