#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unistd.h>

#include <climits>

#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/parallel.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::missions {
namespace {

Spread spread(std::vector<double> v) {
  Spread s;
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.median = at(0.5), s.q25 = at(0.25), s.q75 = at(0.75);
  return s;
}

// Wilson score interval for a binomial proportion at 95 %.
std::pair<double, double> wilson(int k, int n) {
  if (n == 0) return {0, 0};
  const double z = 1.959964, p = static_cast<double>(k) / n, z2n = z * z / n;
  const double centre = (p + z2n / 2) / (1 + z2n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2n / (4.0 * n)) / (1 + z2n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace

std::vector<Job> shard_jobs(int episodes, std::size_t controllers, const Shard& shard) {
  std::vector<Job> jobs;
  for (int t = 0; t < episodes; ++t) {
    if (t % shard.count != shard.index) continue;
    for (std::size_t c = 0; c < controllers; ++c)
      jobs.push_back({t, c});
  }
  return jobs;
}

Shard parse_shard(const std::string& text, const std::string& what) {
  Shard s;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &s.index, &s.count, &tail) != 2 || s.count < 1 ||
      s.index < 0 || s.index >= s.count)
    throw std::runtime_error(what + " " + text + ": expected K/N with 0 <= K < N");
  return s;
}

std::vector<EpisodeRecord> run_comparison(const ScenarioFamily& suite, const CompareSettings& s,
                                          const ControllerMaker& make) {
  const std::vector<Job> jobs = shard_jobs(s.episodes, s.controllers.size(), s.shard);
  std::vector<EpisodeRecord> out(jobs.size());
  auto vehicle = std::make_shared<const sim::Remus100>();
  run_parallel(jobs.size(), {s.threads, "compare", "episodes", s.progress}, [&](std::size_t j) {
    const Job& job = jobs[j];
    EpisodeRecord& rec = out[j];
    rec.task = job.task;
    rec.controller = s.controllers[job.controller];
    try {
      const Mission m = generate_mission(suite, job.task);
      const maps::WorldMap world(m.world);
      auto controller = make(rec.controller);
      rec.summary = run_episode(m, *controller, vehicle, world, {false}).summary;
    } catch (const std::exception& e) {
      throw std::runtime_error(rec.controller + " on task " + std::to_string(job.task) + ": " +
                               e.what());
    }
  });
  return out;
}

namespace {

// A controller's words as one unquoted cell: no field or row separators.
std::string csv_cell(std::string text) {
  for (char& ch : text)
    if (ch == ',' || ch == '\n' || ch == '\r' || ch == '"') ch = ch == ',' ? ';' : ' ';
  return text;
}

// episodes.csv's columns, as write_comparison writes them; files of older versions lack the last.
const std::vector<std::string>& episode_columns() {
  static const std::vector<std::string> columns{
      "task",         "controller",      "status",        "targets_reached",
      "targets",      "min_clearance_m", "path_length_m", "straight_line_m",
      "path_ratio",   "steps",           "sim_time_s",    "controller_us_per_step",
      "controller_s", "controller_note"};
  return columns;
}

std::string joined(const std::vector<std::string>& names, std::size_t count, const char* sep) {
  std::string out;
  for (std::size_t k = 0; k < count; ++k)
    out += (k ? sep : "") + names[k];
  return out;
}

// One row of an episodes.csv, its cells checked and converted with messages that name the file,
// the line and the column, and say what the column holds.
class CsvRow {
 public:
  CsvRow(const std::string& path, int line, const std::string& text) : where_(path + ":") {
    where_ += std::to_string(line) + ": ";
    std::size_t from = 0;
    for (std::size_t comma; (comma = text.find(',', from)) != std::string::npos; from = comma + 1)
      cells_.push_back(text.substr(from, comma - from));
    cells_.push_back(text.substr(from));
  }
  std::size_t size() const { return cells_.size(); }
  const std::string& text(std::size_t k) const { return cells_[k]; }

