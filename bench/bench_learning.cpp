// SAC update (B 256, 4 x 128 actor and twin critics) and batch-1 actor inference in auvnav's
// LibTorch code, beside the same work in Debian's PyTorch (bench/reference/sac_update.py) at the
// same thread count, in the same invocation; and environment steps per second without learning.
#include <cstdio>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <auvnav/learning/environment.hpp>
#include <auvnav/learning/sac.hpp>
#include <auvnav/learning/train_sac.hpp>
#include <auvnav/missions/scenario.hpp>

namespace {

using namespace auvnav;

void BM_SacUpdate(benchmark::State& state) {
  learning::set_compute_threads(static_cast<int>(state.range(0)));
  learning::SacAgent agent({}, 1);
  learning::ReplayBuffer replay(4096);
  sim::Rng rng(1);
  learning::Observation o{}, n{};
  for (int i = 0; i < 4096; ++i) {
    for (float& x : o)
      x = static_cast<float>(rng.normal());
    for (float& x : n)
      x = static_cast<float>(rng.normal());
    const learning::Action a{static_cast<float>(rng.uniform(-1, 1)), 0.f, 0.f};
    replay.add(o.data(), a.data(), 0.f, n.data(), false);
  }
  const learning::Batch batch = replay.sample(256, rng);
  for (auto _ : state)
    benchmark::DoNotOptimize(agent.update(batch, rng));
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SacUpdate)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

void BM_ActorInferenceBatch1(benchmark::State& state) {
  learning::set_compute_threads(1);
  learning::Actor actor(learning::kObservationWidth, learning::kActionWidth, 128, 4);
  torch::NoGradGuard guard;
  const torch::Tensor obs = torch::randn({1, learning::kObservationWidth});
  for (auto _ : state)
    benchmark::DoNotOptimize(actor->greedy(obs));
}
BENCHMARK(BM_ActorInferenceBatch1)->Unit(benchmark::kMicrosecond);

// The world, six obstacles, observation and reward, no learning: what a data collector or the
// trainer's environments cost.
void BM_EnvironmentStep(benchmark::State& state) {
  const missions::ScenarioFamily family =
      missions::load_suite(AUVNAV_EXAMPLES_DIR "/suites/train.yaml");
  auto vehicle = std::make_shared<const sim::Remus100>();
  learning::Environment env(vehicle);
  int index = 0;
  env.reset(missions::generate_mission(family, index++));
  sim::Rng rng(2);
  for (auto _ : state) {
    const learning::Action a{static_cast<float>(rng.uniform(-1, 1)),
                             static_cast<float>(rng.uniform(-1, 1)),
                             static_cast<float>(rng.uniform(-1, 1))};
    const learning::EnvStep st = env.step(a);
    if (st.terminated || st.truncated) {
      state.PauseTiming();
      env.reset(missions::generate_mission(family, index++));
      state.ResumeTiming();
    }
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EnvironmentStep);

// PyTorch's figures, printed beside ours.
void report_pytorch_reference() {
  for (int threads : {1, 2}) {
    const std::string cmd = "OMP_WAIT_POLICY=PASSIVE /usr/bin/python3 " AUVNAV_BENCH_DIR
                            "/reference/sac_update.py --threads " +
                            std::to_string(threads) + " 2>&1";
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[512];
    while (p && std::fgets(buf, sizeof buf, p))
      out += buf;
    const int rc = p ? ::pclose(p) : -1;
    try {
      const nlohmann::json j = nlohmann::json::parse(out.substr(out.rfind('{')));
      std::printf(
          "PyTorch %s reference, %d thread(s): SAC update %.2f ms, batch-1 inference %.1f us\n",
          j.at("torch").get<std::string>().c_str(), threads, j.at("update_ms").get<double>(),
          j.at("inference_us").get<double>());
    } catch (const std::exception&) {
      std::printf(
          "PyTorch reference unavailable (exit %d): install python3-torch (scripts/bench.sh "
          "does)\n",
          rc);
      return;
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  report_pytorch_reference();
  return 0;
}
