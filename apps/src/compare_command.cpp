#include "compare_command.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/results.hpp>
#include <auvnav/sim/files.hpp>

#include "all_controllers.hpp"

namespace auvnav::apps {

void add_compare_command(CLI::App& app, CompareOptions& o) {
  auto* c = app.add_subcommand("compare",
                               "Fly several controllers over the same seeded missions "
                               "of a suite and compare them");
  c->add_option("--suite", o.suite, "Suite file (docs/mission-format.md)")->required();
  c->add_option("--controllers", o.controllers, "Controllers, comma separated")
      ->delimiter(',')
      ->capture_default_str();
  c->add_option("--plugin", o.plugins, "Shared library registering more controllers (repeatable)");
  c->add_option("--episodes", o.episodes, "Tasks 0..N-1 (default: the suite's count)");
  c->add_option("--seed", o.seed, "Suite seed (default: the suite's)");
  c->add_option("--threads", o.threads, "Parallel episodes")
      ->capture_default_str()
      ->check(CLI::Range(1, 256));
  c->add_option("--shard", o.shard, "K/N: fly tasks t with t % N == K")->capture_default_str();
  c->add_option("--out", o.out, "Folder for episodes.csv, summary.csv, summary.json")
      ->capture_default_str();
  c->add_flag("--plots", o.plots,
              "Draw the figures when done (implies --trajectories 0 unless given)");
  c->add_option("--trajectories", o.trajectory_task,
                "Also record task K of every controller (trajectories/) for the figures");
}

namespace {

// The scene of one task as JSON, for the trajectory figure: start, targets, static spheres and
// the tracks of the moving ones.
nlohmann::json scene_json(const missions::Mission& m) {
  nlohmann::json j;
  j["start"] = {m.start.position.x(), m.start.position.y(), m.start.position.z()};
  for (const auto& t : m.targets)
    j["targets"].push_back({t.target.position.x(), t.target.position.y(), t.target.position.z()});
  j["spheres"] = nlohmann::json::array();
  for (const maps::Shape& s : m.world.shapes) {
    if (const auto* sp = std::get_if<maps::Sphere>(&s))
      j["spheres"].push_back({sp->center.x(), sp->center.y(), sp->center.z(), sp->radius});
  }
  j["moving"] = nlohmann::json::array();
  for (const maps::MovingSphere& ms : m.world.moving) {
    if (const auto* tr = dynamic_cast<const maps::BackAndForth*>(ms.motion.get())) {
      j["moving"].push_back(
          {{"a", {tr->a().x(), tr->a().y(), tr->a().z()}},
           {"b", {tr->b().x(), tr->b().y(), tr->b().z()}},
           {"radius", ms.radius},
           {"start",
            {ms.motion->position(0).x(), ms.motion->position(0).y(), ms.motion->position(0).z()}}});
    }
  }
  return j;
}

void record_task(const missions::ScenarioFamily& suite, int task,
                 const std::vector<std::string>& names, const controllers::Registry& registry,
                 const std::string& dir) {
  const missions::Mission m = missions::generate_mission(suite, task);
  const maps::WorldMap world(m.world);
  auto vehicle = std::make_shared<const sim::Remus100>();
  std::filesystem::create_directories(dir);
  sim::write_file_atomically(std::filesystem::path(dir) / "scene.json",
                             scene_json(m).dump(1) + "\n");
  for (const std::string& name : names) {
    auto c = registry.create(name, {});
    const missions::EpisodeResult r = missions::run_episode(m, *c, vehicle, world);
    sim::write_file_atomically(std::filesystem::path(dir) / (name + ".csv"),
                               missions::trajectory_csv(r));
  }
}

}  // namespace

int run_compare_command(const CompareOptions& o, const std::string& command_line) {
  missions::ScenarioFamily suite = missions::load_suite(o.suite);
  if (o.seed >= 0) suite.seed = static_cast<std::uint64_t>(o.seed);
  missions::CompareSettings s;
  s.controllers = o.controllers;
  s.episodes = o.episodes > 0 ? o.episodes : suite.episodes;
  s.threads = o.threads;
  s.shard = missions::parse_shard(o.shard, "--shard");
  const controllers::Registry registry = all_controllers(o.plugins);
  for (const std::string& name : s.controllers)
    registry.create(name, {});  // fail before flying
  const auto t0 = std::chrono::steady_clock::now();
  const auto records = missions::run_comparison(
      suite, s, [&](const std::string& name) { return registry.create(name, {}); });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const nlohmann::json about = {{"suite", o.suite},
                                {"seed", suite.seed},
                                {"episodes", s.episodes},
                                {"straight_line_blocked", missions::count_blocked_lines([&] {
                                   missions::ScenarioFamily f = suite;
                                   f.episodes = s.episodes;
                                   return f;
                                 }())},
                                {"shard", o.shard},
                                {"threads", s.threads},
                                {"wall_seconds", wall},
                                {"command", command_line}};
  missions::write_comparison(o.out, records, s.controllers, about);
  const auto stats = missions::summarize(records, s.controllers);
  missions::ScenarioFamily counted = suite;
  counted.episodes = s.episodes;
  const int blocked = missions::count_blocked_lines(counted);
  std::printf("%s: the straight line to the target is blocked in %d of %d tasks\n",
              suite.name.c_str(), blocked, s.episodes);
  std::printf("%s, %d tasks, seed %llu: %zu episodes in %.1f s (%.1f episodes/s, %d threads)\n",
              suite.name.c_str(), s.episodes, static_cast<unsigned long long>(suite.seed),
              records.size(), wall, static_cast<double>(records.size()) / wall, s.threads);
  std::fputs(missions::comparison_table(stats, missions::paired_wins(records, s.controllers),
                                        s.controllers)
                 .c_str(),
             stdout);
  std::printf("wrote %s/episodes.csv, summary.csv, summary.json\n", o.out.c_str());
  const int record = o.trajectory_task >= 0 ? o.trajectory_task : (o.plots ? 0 : -1);
  if (record >= 0) {
    record_task(suite, record, s.controllers, registry, o.out + "/trajectories");
    std::printf("recorded task %d of every controller in %s/trajectories\n", record, o.out.c_str());
  }
  if (o.plots) return run_plot_command(o.out);
  return 0;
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
      "plot", "Draw the figures of an auvnav compare results folder or of a training run");
  p->add_option("dir", dir, "Results folder of auvnav compare, or --out of train-sac/train-cql")
      ->required();
}

int run_plot_command(const std::string& dir) {
  // A training run (train.csv) gets its curves; a comparison its tables' figures.
  const bool training = std::filesystem::exists(std::filesystem::path(dir) / "train.csv");
  const std::string cmd = std::string("/usr/bin/python3 '" AUVNAV_SOURCE_DIR "/apps/plot/") +
                          (training ? "plot_training.py" : "plot_compare.py") + "' '" + dir + "'";
  std::fflush(stdout);  // our lines first, then the plotting script's
  const int rc = std::system(cmd.c_str());
  return rc == 0 ? 0 : 6;
}

}  // namespace auvnav::apps