  [[noreturn]] void fail(const std::string& what) const { throw std::runtime_error(where_ + what); }
  [[noreturn]] void fail(std::size_t k, const std::string& what) const {
    fail("column " + std::to_string(k + 1) + " (" + episode_columns()[k] + "): " + what);
  }

  // A whole number in [lo, hi].
  int integer(std::size_t k, long long lo, long long hi, const std::string& expected) const {
    const std::string& t = cells_[k];
    long long v = 0;
    const auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || error != std::errc() || end != t.data() + t.size() || v < lo || v > hi)
      fail(k, "'" + t + "', expected " + expected);
    return static_cast<int>(v);
  }
  // A decimal number (as write_comparison writes them, "inf" included) in [lo, hi]; never NaN.
  double number(std::size_t k, double lo, double hi, const std::string& expected) const {
    const std::string& t = cells_[k];
    char* end = nullptr;
    const double v = t.empty() || std::isspace(static_cast<unsigned char>(t[0]))
                         ? std::nan("")
                         : std::strtod(t.c_str(), &end);
    if (end != t.c_str() + t.size() || !(v >= lo && v <= hi))
      fail(k, "'" + t + "', expected " + expected);
    return v;
  }

 private:
  std::string where_;
  std::vector<std::string> cells_;
};

std::string shard_words(const Shard& s) {
  return s.count > 1 ? " with task % " + std::to_string(s.count) + " == " + std::to_string(s.index)
                     : "";
}

}  // namespace

std::vector<EpisodeRecord> read_episodes_csv(const std::string& path,
                                             const EpisodesExpected& expected) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path + ": cannot open (expected episodes.csv of auvnav compare)");
  const std::vector<std::string>& columns = episode_columns();
  const std::string header = joined(columns, columns.size(), ",");
  const std::string older = joined(columns, columns.size() - 1, ",");  // no controller_note
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != header && line != older)
    throw std::runtime_error(path + ":1: expected the header of an auvnav compare episodes.csv (" +
                             header + "), got '" + line + "'");
  const std::size_t fields = line == header ? columns.size() : columns.size() - 1;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double max = std::numeric_limits<double>::max();
  const std::string metres = "a finite number of metres >= 0";
  const std::string seconds = "a finite number of seconds >= 0";
  const std::string tasks =
      expected.episodes > 0
          ? "a task of this comparison: 0 to " + std::to_string(expected.episodes - 1) +
                shard_words(expected.shard) +
                " (summary.json: " + std::to_string(expected.episodes) + " tasks" +
                (expected.shard.count > 1 ? ", shard " + std::to_string(expected.shard.index) +
                                                "/" + std::to_string(expected.shard.count)
                                          : std::string()) +
                ")"
          : "a task index, a whole number >= 0";
  std::string statuses;  // a finished episode's: never "running"
  for (const std::string& name : episode_status_names())
    if (name != to_string(EpisodeStatus::running))
      statuses += (statuses.empty() ? "" : ", ") + name;
  std::vector<EpisodeRecord> out;
  std::map<std::pair<int, std::string>, int> line_of;  // (task, controller) -> its line
  for (int n = 2; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const CsvRow row(path, n, line);
    if (row.size() != fields)
      row.fail(std::to_string(row.size()) + (row.size() == 1 ? " field" : " fields") +
               ", expected " + std::to_string(fields) + " (" + joined(columns, fields, ", ") + ")");
    EpisodeRecord r;
    r.task = row.integer(0, 0, expected.episodes > 0 ? expected.episodes - 1 : INT_MAX, tasks);
    if (expected.shard.count > 1 && r.task % expected.shard.count != expected.shard.index)
      row.fail(0, "'" + row.text(0) + "', expected " + tasks);
    r.controller = row.text(1);
    if (!expected.controllers.empty() &&
        std::find(expected.controllers.begin(), expected.controllers.end(), r.controller) ==
            expected.controllers.end())
      row.fail(1, "'" + r.controller + "', expected one of the comparison's controllers (" +
                      joined(expected.controllers, expected.controllers.size(), ", ") +
                      ", as its summary.json lists them)");
    if (!line_of.emplace(std::make_pair(r.task, r.controller), n).second)
      row.fail("task " + std::to_string(r.task) + " of " + r.controller + " is also on line " +
               std::to_string(line_of[{r.task, r.controller}]) + " (expected one row each)");
    EpisodeSummary& s = r.summary;
    const std::optional<EpisodeStatus> status = episode_status_from_string(row.text(2));
    if (!status || *status == EpisodeStatus::running)
      row.fail(
          2, "'" + row.text(2) + "', expected the status of a finished episode (" + statuses + ")");
    s.status = *status;
    s.target_count = row.integer(4, 1, INT_MAX, "a whole number of targets >= 1");
    s.targets_reached = row.integer(
        3, 0, s.target_count,
        "a whole number from 0 to the row's " + std::to_string(s.target_count) + " targets");
    s.min_clearance = row.number(5, -max, kInf, "a number of metres (inf: nothing in the world)");
    s.path_length = row.number(6, 0, max, metres);
    s.straight_line = row.number(7, 0, max, metres);
    row.number(8, 0, max, "a finite ratio >= 0");  // path_ratio: recomputed from the two above
    s.steps = row.integer(9, 0, INT_MAX, "a whole number of steps >= 0");
    s.sim_time = row.number(10, 0, max, seconds);
    row.number(11, 0, max, "a finite number of microseconds >= 0");  // recomputed from the next
    s.controller_seconds = row.number(12, 0, max, seconds);
    if (fields == columns.size()) s.controller_note = row.text(13);
    out.push_back(r);
  }
  if (in.bad()) throw std::runtime_error(path + ": reading failed");
  return out;
}

