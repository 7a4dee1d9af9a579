#include "compare_command.hpp"

#include <chrono>
#include <cstdio>

#include <auvnav/learning/policy_controller.hpp>
#include <auvnav/missions/compare.hpp>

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
}

int run_compare_command(const CompareOptions& o, const std::string& command_line) {
  missions::ScenarioFamily suite = missions::load_suite(o.suite);
  if (o.seed >= 0) suite.seed = static_cast<std::uint64_t>(o.seed);
  missions::CompareSettings s;
  s.controllers = o.controllers;
  s.episodes = o.episodes > 0 ? o.episodes : suite.episodes;
  s.threads = o.threads;
  if (std::sscanf(o.shard.c_str(), "%d/%d", &s.shard.index, &s.shard.count) != 2 ||
      s.shard.count < 1 || s.shard.index < 0 || s.shard.index >= s.shard.count) {
    throw std::runtime_error("--shard " + o.shard + ": expected K/N with 0 <= K < N");
  }
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  learning::register_learning_controllers(registry);
  for (const std::string& lib : o.plugins)
    registry.load_plugin(lib);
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
  return 0;
}

}  // namespace auvnav::apps
