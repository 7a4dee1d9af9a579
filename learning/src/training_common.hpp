// What both trainers (train_sac.cpp, train_cql.cpp) share: reading configs with messages that
// name the file, line and key; timestamps; Ctrl-C; the checkpoint pointer. Private to learning.
#pragma once

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

#include <yaml-cpp/yaml.h>

#include <auvnav/learning/reward.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning::detail {

inline std::atomic<bool> g_interrupted{false};
inline void on_sigint(int) {
  g_interrupted = true;
}

// Reads `key` into `out` if present; throws naming the file, line and key on a bad value.
template <class T>
inline void read(const YAML::Node& n, const char* key, T& out, const std::string& where) {
  const YAML::Node v = n[key];
  if (!v.IsDefined()) return;
  try {
    out = v.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(where + ":" + std::to_string(v.Mark().line + 1) + ": " + key + ": '" +
                             (v.IsScalar() ? v.Scalar() : "") + "' has the wrong type");
  }
}

inline void check_keys(const YAML::Node& n, const std::set<std::string>& known,
                       const std::string& where, const std::string& section) {
  if (!n.IsMap()) throw std::runtime_error(where + ": " + section + ": expected a mapping");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) {
      throw std::runtime_error(where + ":" + std::to_string(kv.first.Mark().line + 1) + ": " +
                               (section.empty() ? "" : section + ".") + k + ": unknown key");
    }
  }
}

inline std::string hostname_free_time() {
  const auto t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

inline std::string fmt_duration(double s) {
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600),
                  static_cast<int>(s / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
  return buf;
}

RewardSettings read_reward(const YAML::Node& r, const std::string& path);

// The config file as YAML; throws naming the file (and line) when it cannot be read or parsed.
inline YAML::Node load_config_file(const std::string& path) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the training config");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) +
                             ": not valid YAML: " + e.msg);
  }
}

// validation: {suite, episodes}, the suite relative to the config's folder.
inline void read_validation(const YAML::Node& root, const std::string& path, std::string& suite,
                            int& episodes) {
  const YAML::Node v = root["validation"];
  if (!v.IsDefined()) return;
  check_keys(v, {"suite", "episodes"}, path, "validation");
  std::string file;
  read(v, "suite", file, path);
  if (!file.empty()) suite = (std::filesystem::path(path).parent_path() / file).string();
  read(v, "episodes", episodes, path);
}

// Appends one row to a CSV log, writing the header first when the file is new.
inline void append_csv_row(const std::filesystem::path& file, const std::string& header,
                           const std::string& row) {
  const bool fresh = !std::filesystem::exists(file);
  std::ofstream f(file, std::ios::app);
  if (fresh) f << header << "\n";
  f << row << "\n";
}

// On resume: drops the rows of a CSV log whose first column (updates or env steps) is past the
// checkpoint's `count`, and any line that is no row (one cut short, with no newline). A run killed
// between checkpoints had logged them, and training them again would log them twice.
inline void drop_rows_after(const std::filesystem::path& file, long count) {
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

// The checkpoint folder named by out/checkpoints/latest, or empty when there is none.
inline std::string latest_checkpoint(const std::filesystem::path& out) {
  std::ifstream in(out / "checkpoints" / "latest");
  std::string name;
  std::getline(in, name);
  return name;
}

// Makes checkpoints/<name> the latest (written last: a checkpoint is complete once `latest`
// names it) and removes the previous one.
inline void commit_checkpoint(const std::filesystem::path& out, const std::string& name) {
  const std::string previous = latest_checkpoint(out);
  sim::write_file_atomically(out / "checkpoints" / "latest", name + "\n");
  if (!previous.empty() && previous != name)
    std::filesystem::remove_all(out / "checkpoints" / previous);
}

}  // namespace auvnav::learning::detail