namespace {

// A merge of some of a run's shards would report part of the run as the whole: every shard K/N
// (0 <= K < N) of one N must be there, and every task of every controller.
void check_complete(const std::map<std::string, std::string>& shards, std::size_t records,
                    std::size_t controllers, const nlohmann::json& about) {
  if (!shards.empty()) {
    const std::string first = shards.begin()->first;
    const std::string n = first.substr(first.find('/') + 1);
    std::string missing;
    for (int k = 0; k < std::atoi(n.c_str()); ++k)
      if (!shards.count(std::to_string(k) + "/" + n))
        missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + n;
    for (const auto& [shard, dir] : shards)
      if (shard.substr(shard.find('/') + 1) != n)
        throw std::runtime_error(dir + ": shard " + shard + " of another split than " + first);
    if (!missing.empty())
      throw std::runtime_error("compare-merge: shard " + missing +
                               " missing (merge every shard of the run)");
  }
  const long episodes = about.value("episodes", 0L);
  if (episodes > 0 && records != static_cast<std::size_t>(episodes) * controllers)
    throw std::runtime_error("compare-merge: " + std::to_string(records) + " episodes, where " +
                             std::to_string(episodes) + " tasks x " + std::to_string(controllers) +
                             " controllers were flown (a part is missing or incomplete)");
}

}  // namespace

