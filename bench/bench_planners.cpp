// OMPL planning in the paper's scenes: time to a first solution and to the simplified path, path
// length relative to the straight line and minimum clearance beside them; and one validity check.
#include <algorithm>
#include <memory>

#include <benchmark/benchmark.h>

#include <auvnav/missions/mission.hpp>
#include <auvnav/planners/planner.hpp>

namespace {

using namespace auvnav;

void BM_PlanLegs(benchmark::State& state, const char* file, const char* planner) {
  const missions::Mission m =
      missions::load_mission(std::string(AUVNAV_EXAMPLES_DIR "/missions/") + file);
  const maps::WorldMap world(m.world);
  std::vector<double> first, total;
  double ratio = 0, clearance = 1e9;
  int plans = 0, exact = 0;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    planners::OmplPlannerSettings s;
    s.planner = planner;
    s.seed = seed++;
    auto p = planners::make_ompl_planner(world, s);
    sim::Vec3 a = m.start.position;
    for (const missions::MissionTarget& t : m.targets) {
      const planners::PlanResult r = p->plan({a, t.target.position, 1.0});
      ++plans;
      if (r.ok()) {
        ++exact;
        first.push_back(r.first_solution_time);
        total.push_back(r.planning_time + r.simplify_time);
        ratio += r.length / (t.target.position - a).norm();
        clearance = std::min(clearance, r.min_clearance);
      }
      a = t.target.position;
    }
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  state.counters["first_solution_ms_median"] = 1e3 * median(first);
  state.counters["simplified_ms_median"] = 1e3 * median(total);
  state.counters["path_over_straight"] = exact ? ratio / exact : 0.0;
  state.counters["min_clearance_m"] = clearance;
  state.counters["exact_fraction"] = plans ? static_cast<double>(exact) / plans : 0.0;
}
BENCHMARK_CAPTURE(BM_PlanLegs, fig08_RRTConnect, "fig08_six_static.yaml", "RRTConnect")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PlanLegs, fig09_RRTConnect, "fig09_nine_static.yaml", "RRTConnect")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PlanLegs, fig13a_RRTConnect, "fig13_multi_target_a.yaml", "RRTConnect")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_PlanLegs, fig13b_RRTConnect, "fig13_multi_target_b.yaml", "RRTConnect")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

// One validity check of the vehicle's ball, the planner's inner loop.
void BM_ValidityCheck(benchmark::State& state) {
  const missions::Mission m =
      missions::load_mission(AUVNAV_EXAMPLES_DIR "/missions/fig09_nine_static.yaml");
  const maps::WorldMap world(m.world);
  sim::Rng rng(3);
  std::vector<sim::Vec3> pts;
  for (int i = 0; i < 256; ++i)
    pts.emplace_back(rng.uniform(-30, 30), rng.uniform(-30, 30), rng.uniform(-30, 30));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(world.is_valid(pts[i++ % pts.size()], planners::planning_radius(1.0)));
}
BENCHMARK(BM_ValidityCheck);

}  // namespace

BENCHMARK_MAIN();
