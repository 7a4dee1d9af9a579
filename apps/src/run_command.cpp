#include "run_command.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/results.hpp>
#include <auvnav/missions/scenario.hpp>

#include "all_controllers.hpp"
#include "scene.hpp"

namespace auvnav::apps {

void add_run_command(CLI::App& app, RunOptions& o) {
  auto* run = app.add_subcommand("run",
                                 "Fly a mission file: targets in order, until success, "
                                 "collision, timeout or divergence");
  run->add_option(
         "mission", o.mission,
         "Mission file (YAML, docs/mission-format.md), or SUITE.yaml#K for task K of a suite")
      ->required();
  run->add_option("--controller", o.controller,
                  "Controller, instead of the mission's (name or name:key=value:...)");
  run->add_option("--plugin", o.plugins,
                  "Shared library registering more controllers (repeatable)");
  run->add_option("--out", o.out,
                  "Folder for trajectory.csv, summary.json and scene.json (auvnav plot DIR draws "
                  "them)");
  run->add_flag("--quiet", o.quiet, "Print nothing but errors");
}

int run_mission_command(const RunOptions& o) {
  missions::Mission mission = missions::load_mission_or_task(o.mission);
  std::vector<std::string> plugins = o.plugins;
  if (!mission.controller.plugin.empty()) plugins.push_back(mission.controller.plugin);
  const controllers::Registry registry = all_controllers(plugins);

  controllers::Parameters params = mission.controller.parameters;
  std::string name = mission.controller.name;
  if (!o.controller.empty()) {
    controllers::ControllerSpec spec = controllers::parse_controller_spec(o.controller);
    // The mission's parameters belong to its own controller; the spec's are added to them.
    if (spec.name != name) params = {};
    name = spec.name;
    for (const auto& [key, value] : spec.parameters.values())
      params.set(key, value);
  }
  const std::string spec = controllers::format_controller_spec({name, params});
  std::unique_ptr<controllers::Controller> controller = registry.create(name, params);

  auto vehicle = std::make_shared<const sim::Remus100>();
  const maps::WorldMap world(mission.world);
  missions::check_mission_geometry(mission, world, vehicle->parameters());
  const missions::EpisodeResult result =
      missions::run_episode(mission, *controller, vehicle, world);

  const std::string out = o.out.empty() ? "out/run/" + mission.name : o.out;
  missions::write_episode(out, result, mission, spec);
  write_scene(std::filesystem::path(out) / "scene.json", mission, result.summary.sim_time);
  const missions::EpisodeSummary& s = result.summary;
  if (!o.quiet) {
    std::printf("%s with %s: %s (%s)\n", mission.name.c_str(), spec.c_str(),
                missions::to_string(s.status), s.detail.c_str());
    std::printf(
        "  targets %d/%d, min clearance %.2f m, path %.1f m (%.2f x straight), %d steps, "
        "%.1f s simulated, %.1f us/step in the controller\n",
        s.targets_reached, s.target_count, s.min_clearance, s.path_length,
        s.straight_line > 0 ? s.path_length / s.straight_line : 0.0, s.steps, s.sim_time,
        s.steps ? 1e6 * s.controller_seconds / s.steps : 0.0);
    std::printf("  wrote %s/trajectory.csv, summary.json and scene.json\n", out.c_str());
  }
  return s.status == missions::EpisodeStatus::success ? 0 : 4;
}

}  // namespace auvnav::apps
