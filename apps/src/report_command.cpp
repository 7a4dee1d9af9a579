#include "report_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/sim/files.hpp>

#include "report_assets.hpp"
#include "tracks.hpp"

namespace auvnav::apps {

namespace fs = std::filesystem;
using nlohmann::json;

void add_report_command(CLI::App& app, ReportOptions& o) {
  auto* r = app.add_subcommand(
      "report",
      "Write a comparison as one self-contained HTML page: tables, the task grid and "
      "3-D replays of the recorded tracks");
  r->add_option("dir", o.dir, "--out folder of auvnav compare, run, train-sac or train-offline")
      ->required();
  r->add_option("--out", o.out, "HTML file (default DIR/report.html)");
}

namespace {

struct ReportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReportError(path.string() + ": missing or unreadable");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

json read_json(const fs::path& path) {
  try {
    return json::parse(read_text(path));
  } catch (const json::exception& e) {
    throw ReportError(path.string() + ": not JSON (" + e.what() + ")");
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char ch : line) {
    if (ch == ',')
      out.emplace_back();
    else if (ch != '\r')
      out.back() += ch;
  }
  return out;
}

// A CSV of results as rows of objects: numbers as numbers, the rest as text. Each row must have
// the header's fields, and `required` columns must be there.
json read_table(const fs::path& path, const std::vector<std::string>& required) {
  std::istringstream in(read_text(path));
  std::string line;
  if (!std::getline(in, line) || line.empty()) throw ReportError(path.string() + ": empty");
  const std::vector<std::string> header = split(line);
  for (const std::string& r : required)
    if (std::find(header.begin(), header.end(), r) == header.end())
      throw ReportError(path.string() + ":1: no column '" + r + "'");
  json rows = json::array();
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> fields = split(line);
    if (fields.size() != header.size())
      throw ReportError(path.string() + ":" + std::to_string(number) + ": " +
                        std::to_string(fields.size()) + " fields, expected " +
                        std::to_string(header.size()) + " (cut short?)");
    json row;
    for (std::size_t i = 0; i < header.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(fields[i].c_str(), &end);
      if (!fields[i].empty() && *end == '\0' && header[i] != "controller")
        row[header[i]] = v;
      else
        row[header[i]] = fields[i];
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

// A tracks/ file's flights: each with its columns, `samples` float32 values each.
void check_tracks(const fs::path& path, const json& file) {
  const auto fail = [&](const std::string& what) {
    throw ReportError(path.string() + ": " + what);
  };
  if (!file.is_object() || !file.contains("scene") || !file.contains("tracks") ||
      !file["tracks"].is_array())
    fail("expected keys task, scene, tracks (written by compare --trajectories all)");
  for (const json& t : file["tracks"]) {
    if (!t.contains("controller") || !t.contains("samples") || !t["samples"].is_number_unsigned())
      fail("a track without controller or samples");
    const std::size_t bytes = t["samples"].get<std::size_t>() * 4;
    for (const char* key : {"t", "x", "y", "z", "yaw", "pitch", "clearance"}) {
      if (!t.contains(key) || !t[key].is_string() ||
          t[key].get_ref<const std::string&>().size() != (bytes + 2) / 3 * 4)
        fail("track of " + t["controller"].dump() + ": column '" + key + "' is not " +
             std::to_string(t["samples"].get<std::size_t>()) + " float32 values (cut short?)");
    }
  }
}

// Everything the page shows, as one JSON object.
json report_data(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw ReportError(dir.string() + ": no such folder");
  if (!fs::exists(dir / "summary.json")) {
    throw ReportError(dir.string() +
                      ": not a comparison, a run or a training run: no summary.json, "
                      "trajectory.csv or train.csv (expected the --out folder of auvnav compare, "
                      "run, train-sac or train-offline)");
  }
  json data;
  data["about"] = read_json(dir / "summary.json");
  data["summary"] = read_table(dir / "summary.csv", {"controller", "episodes", "success_rate"});
  data["episodes"] =
      read_table(dir / "episodes.csv", {"task", "controller", "status", "min_clearance_m"});
  std::set<int> tasks;
  for (const json& e : data["episodes"]) {
    if (!e["task"].is_number())
      throw ReportError((dir / "episodes.csv").string() + ": task '" + e["task"].dump() +
                        "' is not a number");
    tasks.insert(e["task"].get<int>());
  }
  data["tracks"] = json::object();
  const fs::path tracks = dir / "tracks";
  if (fs::is_directory(tracks)) {
    for (const int task : tasks) {
      const fs::path file = tracks / track_file_name(task);
      if (!fs::exists(file))
        throw ReportError(file.string() + ": missing (episodes.csv has task " +
                          std::to_string(task) + "; compare --trajectories all records it)");
      json t = read_json(file);
      check_tracks(file, t);
      data["tracks"][std::to_string(task)] = std::move(t);
    }
  }
  return data;
}

// trajectory.csv of a run folder as the steps the track keeps: time, position, pitch, yaw and
// clearance of each row (columns as missions::trajectory_csv writes them).
std::vector<missions::StepRecord> read_trajectory(const fs::path& path) {
  std::istringstream in(read_text(path));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  const std::vector<std::string> want = {"time_s", "x_m", "y_m", "z_m", "pitch_rad", "yaw_rad"};
  if (header.size() < 18 || !std::equal(want.begin(), want.end(), header.begin()) ||
      header[17] != "clearance_m")
    throw ReportError(path.string() + ":1: not the header of an auvnav run's trajectory.csv");
  std::vector<missions::StepRecord> steps;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::vector<std::string> f = split(line);
    if (f.size() != header.size())
      throw ReportError(path.string() + ":" + std::to_string(number) + ": " +
                        std::to_string(f.size()) + " fields, expected " +
                        std::to_string(header.size()) + " (cut short?)");
    missions::StepRecord s;
    s.state.time = std::strtod(f[0].c_str(), nullptr);
    s.state.position = {std::strtod(f[1].c_str(), nullptr), std::strtod(f[2].c_str(), nullptr),
                        std::strtod(f[3].c_str(), nullptr)};
    s.state.pitch = std::strtod(f[4].c_str(), nullptr);
    s.state.yaw = std::strtod(f[5].c_str(), nullptr);
    s.clearance = std::strtod(f[17].c_str(), nullptr);
    steps.push_back(s);
  }
  return steps;
}

// An auvnav run folder as a comparison of one task and one controller: its tables written by
// missions::write_comparison and its track as compare records it, in a scratch folder.
json run_report_data(const fs::path& dir) {
  const fs::path summary = dir / "summary.json";
  const json s = read_json(summary);
  missions::EpisodeRecord r;
  missions::EpisodeResult flight;
  json about;
  try {
    r.controller = s.at("controller").get<std::string>();
    const auto status = missions::episode_status_from_string(s.at("status").get<std::string>());
    if (!status) throw ReportError(summary.string() + ": status: " + s.at("status").dump());
    missions::EpisodeSummary& m = r.summary;
    m.status = *status;
    m.detail = s.value("detail", "");
    m.targets_reached = s.at("targets_reached").get<int>();
    m.target_count = s.at("targets").get<int>();
    m.min_clearance = s.at("min_clearance_m").get<double>();
    m.path_length = s.at("path_length_m").get<double>();
    m.straight_line = s.at("straight_line_m").get<double>();
    m.steps = s.at("steps").get<int>();
    m.sim_time = s.at("sim_time_s").get<double>();
    m.controller_seconds = s.at("controller_us_per_step").get<double>() * m.steps * 1e-6;
    about = {{"suite", s.value("source", "")},
             {"seed", s.at("seed")},
             {"episodes", 1},
             {"command", "auvnav run " + s.value("source", std::string("MISSION")) +
                             " --controller " + r.controller}};
  } catch (const json::exception& e) {
    throw ReportError(summary.string() + ": " + e.what() + " (an auvnav run's summary.json?)");
  }
  flight.summary = r.summary;
  flight.trajectory = read_trajectory(dir / "trajectory.csv");
  const json scene = read_json(dir / "scene.json");
  const fs::path scratch =
      fs::temp_directory_path() / ("auvnav-report-" + std::to_string(::getpid()));
  fs::remove_all(scratch);
  missions::write_comparison(scratch.string(), {r}, {r.controller}, about);
  fs::create_directories(scratch / "tracks");
  const json track = {{"task", 0},
                      {"mission", s.value("mission", "")},
                      {"scene", scene},
                      {"tracks", json::array({track_json(r.controller, flight)})}};
  sim::write_file_atomically(scratch / "tracks" / track_file_name(0), track.dump());
  json data;
  try {
    data = report_data(scratch);
  } catch (...) {
    fs::remove_all(scratch);
    throw;
  }
  fs::remove_all(scratch);
  data["about"]["kind"] = "run";
  data["about"]["folder"] = dir.string();
  return data;
}

// A training run's folder (train-sac, train-offline): its train.csv and, when there is one,
// eval.csv, for the curves.
json training_report_data(const fs::path& dir) {
  json data = {{"about", {{"kind", "training"}, {"folder", dir.string()}}},
               {"summary", json::array()},
               {"episodes", json::array()},
               {"tracks", json::object()}};
  // The columns in the files' order (a JSON object's keys are sorted): the first is the x axis.
  const auto columns = [](const fs::path& path) {
    std::istringstream in(read_text(path));
    std::string line;
    std::getline(in, line);
    return split(line);
  };
  data["train"] = read_table(dir / "train.csv", {"wall_s"});
  data["train_columns"] = columns(dir / "train.csv");
  const bool evaluated = fs::exists(dir / "eval.csv");
  data["eval"] =
      evaluated ? read_table(dir / "eval.csv", {"episodes", "successes", "wall_s"}) : json::array();
  data["eval_columns"] = evaluated ? json(columns(dir / "eval.csv")) : json::array();
  return data;
}

// JSON inside a <script> element, where "</script" or "<!--" would end or change it: '<' occurs
// only inside strings, where \u003c reads back as '<'.
std::string script_safe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char ch : text)
    out += ch == '<' ? std::string("\\u003c") : std::string(1, ch);
  return out;
}

void replace(std::string& page, const std::string& mark, const std::string& with) {
  const std::size_t at = page.find(mark);
  if (at == std::string::npos) throw std::logic_error("report template: no " + mark);
  page.replace(at, mark.size(), with);
}

}  // namespace

