#include "trainer.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <unistd.h>

#include <auvnav/sim/files.hpp>

namespace auvnav::learning::detail {

namespace fs = std::filesystem;

CsvRow& CsvRow::add(const std::string& column, long value) {
  cells_.emplace_back(column, std::to_string(value));
  return *this;
}

CsvRow& CsvRow::add(const std::string& column, double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  cells_.emplace_back(column, text);
  return *this;
}

std::string CsvRow::header() const {
  std::string s;
  for (const auto& [column, text] : cells_)
    s += (s.empty() ? "" : ",") + column;
  return s;
}

std::string CsvRow::text() const {
  std::string s;
  for (std::size_t i = 0; i < cells_.size(); ++i)
    s += (i == 0 ? "" : ",") + cells_[i].second;
  return s;
}

void append_row(const fs::path& file, const CsvRow& row) {
  if (fs::exists(file)) {
    std::ifstream in(file);
    std::string header;
    std::getline(in, header);
    if (header != row.header())
      throw std::runtime_error(file.string() + ": its columns are " + header +
                               ", this run writes " + row.header() +
                               " (a resumed run must log what it logged)");
  }
  const bool fresh = !fs::exists(file);
  std::ofstream f(file, std::ios::app);
  if (fresh) f << row.header() << "\n";
  f << row.text() << "\n";
  if (!f) throw std::runtime_error(file.string() + ": cannot write");
}

long state_count(const nlohmann::json& state, const char* key) {
  const nlohmann::json& v = state.at(key);
  const double x = v.is_number() ? v.get<double>() : std::nan("");
  if (!(x >= 0 && x <= 1e15) || x != std::floor(x))
    throw std::runtime_error(std::string(key) + " " + v.dump() +
                             ", expected a whole number 0 to 1e15 (a damaged checkpoint)");
  return v.get<long>();
}

double state_amount(const nlohmann::json& state, const char* key) {
  const nlohmann::json& v = state.at(key);
  const double x = v.is_number() ? v.get<double>() : std::nan("");
  if (!(x >= 0) || !std::isfinite(x))
    throw std::runtime_error(std::string(key) + " " + v.dump() +
                             ", expected a finite number >= 0 (a damaged checkpoint)");
  return x;
}

nlohmann::json run_provenance(const EvalResult& eval, double wall_seconds) {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char written[32];
  std::strftime(written, sizeof written, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return {{"wall_seconds", wall_seconds},
          {"written", written},
          {"validation",
           {{"episodes", eval.episodes},
            {"success", eval.successes},
            {"collisions", eval.collisions}}}};
}

namespace {

std::atomic<bool> g_interrupted{false};
void on_sigint(int) {
  g_interrupted = true;
}

// Ctrl-C asks the loop to stop at the next step; the handler before is back on the way out.
class SigintGuard {
 public:
  SigintGuard() : previous_(std::signal(SIGINT, on_sigint)) { g_interrupted = false; }
  ~SigintGuard() { std::signal(SIGINT, previous_); }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  void (*previous_)(int);
};

std::string fmt_duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return buf;
}

// Drops the rows of a CSV log whose first column is past the checkpoint's `count`, and any
// line cut short: a run killed between checkpoints had logged them, and training them again
// would log them twice.
void drop_rows_after(const fs::path& file, long count) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw std::runtime_error(file.string() + ": cannot read");
  std::size_t start = text.find('\n');
  if (start == std::string::npos) return;  // a header at most
  std::string kept = text.substr(0, ++start);
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // cut short
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    char* after = nullptr;
    const long first = std::strtol(line.c_str(), &after, 10);
    if (after != line.c_str() && *after == ',' && first <= count) kept += line + "\n";
  }
  if (kept.size() != text.size()) sim::write_file_atomically(file, kept);
}

// A checkpoint's own name, "update-N" or "step-N": nothing else is read or removed (a `latest`
// naming another run's folder resumed from it, then deleted it there).
bool checkpoint_name(const std::string& name) {
  for (const char* unit : {"update-", "step-"}) {
    const std::string prefix = unit;
    if (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
        name.find_first_not_of("0123456789", prefix.size()) == std::string::npos)
      return true;
  }
  return false;
}

// The name checkpoints/latest holds, empty when there is none. @throws std::runtime_error
// naming the file when it holds anything but a checkpoint's name.
std::string latest_checkpoint(const fs::path& out) {
  const fs::path file = out / "checkpoints" / "latest";
  std::ifstream in(file);
  std::string name;
  std::getline(in, name);
  if (!name.empty() && !checkpoint_name(name))
    throw std::runtime_error(file.string() + ": \"" + name +
                             "\": expected the name of a checkpoint of this run (update-N or "
                             "step-N)");
  return name;
}

// --resume with no latest but checkpoint folders there: starting again would delete them.
void refuse_unnamed_checkpoints(const fs::path& out) {
  if (!fs::is_directory(out / "checkpoints")) return;
  for (const auto& entry : fs::directory_iterator(out / "checkpoints"))
    if (entry.is_directory() && checkpoint_name(entry.path().filename().string()))
      throw std::runtime_error((out / "checkpoints" / "latest").string() +
                               ": missing or empty, but " + entry.path().string() +
                               " is there: write its name into it to resume from it, or train "
                               "into another --out");
}

// What run_training keeps between steps.
struct Run {
  Run(TrainingTask& t, fs::path o) : task(t), out(std::move(o)) {}
  TrainingTask& task;
  fs::path out;
  double previous_wall = 0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  long evaluated_at = -1;
  TrainResult result;