std::vector<EpisodeRecord> merge_comparisons(const std::vector<std::string>& dirs,
                                             std::vector<std::string>& controllers,
                                             nlohmann::json& about) {
  std::vector<EpisodeRecord> all;
  std::map<std::pair<int, std::string>, std::string> seen;
  std::map<std::string, std::string> shards;  // "K/N" -> its folder
  for (const std::string& dir : dirs) {
    const std::string summary = (std::filesystem::path(dir) / "summary.json").string();
    std::ifstream in(summary);
    if (!in) throw std::runtime_error(summary + ": cannot open (expected auvnav compare results)");
    nlohmann::json j;
    EpisodesExpected expected;  // what its episodes.csv may hold, by its summary.json
    try {
      j = nlohmann::json::parse(in);
      for (const auto& c : j.at("controllers"))
        expected.controllers.push_back(c.at("controller").get<std::string>());
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(summary + ": not a compare summary (" + e.what() + ")");
    }
    const nlohmann::json episodes = j.value("episodes", nlohmann::json());
    if (!episodes.is_number_integer() || episodes.get<long long>() < 1 ||
        episodes.get<long long>() > INT_MAX)
      throw std::runtime_error(summary + ": episodes: expected the number of tasks compared, a " +
                               "whole number >= 1, got " + episodes.dump());
    expected.episodes = episodes.get<int>();
    const nlohmann::json shard_json = j.value("shard", nlohmann::json("merged"));
    const std::string shard = shard_json.is_string() ? shard_json.get<std::string>() : "";
    if (shard.find('/') != std::string::npos)
      expected.shard = parse_shard(shard, summary + ": shard");
    else if (shard != "merged")
      throw std::runtime_error(summary + ": shard: expected K/N (of --shard) or \"merged\", got " +
                               shard_json.dump());
    if (controllers.empty()) {
      controllers = expected.controllers;
      about = j;
      about.erase("controllers");
    } else if (expected.controllers != controllers) {
      throw std::runtime_error(summary + ": other controllers than " + dirs.front());
    } else if (j.value("suite", "") != about.value("suite", "") ||
               j.value("seed", nlohmann::json()) != about.value("seed", nlohmann::json()) ||
               episodes != about["episodes"]) {
      throw std::runtime_error(summary + ": another suite, seed or number of tasks than " +
                               dirs.front());
    }
    if (shard.find('/') != std::string::npos && !shards.emplace(shard, dir).second)
      throw std::runtime_error(dir + ": shard " + shard + " is also in " + shards[shard]);
    for (EpisodeRecord& r :
         read_episodes_csv((std::filesystem::path(dir) / "episodes.csv").string(), expected)) {
      if (!seen.emplace(std::make_pair(r.task, r.controller), dir).second)
        throw std::runtime_error(dir + ": task " + std::to_string(r.task) + " of " + r.controller +
                                 " is also in " + seen[{r.task, r.controller}]);
      all.push_back(std::move(r));
    }
  }
  check_complete(shards, all.size(), controllers.size(), about);
  auto rank = [&](const std::string& name) {
    return std::find(controllers.begin(), controllers.end(), name) - controllers.begin();
  };
  std::sort(all.begin(), all.end(), [&](const EpisodeRecord& a, const EpisodeRecord& b) {
    return a.task != b.task ? a.task < b.task : rank(a.controller) < rank(b.controller);
  });
  about["merged_from"] = dirs;
  about["shard"] = "merged";
  return all;
}

std::vector<ControllerStats> summarize(const std::vector<EpisodeRecord>& records,
                                       const std::vector<std::string>& controllers) {
  std::vector<ControllerStats> out;
  for (const std::string& name : controllers) {
    ControllerStats st;
    st.controller = name;
    std::vector<double> clearance, length, ratio, steps, time, us;
    for (const EpisodeRecord& r : records) {
      if (r.controller != name) continue;
      const EpisodeSummary& s = r.summary;
      ++st.episodes;
      st.successes += s.status == EpisodeStatus::success;
      st.collisions += s.status == EpisodeStatus::collision;
      st.timeouts += s.status == EpisodeStatus::timeout;
      st.diverged += s.status == EpisodeStatus::diverged;
      st.errors += s.status == EpisodeStatus::controller_error;
      clearance.push_back(s.min_clearance);
      length.push_back(s.path_length);
      ratio.push_back(s.straight_line > 0 ? s.path_length / s.straight_line : 0.0);
      steps.push_back(s.steps);
      time.push_back(s.sim_time);
      us.push_back(s.steps ? 1e6 * s.controller_seconds / s.steps : 0.0);
    }
    st.success_rate = st.episodes ? static_cast<double>(st.successes) / st.episodes : 0.0;
    std::tie(st.success_ci_low, st.success_ci_high) = wilson(st.successes, st.episodes);
    st.min_clearance = spread(clearance), st.path_length = spread(length),
    st.path_ratio = spread(ratio);
    st.steps = spread(steps), st.sim_time = spread(time), st.us_per_step = spread(us);
    out.push_back(st);
  }
  return out;
}