int run_report_command(const ReportOptions& o) {
  const fs::path out = o.out.empty() ? fs::path(o.dir) / "report.html" : fs::path(o.out);
  json data;
  try {
    const fs::path dir(o.dir);
    const bool comparison = fs::exists(dir / "episodes.csv");
    if (!comparison && fs::exists(dir / "trajectory.csv"))
      data = run_report_data(dir);
    else if (!comparison && fs::exists(dir / "train.csv") && !fs::exists(dir / "summary.json"))
      data = training_report_data(dir);
    else
      data = report_data(dir);
  } catch (const ReportError& e) {
    std::fprintf(stderr, "auvnav report: %s\n", e.what());
    return 1;
  }
  std::string page = report_assets::page();
  replace(page, "/*@STYLE@*/", report_assets::style());
  replace(page, "/*@THREE@*/", report_assets::three());
  replace(page, "/*@ORBIT@*/", report_assets::orbit_controls());
  replace(page, "/*@REPORT@*/", report_assets::script());
  replace(page, "@DATA@", script_safe(data.dump()));
  sim::write_file_atomically(out, page);
  if (data["about"].value("kind", "") == "training")
    std::printf("wrote %s (%.1f MB; %zu training rows, %zu evaluations)\n", out.string().c_str(),
                static_cast<double>(page.size()) / 1e6, data["train"].size(), data["eval"].size());
  else
    std::printf("wrote %s (%.1f MB; %zu episodes, tracks of %zu tasks)\n", out.string().c_str(),
                static_cast<double>(page.size()) / 1e6, data["episodes"].size(),
                data["tracks"].size());
  return 0;
}

}  // namespace auvnav::apps