  double wall() const {
    return previous_wall +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // checkpoints/<unit>-<n>, made the latest by the pointer written last; the one before goes.
  void checkpoint() {
    const std::string name =
        (task.unit() == "updates" ? "update-" : "step-") + std::to_string(task.progress());
    const fs::path dir = out / "checkpoints" / name;
    fs::create_directories(dir);
    nlohmann::json state = {{"checkpoint_format", kCheckpointFormat}, {"wall_seconds", wall()}};
    task.save(dir, state);
    sim::write_file_atomically(dir / "state.json", state.dump() + "\n");
    const std::string previous = latest_checkpoint(out);
    sim::write_file_atomically(out / "checkpoints" / "latest", name + "\n");
    if (!previous.empty() && previous != name) fs::remove_all(out / "checkpoints" / previous);
  }

  bool resume() {
    const std::string name = latest_checkpoint(out);
    if (name.empty()) {
      refuse_unnamed_checkpoints(out);
      return false;
    }
    const fs::path dir = out / "checkpoints" / name;
    if (!fs::exists(dir / "state.json"))
      throw std::runtime_error((dir / "state.json").string() +
                               ": missing (checkpoints/latest names an incomplete checkpoint)");
    std::ifstream in(dir / "state.json");
    nlohmann::json state;
    try {
      state = nlohmann::json::parse(in);
      const int format = state.value("checkpoint_format", 1);
      if (format > kCheckpointFormat)
        throw std::runtime_error("checkpoint_format " + std::to_string(format) +
                                 ", this auvnav reads formats 1 to " +
                                 std::to_string(kCheckpointFormat));
      task.load(dir, state);
      previous_wall = state_amount(state, "wall_seconds");
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error((dir / "state.json").string() + ": " + e.what());
    } catch (const std::exception& e) {
      throw std::runtime_error((dir / "state.json").string() + ": " + e.what());
    }
    for (const char* log : {"train.csv", "eval.csv"})
      drop_rows_after(out / log, task.progress());
    std::fprintf(stderr, "resumed from %s at %ld %s\n", dir.c_str(), task.progress(),
                 task.unit().c_str());
    return true;
  }

  void evaluate() {
    const EvalResult e = task.evaluate();
    const double w = wall();
    append_row(out / "eval.csv", CsvRow()
                                     .add(task.unit(), task.progress())
                                     .add("episodes", e.episodes)
                                     .add("successes", e.successes)
                                     .add("collisions", e.collisions)
                                     .add("timeouts", e.timeouts)
                                     .add("mean_path_m", e.mean_path_length, 3)
                                     .add("mean_min_clearance_m", e.mean_min_clearance, 3)
                                     .add("mean_return", e.mean_return, 3)
                                     .add("wall_s", w, 1));
    result.validation_success = static_cast<double>(e.successes) / e.episodes;
    result.validation_collision = static_cast<double>(e.collisions) / e.episodes;
    task.export_policy(e, w);
    evaluated_at = task.progress();
    if (::isatty(STDERR_FILENO))
      std::fprintf(stderr, "\n[eval] %ld %s: success %d/%d, collisions %d, timeouts %d\n",
                   task.progress(), task.unit().c_str(), e.successes, e.episodes, e.collisions,
                   e.timeouts);
  }

  void show_progress(long at_start) const {
    const double seconds = std::max(1e-9, wall() - previous_wall);
    const double rate = static_cast<double>(task.progress() - at_start) / seconds;
    const double eta = static_cast<double>(task.total() - task.progress()) / std::max(rate, 1e-9);
    std::fprintf(stderr, "\r[%s] %ld/%ld %s  %.1f/s  %s  ETA %s   ", task.command().c_str(),
                 task.progress(), task.total(), task.unit().c_str(), rate, task.status().c_str(),
                 fmt_duration(eta).c_str());
    std::fflush(stderr);
  }
};

// The first multiple of `every` past `now`.
long next_multiple(long now, long every) {
  return (now / every + 1) * every;
}

}  // namespace

TrainResult run_training(TrainingTask& task, const TrainingSchedule& schedule, const fs::path& out,
                         Start start) {
  fs::create_directories(out / "checkpoints");
  Run run(task, out);
  if (!(start == Start::kFromCheckpoint &&
        run.resume())) {  // from the start, --resume or not: no rows of an earlier run
    fs::remove(out / "train.csv");
    fs::remove(out / "eval.csv");
    task.start();
  }
  const SigintGuard sigint;
  const bool tty = ::isatty(STDERR_FILENO);
  const long at_start = task.progress();
  run.evaluated_at = at_start;  // a resumed run that is done evaluates nothing again
  long next_log = next_multiple(at_start, schedule.log_every);
  long next_eval = next_multiple(at_start, schedule.eval_every);
  long next_checkpoint = next_multiple(at_start, schedule.checkpoint_every);
  while (task.progress() < task.total() && !g_interrupted) {
    task.advance();
    const long now = task.progress();
    if (now >= next_log) {
      next_log = next_multiple(now, schedule.log_every);
      append_row(out / "train.csv", task.train_row(run.wall()));
      if (tty) run.show_progress(at_start);
    }
    if (now >= next_eval) {
      next_eval = next_multiple(now, schedule.eval_every);
      run.evaluate();
    }
    if (now >= next_checkpoint) {
      next_checkpoint = next_multiple(now, schedule.checkpoint_every);
      run.checkpoint();
    }
  }
  if (tty) std::fprintf(stderr, "\n");
  // The last row of a run that ends between rows (not of one interrupted, which resumes).
  if (!g_interrupted && task.progress() > at_start && task.progress() % schedule.log_every != 0)
    append_row(out / "train.csv", task.train_row(run.wall()));
  run.result.interrupted = g_interrupted;
  if (!g_interrupted && run.evaluated_at != task.progress()) run.evaluate();
  run.checkpoint();
  run.result.wall_seconds = run.wall();
  return run.result;
}

}  // namespace auvnav::learning::detail
