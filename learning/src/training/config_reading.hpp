// Reading training configs with messages that name the file, line and key (private to
// learning): what the online and offline configs share.
#pragma once

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <auvnav/learning/mdp/reward.hpp>
#include <auvnav/learning/training/training.hpp>

namespace auvnav::learning::detail {

// Where a value of the config came from, for messages: "FILE:LINE", or "--set KEY=VALUE" for a
// value given on the command line (its YAML marks count lines of the --set text, not the file's).
std::string place(const std::string& path, const YAML::Node& at);

// Reads `key` into `out` if present; throws naming the file, line and key on a bad value.
template <class T>
inline void read(const YAML::Node& n, const char* key, T& out, const std::string& where) {
  const YAML::Node v = n[key];
  if (!v.IsDefined()) return;
  try {
    out = v.as<T>();
  } catch (const YAML::Exception&) {
    throw std::runtime_error(place(where, v) + ": " + key + ": '" +
                             (v.IsScalar() ? v.Scalar() : "") + "' has the wrong type");
  }
}

// read(), then checks lo <= value <= hi (NaN fails): throws naming the file, line, key, the value
// and the range.
template <class T>
inline void read_in(const YAML::Node& n, const char* key, T& out, const std::string& where,
                    double lo, double hi) {
  read(n, key, out, where);
  const YAML::Node v = n[key];
  const double x = static_cast<double>(out);
  if (v.IsDefined() && !(x >= lo && x <= hi)) {
    std::ostringstream m;
    m << place(where, v) << ": " << key << " = " << v.Scalar() << ": expected " << lo << " to "
      << hi;
    throw std::runtime_error(m.str());
  }
}

inline void check_keys(const YAML::Node& n, const std::set<std::string>& known,
                       const std::string& where, const std::string& section) {
  if (!n.IsMap()) throw std::runtime_error(where + ": " + section + ": expected a mapping");
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    if (!known.count(k)) {
      throw std::runtime_error(place(where, kv.first) + ": " +
                               (section.empty() ? "" : section + ".") + k + ": unknown key");
    }
  }
}

RewardSettings read_reward(const YAML::Node& r, const std::string& path);

// The config file as YAML, with its `base:` chain merged under it (a key of the file replaces the
// base's, a mapping merges into the base's, `key: null` removes the base's) and then the
// overrides applied (`--set key=null` removes a key). Paths in every file
// of the chain are relative to the folder of the file named here. @throws std::runtime_error
// naming the file (and line) when it cannot be read or parsed, or an override is malformed.
YAML::Node load_config_file(const std::string& path, const ConfigOverrides& overrides = {});

// A section of numbers and booleans (and words for the keys that name a choice) as JSON, for
// the settings' from_json. @throws std::runtime_error naming the file, line and key.
nlohmann::json read_section(const YAML::Node& root, const char* name, const std::string& path,
                            const std::set<std::string>& word_keys = {});

// `parse` (a settings' from_json) over section `name`; its complaint about "name.key" is given
// the place of that key (the section's when the key is not in it).
template <class Parse>
auto read_section_settings(const YAML::Node& root, const char* name, const std::string& path,
                           Parse parse, const std::set<std::string>& word_keys = {}) {
  const nlohmann::json section = read_section(root, name, path, word_keys);
  try {
    return parse(section);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what(), prefix = std::string(name) + ".";
    YAML::Node at = root[name];
    if (what.rfind(prefix, 0) == 0) {
      const std::size_t end = what.find_first_of(" :=", prefix.size());
      const YAML::Node key = at[what.substr(prefix.size(), end - prefix.size())];
      if (key.IsDefined()) at.reset(key);
    }
    throw std::runtime_error(place(path, at) + ": " + what);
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
  if (episodes < 1)
    throw std::runtime_error(place(path, v["episodes"]) + ": validation.episodes: " +
                             std::to_string(episodes) + ", expected a whole number >= 1");
}

}  // namespace auvnav::learning::detail
