// A checked walk over a YAML document: every access names its key path, wrong types and unknown
// keys become "file:line:column: path: expected ..." problems, collected rather than thrown one
// by one, so that a user sees every mistake in a file at once.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include <auvnav/maps/sonar.hpp>
#include <auvnav/sim/types.hpp>

namespace auvnav::missions::detail {

class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  std::vector<std::string>& problems() { return problems_; }
  void problem(const YAML::Node& at, const std::string& path, const std::string& message);
  // A message that names its key itself, as a validator's "sonar: max_range = -1, expected ...".
  void problem_naming_key(const YAML::Node& at, const std::string& message);

  // Reports keys of `map` not in `known`, keys given twice (YAML readers keep one of them
  // silently) and a non-map node.
  bool expect_map(const YAML::Node& node, const std::string& path,
                  const std::set<std::string>& known);

  std::optional<double> number(const YAML::Node& map, const std::string& key,
                               const std::string& path, bool required, double lo = -1e300,
                               double hi = 1e300);
  // A number that must be whole (a count, a step limit): 2.5 is reported, not truncated.
  std::optional<int> whole_number(const YAML::Node& map, const std::string& key,
                                  const std::string& path, bool required, double lo, double hi);
  // A name that output folders and files are named by: text without '/', '\\' or control
  // characters, not "." or ".." (a name "../x" wrote outside the output folder).
  std::optional<std::string> plain_name(const YAML::Node& map, const std::string& key,
                                        const std::string& path);
  std::optional<std::string> text(const YAML::Node& map, const std::string& key,
                                  const std::string& path, bool required);
  std::optional<sim::Vec3> vec3(const YAML::Node& map, const std::string& key,
                                const std::string& path, bool required);
  std::optional<std::vector<double>> numbers(const YAML::Node& map, const std::string& key,
                                             const std::string& path, std::size_t size,
                                             bool required);
  std::optional<bool> flag(const YAML::Node& map, const std::string& key, const std::string& path);

 private:
  std::string where(const YAML::Node& at) const;
  std::string source_;
  std::vector<std::string> problems_;
};

std::string join(const std::string& path, const std::string& key);

// A mission's sonar block at `path` (a mission's "sonar", a suite's "template.sonar"): `default`
// or a mapping of SonarSpec's fields, the others left at their defaults. Each field is checked
// with maps::validate_sonar and a bad one reported at its own line.
void read_sonar(YamlReader& r, const YAML::Node& n, const std::string& path,
                std::optional<maps::SonarSpec>& sonar);

// Parses YAML text; a syntax error is a MissionError at its file, line and column.
YAML::Node parse_yaml(const std::string& text, const std::string& source);

// The whole file as text; a MissionError naming it (and what it should have been) if unreadable.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace auvnav::missions::detail
