// SAC update (B 256, 4 x 128 actor and twin critics) and batch-1 actor inference in auvnav's
// LibTorch code, beside the same work in Debian's PyTorch (bench/reference/sac_update.py) at the
// same thread count, in the same invocation; and environment steps per second without learning.
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>
#include <nlohmann/json.hpp>

#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/greedy_policy.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/learning/training/training.hpp>
#include <auvnav/missions/scenario.hpp>

#include "nn/batch_shards.hpp"
#include "nn/critic_pass.hpp"

namespace {

using namespace auvnav;

// A batch of 256 random transitions (the update's cost does not depend on the values).
learning::Batch random_batch(sim::Rng& rng) {
  learning::ReplayBuffer replay(4096);
  learning::Observation o(learning::kPaperObservationWidth), n(learning::kPaperObservationWidth);
  for (int i = 0; i < 4096; ++i) {
    for (float& x : o)
      x = static_cast<float>(rng.normal());
    for (float& x : n)
      x = static_cast<float>(rng.normal());
    const learning::Action a{static_cast<float>(rng.uniform(-1, 1)), 0.f, 0.f};
    replay.add(o.data(), a.data(), 0.f, n.data(), false);
  }
  return replay.sample(256, rng);
}

// Args: threads, bf16, batch shards (SacConfig::batch_shards: with 2, each thread takes half
// the batch's rows; with 1, LibTorch's own threads share each operation).
void BM_SacUpdate(benchmark::State& state) {
  learning::SacConfig sac;
  sac.bfloat16 = state.range(1) != 0;
  sac.batch_shards = static_cast<int>(state.range(2));
  if (sac.bfloat16 && !learning::cpu_has_bf16_matmul()) {
    state.SkipWithError("no bfloat16 matrix instructions on this CPU");
    return;
  }
  learning::Sac agent(sac, 1);
  learning::use_threads(agent.model(), static_cast<int>(state.range(0)));
  sim::Rng rng(1);
  const learning::Batch batch = random_batch(rng);
  for (auto _ : state)
    benchmark::DoNotOptimize(agent.update(batch, rng));
  state.counters["updates_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // The matrix arithmetic, B = 256 rows, in units of one network's forward pass: each twin's
  // target pass (1), its online pass and backward (3), its pass at the policy's action and the
  // backward to that action (2); the actor at s' (1), at s and its backward (3).
  const double critic = 2.0 * (33 * 128 + 3 * 128 * 128 + 128),
               actor = 2.0 * (30 * 128 + 3 * 128 * 128 + 128 * 6);
  const double flop = 256.0 * (2.0 * 6.0 * critic + 4.0 * actor);
  state.counters["GFLOP"] = flop / 1e9;
  state.counters["GFLOP_per_s"] = benchmark::Counter(
      flop * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SacUpdate)
    ->Args({1, 0, 1})
    ->Args({2, 0, 1})
    ->Args({1, 0, 2})
    ->Args({2, 0, 2})
    ->Args({1, 1, 1})
    ->ArgNames({"threads", "bf16", "shards"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// One CQL(H) update: the SAC update plus the conservative penalty over `k` uniform, pi(s) and
// pi(s') actions per state, float32 or (where the CPU has bfloat16 matrix instructions) with
// the critics' passes in bfloat16. GFLOP/s from the critics' arithmetic as a plain
// implementation does it (forward and backward of both twins over B (1 + 3k) rows), which is
// nearly all of it; sharing the state half of the first layer saves a little of that.
void BM_CqlUpdate(benchmark::State& state) {
  learning::CqlConfig cql;
  cql.sampled_actions = static_cast<int>(state.range(1));
  learning::SacConfig sac;
  sac.bfloat16 = state.range(2) != 0;
  sac.batch_shards = static_cast<int>(state.range(3));
  if (sac.bfloat16 && !learning::cpu_has_bf16_matmul()) {
    state.SkipWithError("no bfloat16 matrix instructions on this CPU");
    return;
  }
  learning::Cql agent(sac, cql, 1);
  learning::use_threads(agent.model(), static_cast<int>(state.range(0)));
  sim::Rng rng(1);
  const learning::Batch batch = random_batch(rng);
  for (auto _ : state)
    benchmark::DoNotOptimize(agent.update(batch, rng));
  const double per_row = 2.0 * (33 * 128 + 3 * 128 * 128 + 128);  // FLOP, one member forward
  const double rows = 256.0 * (1.0 + 3.0 * static_cast<double>(state.range(1)));
  const double flop = 3.0 * 2.0 * rows * per_row;  // forward + backward (2x), two twins
  state.counters["GFLOP"] = flop / 1e9;
  state.counters["GFLOP_per_s"] = benchmark::Counter(
      flop * static_cast<double>(state.iterations()) / 1e9, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CqlUpdate)
    ->Args({1, 10, 0, 1})
    ->Args({2, 10, 0, 1})
    ->Args({1, 10, 0, 2})
    ->Args({2, 10, 0, 2})
    ->Args({1, 10, 1, 1})
    ->Args({1, 5, 0, 1})
    ->Args({1, 5, 1, 1})
    ->ArgNames({"threads", "sampled", "bf16", "shards"})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond)
    ->MinTime(3.0);

// The machine's limit at the critics' shapes, in the same run: (7936 x 128) x (128 x 128), in
// float32 and in bfloat16. With two threads each multiplies its own matrices (LibTorch's own
// threads single), as the two batch shards of an update do: the two cores' joint rate.
void BM_PeakMatmul(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  learning::set_compute_threads(1);
  const auto dtype = state.range(1) ? torch::kBFloat16 : torch::kFloat;
  struct Product {
    torch::Tensor a, b, c;
  };
  std::vector<Product> products;
  for (int t = 0; t < threads; ++t)
    products.push_back({torch::randn({7936, 128}).to(dtype), torch::randn({128, 128}).to(dtype),
                        torch::empty({7936, 128}, dtype)});
  const auto multiply = [](Product& p) { torch::mm_out(p.c, p.a, p.b); };
  learning::BatchShards pool(threads);  // the update's own persistent threads
  pool.set_threads(threads);
  for (auto _ : state)
    pool.run([&](int k) { multiply(products[static_cast<std::size_t>(k)]); });
  state.counters["GFLOP_per_s"] = benchmark::Counter(
      2.0 * 7936 * 128 * 128 * threads * static_cast<double>(state.iterations()) / 1e9,
      benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PeakMatmul)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->ArgNames({"threads", "bf16"})
    ->UseRealTime()
    ->Unit(benchmark::kMicrosecond);

void BM_ActorInferenceBatch1(benchmark::State& state) {
  learning::set_compute_threads(1);
  learning::Actor actor(learning::kPaperObservationWidth, learning::kActionWidth, 128, 4);
  torch::NoGradGuard guard;
  const torch::Tensor obs = torch::randn({1, learning::kPaperObservationWidth});
  for (auto _ : state)
    benchmark::DoNotOptimize(actor->greedy(obs));
}
BENCHMARK(BM_ActorInferenceBatch1)->Unit(benchmark::kMicrosecond);

// What the sac, cql and policy controllers run each decision: the same actor, by plain
// matrix-vector products (learning/greedy_policy.hpp).
void BM_GreedyPolicyBatch1(benchmark::State& state) {
  learning::Actor actor(learning::kPaperObservationWidth, learning::kActionWidth, 128, 4);
  learning::GreedyPolicy policy(actor);
  learning::Observation o(learning::kPaperObservationWidth);
  for (std::size_t i = 0; i < o.size(); ++i)
    o[i] = 0.1f * static_cast<float>(i);
  for (auto _ : state)
    benchmark::DoNotOptimize(policy.act(o));
}
BENCHMARK(BM_GreedyPolicyBatch1)->Unit(benchmark::kMicrosecond);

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

// PyTorch's figures, printed beside ours: as a user runs it, and with the allocator settings
// that keep_freed_memory_for_reuse gives our process (glibc tunables), so that the comparison
// shows what is the allocator and what is the code.
void report_pytorch_reference() {
  const std::string same_allocator =
      "GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold="
      "1073741824 ";
  for (const auto& [threads, cql] : {std::pair{1, 0}, {2, 0}, {1, 10}, {2, 10}}) {
    for (const bool tuned : {false, true}) {
      const std::string cmd = (tuned ? same_allocator : "") +
                              "OMP_WAIT_POLICY=PASSIVE /usr/bin/python3 " AUVNAV_BENCH_DIR
                              "/reference/sac_update.py --threads " +
                              std::to_string(threads) + " --cql " + std::to_string(cql) +
                              (cql ? " --updates 30" : "") + " 2>&1";
      FILE* p = ::popen(cmd.c_str(), "r");
      std::string out;
      char buf[512];
      while (p && std::fgets(buf, sizeof buf, p))
        out += buf;
      const int rc = p ? ::pclose(p) : -1;
      try {
        const nlohmann::json j = nlohmann::json::parse(out.substr(out.rfind('{')));
        std::printf(
            "PyTorch %s reference, %d thread(s), %s: %s update %.2f ms, batch-1 inference "
            "%.1f us\n",
            j.at("torch").get<std::string>().c_str(), threads,
            tuned ? "our allocator settings" : "default allocator",
            cql ? "CQL(H) (10 sampled actions of each kind)" : "SAC",
            j.at("update_ms").get<double>(), j.at("inference_us").get<double>());
      } catch (const std::exception&) {
        std::printf(
            "PyTorch reference unavailable (exit %d): install python3-torch (scripts/bench.sh "
            "does)\n",
            rc);
        return;
      }
    }
  }
}

}  // namespace

// The console's report, keeping each run's GFLOP/s by name for the shares printed after it.
class SharesReporter : public benchmark::ConsoleReporter {
 public:
  // Coloured on a terminal only, as the library's own console report.
  SharesReporter() : ConsoleReporter(::isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (const auto it = r.counters.find("GFLOP_per_s"); it != r.counters.end())
        rates_[r.benchmark_name()] = it->second.value;
      if (!r.error_occurred) times_[r.benchmark_name()] = r.GetAdjustedRealTime();
    }
  }
  // Both cores on one update: two threads over two batch shards against the one-thread update
  // (one shard, as every shipped model trained), and LibTorch's own two threads beside them.
  void print_two_thread_speedups() const {
    for (const auto& [name, one, two, torch_two, split_one] :
         {std::tuple{"SAC", "BM_SacUpdate/threads:1/bf16:0/shards:1",
                     "BM_SacUpdate/threads:2/bf16:0/shards:2",
                     "BM_SacUpdate/threads:2/bf16:0/shards:1",
                     "BM_SacUpdate/threads:1/bf16:0/shards:2"},
          std::tuple{"CQL(H), 10 sampled", "BM_CqlUpdate/threads:1/sampled:10/bf16:0/shards:1",
                     "BM_CqlUpdate/threads:2/sampled:10/bf16:0/shards:2",
                     "BM_CqlUpdate/threads:2/sampled:10/bf16:0/shards:1",
                     "BM_CqlUpdate/threads:1/sampled:10/bf16:0/shards:2"}}) {
      const double t1 = time_of(one), t2 = time_of(two);
      if (t1 <= 0 || t2 <= 0) continue;
      std::printf(
          "%s update: one thread %.2f ms, two threads over two shards %.2f ms: %.2fx faster "
          "(goal >= 1.5x); LibTorch's own two threads %.2f ms; two shards on one thread %.2f "
          "ms\n",
          name, t1, t2, t1 / t2, time_of(torch_two), time_of(split_one));
    }
  }
  // Each float32 update's arithmetic rate as a share of the float32 matmul peak at its thread
  // count, measured in this run.
  void print_shares() const {
    for (const auto& [name, rate] : rates_) {
      if (name.find("Update") == std::string::npos || name.find("bf16:0") == std::string::npos)
        continue;
      const bool two = name.find("threads:2") != std::string::npos;
      const std::string peak_name =
          std::string("BM_PeakMatmul/threads:") + (two ? "2" : "1") + "/bf16:0";
      const auto peak = rates_.lower_bound(peak_name);
      if (peak == rates_.end() || peak->first.rfind(peak_name, 0) != 0 || peak->second <= 0)
        continue;
      std::printf("%s: %.1f GFLOP/s, %.0f %% of the %d-thread float32 matmul peak (%.1f GFLOP/s)\n",
                  name.c_str(), rate, 100 * rate / peak->second, two ? 2 : 1, peak->second);
    }
  }

 private:
  double time_of(const std::string& name) const {
    const auto it = times_.lower_bound(name);
    return it != times_.end() && it->first.rfind(name, 0) == 0 ? it->second : 0.0;
  }
  std::map<std::string, double> rates_, times_;
};

int main(int argc, char** argv) {
  auvnav::learning::keep_freed_memory_for_reuse();  // as the auvnav trainer runs
  benchmark::Initialize(&argc, argv);
  SharesReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.print_shares();
  reporter.print_two_thread_speedups();
  benchmark::Shutdown();
  report_pytorch_reference();
  return 0;
}