std::vector<std::vector<int>> paired_wins(const std::vector<EpisodeRecord>& records,
                                          const std::vector<std::string>& controllers) {
  const std::size_t n = controllers.size();
  std::map<int, std::vector<int>> success;  // task -> per controller: 1 success, 0 not, -1 absent
  for (const EpisodeRecord& r : records) {
    auto& row = success[r.task];
    row.resize(n, -1);
    const auto c = static_cast<std::size_t>(
        std::find(controllers.begin(), controllers.end(), r.controller) - controllers.begin());
    if (c < n) row[c] = r.summary.status == EpisodeStatus::success ? 1 : 0;
  }
  std::vector<std::vector<int>> wins(n, std::vector<int>(n, 0));
  for (const auto& [task, row] : success) {
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = 0; b < n; ++b)
        wins[a][b] += row[a] == 1 && row[b] == 0;
  }
  return wins;
}

std::string ompl_benchmark_log(const std::vector<EpisodeRecord>& records,
                               const std::vector<std::string>& controllers,
                               const nlohmann::json& about) {
  // OMPL's benchmark log grammar (OMPL doc/markdown/benchmark.md), with controllers as the
  // "planners", tasks as the runs, and a mission-status enum of its own name.
  std::ostringstream log;
  log.precision(9);
  const auto text = [&](const char* key, const std::string& fallback) {
    return about.contains(key)
               ? (about[key].is_string() ? about[key].get<std::string>() : about[key].dump())
               : fallback;
  };
  char host[256] = "localhost";
  ::gethostname(host, sizeof host - 1);
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  log << "auvnav version 0.1.0\n"
      << "Experiment " << text("suite", "comparison") << "\n"
      << "Running on " << host << "\n"
      << "Starting at " << date << "\n"
      << "<<<|\n"
      << about.dump(1) << "\n|>>>\n"
      << text("seed", "0") << " is the random seed\n"
      << 0.0 << " seconds per run\n"
      << 0.0 << " MB per run\n"
      << text("wall_seconds", "0") << " seconds spent to collect the data\n"
      << "1 enum type\n"
      << "episode_status";
  // The enum lists the names by number: EpisodeStatus's own numbering, as datasets store it
  // (running 0, success 1, ...; docs/outputs.md). A finished episode is never "running", but the
  // name keeps its place so that the numbers are the same everywhere.
  for (const std::string& name : episode_status_names())
    log << '|' << name;
  log << '\n' << controllers.size() << " planners\n";
  for (const std::string& c : controllers) {
    log << "controller_" << c << "\n0 common properties\n"
        << "10 properties for each run\n"
        << "episode_status ENUM\nsolved BOOLEAN\ntargets_reached INTEGER\nmin_clearance REAL\n"
        << "path_length REAL\npath_ratio REAL\nsteps INTEGER\nsim_time REAL\n"
        << "controller_time_per_step REAL\ntime REAL\n";
    std::vector<const EpisodeRecord*> mine;
    for (const EpisodeRecord& r : records) {
      if (r.controller == c) mine.push_back(&r);
    }
    log << mine.size() << " runs\n";
    for (const EpisodeRecord* r : mine) {
      const EpisodeSummary& s = r->summary;
      log << static_cast<int>(s.status) << "; " << (s.status == EpisodeStatus::success ? 1 : 0)
          << "; " << s.targets_reached << "; " << s.min_clearance << "; " << s.path_length << "; "
          << (s.straight_line > 0 ? s.path_length / s.straight_line : 0.0) << "; " << s.steps
          << "; " << s.sim_time << "; " << (s.steps ? s.controller_seconds / s.steps : 0.0) << "; "
          << s.controller_seconds << "; \n";
    }
    log << ".\n";
  }
  return log.str();
}

