#include "compare_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>
#include <unistd.h>

#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/results.hpp>
#include <auvnav/sim/data_files.hpp>
#include <auvnav/sim/files.hpp>

#include "all_controllers.hpp"
#include "build_commit.hpp"
#include "cli_checks.hpp"
#include "report_command.hpp"
#include "scene.hpp"
#include "tracks.hpp"

namespace auvnav::apps {

void add_compare_command(CLI::App& app, CompareOptions& o) {
  auto* c = app.add_subcommand("compare",
                               "Fly several controllers over the same seeded missions "
                               "of a suite and compare them");
  auto* suite = c->add_option("--suite", o.suite, "Suite file (docs/mission-format.md)");
  auto* files = c->add_option("--missions", o.missions,
                              "Mission files or folders of them (*.yaml), each file one task, "
                              "instead of a suite");
  suite->excludes(files);
  files->excludes(suite);
  c->add_option("--controllers", o.controllers,
                "Controllers, comma separated (parameters: name:key=value:...)")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--plugin", o.plugins, "Shared library registering more controllers (repeatable)");
  c->add_option("--episodes", o.episodes, "Tasks 0..N-1 (default: the suite's count)")
      ->check(task_count());
  c->add_option("--seed", o.seed, "Suite seed (default: the suite's)")
      ->check(seed_value())
      ->excludes(files);
  c->add_option("--threads", o.threads, "Parallel episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  c->add_option("--shard", o.shard, "K/N: fly tasks t with t % N == K")->capture_default_str();
  c->add_option("--parts", o.parts,
                "Fly in N parts (default: one per MPI rank), each written to OUT/parts/ and "
                "merged into OUT's tables when all are done")
      ->check(CLI::Range(1, 100000));
  c->add_flag("--resume", o.resume, "Keep the parts in OUT/parts/ that an earlier run completed");
  c->add_option("--out", o.out, "Folder for episodes.csv, summary.csv, summary.json")
      ->capture_default_str();
  c->add_flag("--plots", o.plots,
              "Draw the figures when done (implies --trajectories 0 unless given)");
  c->add_option_function<std::string>(
       "--trajectories",
       [&o](const std::string& v) {
         if (v == "all") {
           o.all_tracks = true;
           return;
         }
         char* end = nullptr;
         const long k = std::strtol(v.c_str(), &end, 10);
         if (v.empty() || *end != '\0' || k < 0 || k >= kMaxTasks)
           throw CLI::ValidationError("--trajectories", "'" + v + "': expected a task number 0-" +
                                                            std::to_string(kMaxTasks - 1) +
                                                            " or all");
         o.trajectory_task = static_cast<int>(k);
       },
       "Also record task K of every controller (trajectories/, CSV) for the figures, or all: "
       "every task's flights, compactly, in tracks/ for auvnav report")
      ->type_name("K|all");
  c->add_flag("--report", o.report,
              "Write OUT/report.html when done (auvnav report; implies --trajectories all)");
}

namespace {

// A controller spec as a file name: '%' and '/' percent-encoded (a spec may name a folder, e.g.
// select:model=models/x), which Python's urllib.parse.unquote reads back.
std::string file_name_of(const std::string& spec) {
  std::string out;
  for (const char ch : spec)
    out += ch == '%' ? std::string("%25") : ch == '/' ? std::string("%2F") : std::string(1, ch);
  return out;
}

void record_task(const missions::ScenarioFamily& suite, int task,
                 const std::vector<std::string>& names, const controllers::Registry& registry,
                 const std::string& dir) {
  const TaskFlights t = fly_task(suite, task, names, registry);
  std::filesystem::create_directories(dir);
  for (std::size_t k = 0; k < names.size(); ++k)
    sim::write_file_atomically(std::filesystem::path(dir) / (file_name_of(names[k]) + ".csv"),
                               missions::trajectory_csv(t.flights[k]));
  write_scene(std::filesystem::path(dir) / "scene.json", t.mission, t.longest);
}

}  // namespace

namespace {

struct CompareJob {
  missions::ScenarioFamily suite;
  missions::CompareSettings settings;
  controllers::Registry registry;
};

// The tables, the trajectories of one task and the figures of a finished comparison.
int finish_comparison(const CompareOptions& o, const CompareJob& job,
                      const std::vector<missions::EpisodeRecord>& records, double wall,
                      const std::string& how) {
  const missions::CompareSettings& s = job.settings;
  missions::ScenarioFamily counted = job.suite;
  counted.episodes = s.episodes;
  std::printf("%s: the straight line to the target is blocked in %d of %d tasks\n",
              job.suite.name.c_str(), missions::count_blocked_lines(counted), s.episodes);
  std::printf("%s, %d tasks, seed %llu: %zu episodes in %.1f s (%.1f episodes/s, %s)\n",
              job.suite.name.c_str(), s.episodes, static_cast<unsigned long long>(job.suite.seed),
              records.size(), wall, static_cast<double>(records.size()) / wall, how.c_str());
  std::fputs(
      missions::comparison_table(missions::summarize(records, s.controllers),
                                 missions::paired_wins(records, s.controllers), s.controllers)
          .c_str(),
      stdout);
  std::printf("wrote %s/episodes.csv, summary.csv, summary.json, comparison.log\n", o.out.c_str());
  const int record = o.trajectory_task >= 0 ? o.trajectory_task : (o.plots ? 0 : -1);
  if (record >= 0) {
    record_task(job.suite, record, s.controllers, job.registry, o.out + "/trajectories");
    std::printf("recorded task %d of every controller in %s/trajectories\n", record, o.out.c_str());
  }
  if (o.all_tracks || o.report) {
    record_tracks(job.suite, s.controllers, job.registry, records, s.threads, o.out + "/tracks");
    std::printf("recorded every task of every controller in %s/tracks\n", o.out.c_str());
  }
  if (o.report) {
    const int status = run_report_command({o.out, o.out + "/report.html"});
    if (status != 0) return status;
  }
  if (o.plots) return run_plot_command(o.out);
  return 0;
}

// Where a comparison ran: the host's name, its CPU model, its hardware threads, and when.
nlohmann::json machine_json() {
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
  std::string cpu = "unknown";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  const std::time_t now = std::time(nullptr);
  char utc[32];
  std::strftime(utc, sizeof utc, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return {{"host", host},
          {"cpu", cpu},
          {"hardware_threads", std::thread::hardware_concurrency()},
          {"finished", utc}};
}

nlohmann::json describe(const CompareOptions& o, const CompareJob& job, const std::string& shard,
                        double wall, const std::string& command_line) {
  missions::ScenarioFamily counted = job.suite;
  counted.episodes = job.settings.episodes;
  return {{"suite", o.suite.empty() ? job.suite.source : o.suite},
          {"seed", job.suite.seed},
          {"episodes", job.settings.episodes},
          {"straight_line_blocked", missions::count_blocked_lines(counted)},
          {"shard", shard},
          {"threads", job.settings.threads},
          {"wall_seconds", wall},
          {"command", command_line},
          {"commit", AUVNAV_BUILD_COMMIT},
          {"machine", machine_json()}};
}

std::vector<missions::EpisodeRecord> fly(const CompareJob& job,
                                         const missions::CompareSettings& s) {
  return missions::run_comparison(
      job.suite, s, [&](const std::string& name) { return job.registry.create_from_spec(name); });
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Parts spread over the ranks, each a complete results folder in OUT/parts/ with a complete.json
// written last; rank 0 merges them (merge_comparisons) into OUT's tables, as one process would.
int compare_in_parts(const CompareOptions& o, const CompareJob& job, const ProcessGroup& group,
                     const std::string& command_line) {
  namespace fs = std::filesystem;
  if (job.settings.shard.count > 1)
    throw std::runtime_error("--shard: not with --parts or MPI, which shard the work themselves");
  const int n = o.parts > 0 ? o.parts : group.size();
  const fs::path dir = fs::path(o.out) / "parts";
  const auto part_dir = [&](int k) { return dir / part_name(k, n); };
  // What a part must match to be kept by --resume: the same comparison, the same split.
  const auto identity = [&](int k) {
    return nlohmann::json{{"suite", o.suite.empty() ? job.suite.source : o.suite},
                          {"seed", job.suite.seed},
                          {"episodes", job.settings.episodes},
                          {"controllers", job.settings.controllers},
                          {"part", {k, n}}};
  };
  const auto is_complete = [&](int k) {
    std::ifstream in(part_dir(k) / "complete.json");
    if (!in) return false;
    try {
      return nlohmann::json::parse(in) == identity(k);
    } catch (const nlohmann::json::exception&) {
      return false;  // a marker is written atomically; anything else is not ours
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const bool complete = run_parts(
      group, n, o.resume, is_complete,
      [&](int k) {
        fs::remove(part_dir(k) / "complete.json");  // incomplete until the tables are in
        missions::CompareSettings s = job.settings;
        s.shard = {k, n};
        const auto t = std::chrono::steady_clock::now();
        const auto records = fly(job, s);
        missions::write_comparison(part_dir(k).string(), records, s.controllers,
                                   describe(o, job, std::to_string(k) + "/" + std::to_string(n),
                                            seconds_since(t), command_line));
        sim::write_file_atomically(part_dir(k) / "complete.json", identity(k).dump() + "\n");
        std::printf("[rank %d] %s: %zu episodes\n", group.rank(), part_dir(k).c_str(),
                    records.size());
        std::fflush(stdout);
      },
      "compare", dir.string());
  const double wall = group.max(seconds_since(t0));
  if (!complete) return 1;
  if (group.rank() != 0) return 0;
  const auto t1 = std::chrono::steady_clock::now();
  std::vector<std::string> dirs;
  for (int k = 0; k < n; ++k)
    dirs.push_back(part_dir(k).string());
  std::vector<std::string> controllers;
  nlohmann::json about;
  const auto records = missions::merge_comparisons(dirs, controllers, about);
  about = describe(o, job, "0/1", wall, command_line);
  about["ranks"] = group.size();
  about["parts"] = n;
  missions::write_comparison(o.out, records, controllers, about);
  fs::remove_all(dir);
  std::printf("merged %d parts in %.2f s\n", n, seconds_since(t1));
  return finish_comparison(o, job, records, wall,
                           std::to_string(group.size()) + " ranks x " +
                               std::to_string(job.settings.threads) + " threads, " +
                               std::to_string(n) + " parts");
}

}  // namespace

int run_compare_command(const CompareOptions& o, const std::string& command_line,
                        const ProcessGroup& group) {
  if (o.suite.empty() == o.missions.empty())
    throw std::runtime_error("compare: give --suite FILE or --missions FILES_OR_FOLDERS");
  CompareJob job{
      o.missions.empty() ? missions::load_suite(o.suite) : missions::suite_of_missions(o.missions),
      {},
      all_controllers(o.plugins)};
  if (o.episodes > job.suite.episodes && !job.suite.missions.empty())
    throw std::runtime_error("--episodes " + std::to_string(o.episodes) + ": only " +
                             std::to_string(job.suite.episodes) + " mission files given");
  if (o.seed >= 0) job.suite.seed = static_cast<std::uint64_t>(o.seed);
  missions::CompareSettings& s = job.settings;
  s.controllers = o.controllers;
  s.episodes = o.episodes > 0 ? o.episodes : job.suite.episodes;
  s.threads = o.threads;
  s.shard = task_shard(o.shard, s.episodes);
  require_distinct(s.controllers);
  if (o.trajectory_task >= s.episodes)
    throw std::runtime_error("--trajectories " + std::to_string(o.trajectory_task) + ": task " +
                             std::to_string(o.trajectory_task) + " is not one of the " +
                             std::to_string(s.episodes) + " compared");
  for (const std::string& name : s.controllers)
    job.registry.create_from_spec(name);  // fail before flying
  if (o.parts > 0 || o.resume || group.size() > 1)
    return compare_in_parts(o, job, group, command_line);
  const auto t0 = std::chrono::steady_clock::now();
  const auto records = fly(job, s);
  const double wall = seconds_since(t0);
  missions::write_comparison(o.out, records, s.controllers,
                             describe(o, job, o.shard, wall, command_line));
  return finish_comparison(o, job, records, wall, std::to_string(s.threads) + " threads");
}

void add_merge_command(CLI::App& app, MergeOptions& o) {
  auto* m = app.add_subcommand(
      "compare-merge", "Merge the results of compare --shard K/N runs into one run's tables");
  m->add_option("parts", o.parts, "Results folders of the shards")->required();
  m->add_option("--out", o.out, "Folder for the merged results")->capture_default_str();
}

int run_merge_command(const MergeOptions& o, const std::string& command_line) {
  std::vector<std::string> controllers;
  nlohmann::json about;
  const auto records = missions::merge_comparisons(o.parts, controllers, about);
  about["merge_command"] = command_line;
  missions::write_comparison(o.out, records, controllers, about);
  std::fputs(missions::comparison_table(missions::summarize(records, controllers),
                                        missions::paired_wins(records, controllers), controllers)
                 .c_str(),
             stdout);
  std::printf("merged %zu episodes from %zu parts into %s\n", records.size(), o.parts.size(),
              o.out.c_str());
  return 0;
}

void add_plot_command(CLI::App& app, std::string& dir) {
  auto* p = app.add_subcommand(
      "plot",
      "Draw the figures of an auvnav run folder, a compare results folder or a training run");
  p->add_option("dir", dir,
                "--out of auvnav run (trajectory.csv), of auvnav compare, or of "
                "train-sac/train-cql")
      ->required();
}

int run_plot_command(const std::string& dir) {
  // A training run (train.csv) gets its curves, a flown mission (trajectory.csv) its track over
  // the scene, a comparison its tables' figures.
  namespace fs = std::filesystem;
  const fs::path d(dir);
  const std::optional<fs::path> found = sim::find_data_file("plot/plot_compare.py");
  if (!found) {
    std::string looked;
    for (const fs::path& f : sim::data_folders())
      looked += (looked.empty() ? "" : ", ") + f.string();
    std::fprintf(stderr,
                 "auvnav plot: no data folder holds the plotting scripts plot/*.py (data folders: "
                 "%s; see docs/controllers.md, \"Where models and data are found\")\n",
                 looked.empty() ? "none found" : looked.c_str());
    return 6;
  }
  const std::string scripts = found->parent_path().string() + "/";
  std::string cmd;
  if (fs::exists(d / "train.csv"))
    cmd = "/usr/bin/python3 '" + scripts + "plot_training.py' '" + dir + "'";
  else if (fs::exists(d / "trajectory.csv"))
    cmd = "/usr/bin/python3 '" + scripts + "plot_trajectory.py' '" +
          (d / "trajectory.csv").string() + "'";
  else
    cmd = "/usr/bin/python3 '" + scripts + "plot_compare.py' '" + dir + "'";
  std::fflush(stdout);  // our lines first, then the plotting script's
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? 0 : 6;
}

}  // namespace auvnav::apps
