#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <unistd.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <auvnav/planners/benchmark.hpp>
#include <auvnav/planners/planner.hpp>
#include <auvnav/sim/files.hpp>

#include "ompl_setup.hpp"

namespace auvnav::planners {

namespace {

// OMPL writes its version into the log from a macro Debian's build leaves empty, and
// ompl_benchmark_statistics keeps an experiment name's last word: the log is written with the
// library's version and a name without spaces.
void write_log(ompl::tools::Benchmark& bench, const std::string& path) {
  const std::string draft = path + ".draft";
  if (!bench.saveResultsToFile(draft.c_str()))
    throw std::runtime_error(path + ": cannot write the benchmark log");
  std::ifstream in(draft);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  std::filesystem::remove(draft);
  const std::string first = "OMPL version ";
  if (text.rfind(first, 0) == 0) {
    const std::size_t end = text.find('\n');
    text.replace(0, end, first + ompl_version());
  }
  sim::write_file_atomically(path, text);
}

// The progress line of run_ompl_benchmark on a terminal (stderr), as compare's: runs done of
// all, their rate, the time left, the experiment; nothing when stderr is not a terminal.
class Progress {
 public:
  explicit Progress(std::size_t total) : total_(total), tty_(::isatty(STDERR_FILENO) == 1) {}
  ~Progress() {
    if (tty_ && shown_) std::fprintf(stderr, "\n");
  }
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void experiment(std::size_t e, std::size_t count, const std::string& name) {
    what_ = "experiment " + std::to_string(e + 1) + "/" + std::to_string(count) + ": " + name;
    show(true);
  }
  void run_done() {
    ++done_;
    show(done_ == total_);
  }

 private:
  void show(bool now) {
    using clock = std::chrono::steady_clock;
    const auto t = clock::now();
    if (!tty_ || (!now && t - last_ < std::chrono::milliseconds(250))) return;
    last_ = t, shown_ = true;
    const double secs = std::chrono::duration<double>(t - start_).count();
    const double rate = static_cast<double>(done_) / std::max(secs, 1e-9);
    char eta[32] = "-";
    if (done_ > 0)
      std::snprintf(eta, sizeof eta, "%.0f s", static_cast<double>(total_ - done_) / rate);
    std::fprintf(stderr, "\r[plan --benchmark] %zu/%zu runs  %.1f runs/s  ETA %s  %s   ", done_,
                 total_, rate, eta, what_.c_str());
    std::fflush(stderr);
  }

  std::size_t total_, done_ = 0;
  bool tty_, shown_ = false;
  std::string what_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_;
};

}  // namespace

std::string benchmark_experiment_name(const std::string& mission, std::size_t leg) {
  std::string name = mission;
  for (char& c : name)
    if (c == ' ' || c == '\t') c = '-';
  return name + "_leg" + std::to_string(leg);
}

std::vector<std::string> run_ompl_benchmark(const std::vector<BenchmarkExperiment>& experiments,
                                            const BenchmarkSettings& s,
                                            const std::string& out_dir) {
  using namespace detail;
  for (const std::string& name : s.planners) {
    if (!planner_table().count(name)) {
      std::string known;
      for (const auto& [n, f] : planner_table())
        known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown planner '" + name + "' (known: " + known + ")");
    }
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  std::filesystem::create_directories(out_dir);
  std::vector<std::string> logs;
  Progress progress(experiments.size() * s.planners.size() * static_cast<std::size_t>(s.runs));
  for (std::size_t e = 0; e < experiments.size(); ++e) {
    const BenchmarkExperiment& x = experiments[e];
    const auto space = make_space(*x.world, e + 1);
    og::SimpleSetup setup(space);
    configure(setup.getSpaceInformation(), *x.world, planning_radius(s.safety_margin),
              s.max_flight_path_angle);
    ob::ScopedState<> start(setup.getStateSpace()), goal(setup.getStateSpace());
    set(start.get(), x.start);
    set(goal.get(), x.goal);
    setup.setStartAndGoalStates(start, goal);
    setup.setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation()));
    ompl::tools::Benchmark bench(setup, x.name);
    for (const std::string& name : s.planners)
      bench.addPlanner(planner_table().at(name)(setup.getSpaceInformation(), e + 1));
    bench.setPreRunEvent([space](const ob::PlannerPtr&) { space->next_stream(); });
    bench.setPostRunEvent(
        [&progress](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties&) {
          progress.run_done();
        });
    ompl::tools::Benchmark::Request req(s.time_budget, 4096.0, static_cast<unsigned>(s.runs));
    req.displayProgress = false;
    req.saveConsoleOutput = false;  // else OMPL writes ompl_HOST_TIME.console into the cwd
    progress.experiment(e, experiments.size(), x.name);
    bench.benchmark(req);
    const std::string path =
        (std::filesystem::path(out_dir) / ("experiment-" + std::to_string(e) + ".log")).string();
    write_log(bench, path);
    logs.push_back(path);
  }
  return logs;
}

}  // namespace auvnav::planners
