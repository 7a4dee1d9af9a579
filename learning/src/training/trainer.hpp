// The one trainer every training command runs (private to learning): a TrainingTask says how
// to advance and what to log, save and evaluate; run_training does what every run shares.
// It checkpoints atomically and resumes (dropping the log rows past the checkpoint), writes
// train.csv and eval.csv with named columns, shows progress with rate and ETA on a terminal
// (quiet when piped), evaluates and exports the policy on schedule, and handles Ctrl-C by
// saving a checkpoint, restoring the previous handler on the way out.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/training/evaluation.hpp>
#include <auvnav/learning/training/training.hpp>

namespace auvnav::learning::detail {

// One CSV row as (column, text) pairs: the header is the columns' names.
class CsvRow {
 public:
  CsvRow& add(const std::string& column, long value);
  CsvRow& add(const std::string& column, int value) {
    return add(column, static_cast<long>(value));
  }
  // `value` with `digits` after the point.
  CsvRow& add(const std::string& column, double value, int digits);
  std::string header() const;
  std::string text() const;

 private:
  std::vector<std::pair<std::string, std::string>> cells_;
};

// Appends `row` to `file`, writing the header first when the file is new.
// @throws std::runtime_error naming the file when its header names other columns.
void append_row(const std::filesystem::path& file, const CsvRow& row);

// The version of the checkpoints run_training writes (state.json's "checkpoint_format").
// A state.json without it is format 1: read when it holds every key the task needs.
inline constexpr int kCheckpointFormat = 2;

class TrainingTask {
 public:
  virtual ~TrainingTask() = default;
  virtual std::string command() const = 0;  // "train-sac", "train-cql": the progress line's tag
  virtual std::string unit() const = 0;     // what progress() counts: "env_steps" or "updates"
  virtual long progress() const = 0;
  virtual long total() const = 0;
  // One step of training: an environment step of every slot, or one update.
  virtual void advance() = 0;
  // A fresh run (no checkpoint to resume).
  virtual void start() = 0;
  // The train.csv row now; the progress line's text after the count, rate and ETA.
  virtual CsvRow train_row(double wall_seconds) = 0;
  virtual std::string status() const = 0;
  virtual EvalResult evaluate() = 0;
  // Writes out/policy (after an evaluation, whose figures go into its provenance).
  virtual void export_policy(const EvalResult& eval, double wall_seconds) = 0;
  // The run's state beside the networks: into a checkpoint folder and `state`, and back.
  // @throws std::runtime_error naming what differs when a checkpoint cannot continue this run.
  virtual void save(const std::filesystem::path& dir, nlohmann::json& state) const = 0;
  virtual void load(const std::filesystem::path& dir, const nlohmann::json& state) = 0;
};

// What every exported policy's provenance says of the run: its wall time, when it was written and
// the evaluation it was exported after. Each task adds what it trained on.
nlohmann::json run_provenance(const EvalResult& eval, double wall_seconds);

// A count of a checkpoint's state.json (updates, env_steps, episodes): a whole number from 0 to
// 1e15. @throws std::runtime_error naming the key and the value otherwise.
long state_count(const nlohmann::json& state, const char* key);
// A number of state.json that must be finite and at least 0 (wall_seconds, update_debt).
// @throws std::runtime_error naming the key and the value otherwise.
double state_amount(const nlohmann::json& state, const char* key);

struct TrainingSchedule {
  long log_every = 1000, eval_every = 10000, checkpoint_every = 10000;
};

// Runs `task` into `out` to its total (or Ctrl-C). Evaluates and exports at every eval_every
// and at the end.
TrainResult run_training(TrainingTask& task, const TrainingSchedule& schedule,
                         const std::filesystem::path& out, Start start);

}  // namespace auvnav::learning::detail