void write_comparison(const std::string& dir, const std::vector<EpisodeRecord>& records,
                      const std::vector<std::string>& controllers, const nlohmann::json& about) {
  std::filesystem::create_directories(dir);
  std::ostringstream ep;
  ep.precision(17);  // every double round-trips: merged shards give exactly one run's tables
  ep << joined(episode_columns(), episode_columns().size(), ",") << '\n';
  for (const EpisodeRecord& r : records) {
    const EpisodeSummary& s = r.summary;
    ep << r.task << ',' << r.controller << ',' << to_string(s.status) << ',' << s.targets_reached
       << ',' << s.target_count << ',' << s.min_clearance << ',' << s.path_length << ','
       << s.straight_line << ',' << (s.straight_line > 0 ? s.path_length / s.straight_line : 0.0)
       << ',' << s.steps << ',' << s.sim_time << ','
       << (s.steps ? 1e6 * s.controller_seconds / s.steps : 0.0) << ',' << s.controller_seconds
       << ',' << csv_cell(s.controller_note) << '\n';
  }
  sim::write_file_atomically(std::filesystem::path(dir) / "episodes.csv", ep.str());
  const std::vector<ControllerStats> stats = summarize(records, controllers);
  std::ostringstream sc;
  sc.precision(6);
  sc << "controller,episodes,success_rate,success_ci_low,success_ci_high,collision_rate,timeout_"
        "rate,"
        "diverged,min_clearance_median_m,path_length_median_m,path_ratio_median,steps_median,"
        "controller_us_per_step_median\n";
  nlohmann::json js = about;
  js["controllers"] = nlohmann::json::array();
  for (const ControllerStats& s : stats) {
    const double n = std::max(1, s.episodes);
    sc << s.controller << ',' << s.episodes << ',' << s.success_rate << ',' << s.success_ci_low
       << ',' << s.success_ci_high << ',' << s.collisions / n << ',' << s.timeouts / n << ','
       << s.diverged << ',' << s.min_clearance.median << ',' << s.path_length.median << ','
       << s.path_ratio.median << ',' << s.steps.median << ',' << s.us_per_step.median << '\n';
    auto sp = [](const Spread& x) {
      return nlohmann::json{{"median", x.median}, {"q25", x.q25}, {"q75", x.q75}};
    };
    js["controllers"].push_back({{"controller", s.controller},
                                 {"episodes", s.episodes},
                                 {"successes", s.successes},
                                 {"success_rate", s.success_rate},
                                 {"success_ci95", {s.success_ci_low, s.success_ci_high}},
                                 {"collisions", s.collisions},
                                 {"timeouts", s.timeouts},
                                 {"diverged", s.diverged},
                                 {"controller_errors", s.errors},
                                 {"min_clearance_m", sp(s.min_clearance)},
                                 {"path_length_m", sp(s.path_length)},
                                 {"path_ratio", sp(s.path_ratio)},
                                 {"steps", sp(s.steps)},
                                 {"sim_time_s", sp(s.sim_time)},
                                 {"controller_us_per_step", sp(s.us_per_step)}});
  }
  js["paired_wins"] = paired_wins(records, controllers);
  sim::write_file_atomically(std::filesystem::path(dir) / "summary.csv", sc.str());
  sim::write_file_atomically(std::filesystem::path(dir) / "summary.json", js.dump(2) + "\n");
  sim::write_file_atomically(std::filesystem::path(dir) / "comparison.log",
                             ompl_benchmark_log(records, controllers, about));
}

namespace {

// The label of controller k in the terminal tables: A, B, ..., Z, AA, AB, ...
std::string column_label(std::size_t k) {
  std::string label;
  for (std::size_t n = k + 1; n > 0; n = (n - 1) / 26)
    label.insert(label.begin(), static_cast<char>('A' + (n - 1) % 26));
  return label;
}

// `text` in at most `width` characters: its head and tail around "..", whole if it fits.
std::string shortened(const std::string& text, std::size_t width) {
  if (text.size() <= width) return text;
  if (width < 6) return text.substr(0, width);
  const std::size_t head = (width - 2) / 2, tail = width - 2 - head;
  return text.substr(0, head) + ".." + text.substr(text.size() - tail);
}

}  // namespace

