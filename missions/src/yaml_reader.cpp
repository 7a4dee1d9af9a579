#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <auvnav/missions/mission.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::missions::detail {

std::string join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

YAML::Node parse_yaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw MissionError({source + ":" + std::to_string(e.mark.line + 1) + ":" +
                        std::to_string(e.mark.column + 1) + ": not valid YAML: " + e.msg});
  }
}

std::string read_text_file(const std::string& path, const std::string& what) {
  try {
    sim::check_input_file(path, "a " + what, std::uintmax_t(256) << 20);
  } catch (const std::runtime_error& e) {
    throw MissionError({e.what()});
  }
  std::ifstream in(path);
  if (!in) throw MissionError({path + ": cannot open the " + what});
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string YamlReader::where(const YAML::Node& at) const {
  std::ostringstream s;
  s << source_;
  if (at.IsDefined() && at.Mark().line >= 0)
    s << ":" << at.Mark().line + 1 << ":" << at.Mark().column + 1;
  return s.str();
}

void YamlReader::problem(const YAML::Node& at, const std::string& path,
                         const std::string& message) {
  problems_.push_back(where(at) + ": " + (path.empty() ? "(document)" : path) + ": " + message);
}

void YamlReader::problem_naming_key(const YAML::Node& at, const std::string& message) {
  problems_.push_back(where(at) + ": " + message);
}

bool YamlReader::expect_map(const YAML::Node& node, const std::string& path,
                            const std::set<std::string>& known) {
  if (!node.IsMap()) {
    problem(node, path, "expected a mapping of keys to values");
    return false;
  }
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>("");
    if (!seen.insert(key).second)
      problem(kv.first, join(path, key), "given twice (only one value may be given)");
    if (!known.count(key)) {
      std::string list;
      for (const std::string& k : known)
        list += (list.empty() ? "" : ", ") + k;
      problem(kv.first, join(path, key), "unknown key (expected one of: " + list + ")");
    }
  }
  return true;
}

std::optional<double> YamlReader::number(const YAML::Node& map, const std::string& key,
                                         const std::string& path, bool required, double lo,
                                         double hi) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined() || n.IsNull()) {
    if (required) problem(map, p, "missing (expected a number)");
    return std::nullopt;
  }
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    problem(n, p,
            "'" + (n.IsScalar() ? n.Scalar() : std::string("(not a scalar)")) +
                "' is not a finite number");
    return std::nullopt;
  }
  if (v < lo || v > hi) {
    std::ostringstream m;
    m << v << " is out of range (expected " << lo << " to " << hi << ")";
    problem(n, p, m.str());
    return std::nullopt;
  }
  return v;
}

std::optional<int> YamlReader::whole_number(const YAML::Node& map, const std::string& key,
                                            const std::string& path, bool required, double lo,
                                            double hi) {
  const std::optional<double> v = number(map, key, path, required, lo, hi);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v)) {
    problem(map[key], join(path, key), "'" + map[key].Scalar() + "' is not a whole number");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

std::optional<std::string> YamlReader::plain_name(const YAML::Node& map, const std::string& key,
                                                  const std::string& path) {
  const std::optional<std::string> name = text(map, key, path, false);
  if (!name) return std::nullopt;
  const bool control = std::any_of(name->begin(), name->end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x20; });
  if (name->empty() || *name == "." || *name == ".." || control ||
      name->find_first_of("/\\") != std::string::npos) {
    problem(map[key], join(path, key),
            "'" + *name +
                "' cannot name output files (expected a name without '/', '\\', "
                "control characters, and not '.' or '..')");
    return std::nullopt;
  }
  return name;
}

std::optional<std::string> YamlReader::text(const YAML::Node& map, const std::string& key,
                                            const std::string& path, bool required) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined() || n.IsNull()) {
    if (required) problem(map, p, "missing (expected a string)");
    return std::nullopt;
  }
  if (!n.IsScalar()) {
    problem(n, p, "expected a string");
    return std::nullopt;
  }
  return n.Scalar();
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& map,
                                                       const std::string& key,
                                                       const std::string& path, std::size_t size,
                                                       bool required) {
  const YAML::Node n = map[key];
  const std::string p = join(path, key);
  if (!n.IsDefined() || n.IsNull()) {
    if (required)
      problem(map, p, "missing (expected a list of " + std::to_string(size) + " numbers)");
    return std::nullopt;
  }
  if (!n.IsSequence() || (size > 0 && n.size() != size)) {
    problem(n, p, "expected a list of " + std::to_string(size) + " numbers");
    return std::nullopt;
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    double v = 0;
    if (!n[i].IsScalar() || !YAML::convert<double>::decode(n[i], v) || !std::isfinite(v)) {
      problem(n[i], p + "[" + std::to_string(i) + "]", "not a finite number");
      return std::nullopt;
    }
    out.push_back(v);
  }
  return out;
}

std::optional<sim::Vec3> YamlReader::vec3(const YAML::Node& map, const std::string& key,
                                          const std::string& path, bool required) {
  const auto v = numbers(map, key, path, 3, required);
  if (!v) return std::nullopt;
  return sim::Vec3((*v)[0], (*v)[1], (*v)[2]);
}

std::optional<bool> YamlReader::flag(const YAML::Node& map, const std::string& key,
                                     const std::string& path) {
  const YAML::Node n = map[key];
  if (!n.IsDefined() || n.IsNull()) return std::nullopt;
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    problem(n, join(path, key), "expected true or false");
    return std::nullopt;
  }
  return v;
}

}  // namespace auvnav::missions::detail
