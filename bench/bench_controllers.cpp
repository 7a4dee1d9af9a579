// Controller compute per step (the paper reports 2.8 ms a step for its PID-APF, in Python) and
// whole-mission throughput: world, controller, vehicle and recording together.
#include <memory>

#include <benchmark/benchmark.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>

namespace {

using namespace auvnav;

const missions::Mission& scene() {
  static const missions::Mission m =
      missions::load_mission(AUVNAV_EXAMPLES_DIR "/missions/fig10_dynamic.yaml");
  return m;
}

// Whole missions through the episode loop, recording every step: steps per second, and the time
// spent inside act() per step (timed by the loop itself around each call).
void BM_MissionThroughput(benchmark::State& state, const char* name) {
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  auto controller = registry.create(name, {});
  auto vehicle = std::make_shared<const sim::Remus100>();
  const maps::WorldMap world(scene().world);
  double steps = 0, act_seconds = 0;
  for (auto _ : state) {
    const missions::EpisodeResult r = missions::run_episode(scene(), *controller, vehicle, world);
    steps += r.summary.steps;
    act_seconds += r.summary.controller_seconds;
  }
  state.counters["steps_per_s"] = benchmark::Counter(steps, benchmark::Counter::kIsRate);
  state.counters["act_us_per_step"] = 1e6 * act_seconds / steps;
  state.counters["paper_pid_apf_us"] = 2800.0;
}
BENCHMARK_CAPTURE(BM_MissionThroughput, los_pid, "los_pid")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MissionThroughput, pid_apf, "pid_apf")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