std::string comparison_table(const std::vector<ControllerStats>& stats,
                             const std::vector<std::vector<int>>& paired,
                             const std::vector<std::string>& controllers) {
  // Each controller has a label (A, B, ...) for the paired view's columns and a name column that
  // keeps the table within kTerminalColumns: a long spec (select:model=some/folder) is shortened
  // there, and the legend below gives every label's full spec (the files keep full specs).
  constexpr std::size_t kTerminalColumns = 120;
  constexpr std::size_t kStatsColumns = 80;  // the columns after the name
  const std::size_t n = controllers.size();
  std::size_t label_w = 1;
  for (std::size_t k = 0; k < n; ++k)
    label_w = std::max(label_w, column_label(k).size());
  const std::size_t prefix_w = label_w + 2;  // "A  "
  std::size_t name_w = 10;
  for (const std::string& c : controllers)
    name_w = std::max(name_w, c.size());
  name_w = std::min(name_w, kTerminalColumns - prefix_w - kStatsColumns);
  const auto label_of = [&](const std::string& name) {
    const auto k = static_cast<std::size_t>(
        std::find(controllers.begin(), controllers.end(), name) - controllers.begin());
    return k < n ? column_label(k) : std::string("?");
  };
  std::ostringstream t;
  char line[512];
  std::snprintf(line, sizeof line, "%-*s%-*s %4s %17s %8s %8s %9s %10s %8s %8s\n",
                static_cast<int>(prefix_w), "", static_cast<int>(name_w), "controller", "n",
                "success [95% CI]", "collide", "timeout", "clear(m)", "path(m)", "x line",
                "us/step");
  t << line;
  for (const ControllerStats& s : stats) {
    const double count = std::max(1, s.episodes);
    std::snprintf(line, sizeof line,
                  "%-*s%-*s %4d %4.0f%% [%3.0f,%3.0f] %7.0f%% %7.0f%% %9.2f %10.1f %8.2f %8.1f\n",
                  static_cast<int>(prefix_w), label_of(s.controller).c_str(),
                  static_cast<int>(name_w), shortened(s.controller, name_w).c_str(), s.episodes,
                  100 * s.success_rate, 100 * s.success_ci_low, 100 * s.success_ci_high,
                  100 * s.collisions / count, 100 * s.timeouts / count, s.min_clearance.median,
                  s.path_length.median, s.path_ratio.median, s.us_per_step.median);
    t << line;
  }
  // The paired view: columns by label, rows by label and name (shortened further if many
  // columns leave it less room; left out if they leave none).
  int most = 0;
  for (const auto& row : paired)
    for (const int v : row)
      most = std::max(most, v);
  const std::size_t cell_w =
      std::max({std::size_t{5}, label_w + 2, std::to_string(most).size() + 2});
  const std::size_t room = kTerminalColumns > prefix_w + n * cell_w + 1
                               ? kTerminalColumns - prefix_w - n * cell_w - 1
                               : 0;
  const std::size_t row_name_w = room >= 6 ? std::min(name_w, room) : 0;
  t << "paired: tasks on which the row succeeded and the column did not\n"
    << std::string(prefix_w + row_name_w, ' ');
  for (std::size_t b = 0; b < n; ++b)
    t << std::setw(static_cast<int>(cell_w)) << column_label(b);
  t << '\n';
  for (std::size_t a = 0; a < n; ++a) {
    t << std::left << std::setw(static_cast<int>(prefix_w)) << column_label(a)
      << std::setw(static_cast<int>(row_name_w)) << shortened(controllers[a], row_name_w)
      << std::right;
    for (std::size_t b = 0; b < n; ++b)
      t << std::setw(static_cast<int>(cell_w)) << paired[a][b];
    t << '\n';
  }
  // The legend: every label's full spec, as many to a line as fit.
  const std::string head = "legend: ", indent(head.size(), ' ');
  std::string row = head;
  for (std::size_t k = 0; k < n; ++k) {
    const std::string entry = column_label(k) + " = " + controllers[k];
    const std::string sep = row.size() > head.size() ? ", " : "";
    if (!sep.empty() && row.size() + sep.size() + entry.size() + 1 > kTerminalColumns) {
      t << row << ",\n";
      row = indent + entry;
    } else {
      row += sep + entry;
    }
  }
  t << row << '\n';
  return t.str();
}

}  // namespace auvnav::missions
