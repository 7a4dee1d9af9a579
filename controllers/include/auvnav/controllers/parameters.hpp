// Named controller parameters, as a mission file or the command line gives them. Typed access
// records which keys were read, so that a misspelt key is an error and not a silent default.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace auvnav::controllers {

using ParameterValue = std::variant<bool, double, std::string, std::vector<double>>;

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Parameters {
 public:
  Parameters() = default;
  explicit Parameters(std::map<std::string, ParameterValue> values, std::string owner = "")
      : values_(std::move(values)), owner_(std::move(owner)) {}

  void set(const std::string& key, ParameterValue value) { values_[key] = std::move(value); }
  bool has(const std::string& key) const { return values_.count(key) > 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }
  void set_owner(std::string owner) { owner_ = std::move(owner); }

  // The value of `key`, or `fallback` when absent. Throws ConfigError naming the key, the value
  // and the expected type or range when the value does not fit.
  double number(const std::string& key, double fallback) const;
  double number_in(const std::string& key, double fallback, double lo, double hi) const;
  // A count or a seed: number_in that also refuses a fraction (2.5 proposals is a mistake to
  // report, not to truncate).
  long whole_in(const std::string& key, long fallback, double lo, double hi) const;
  bool flag(const std::string& key, bool fallback) const;
  std::string text(const std::string& key, const std::string& fallback) const;
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback) const;

  // Every key that starts with `prefix`, with the prefix removed and the value as text (numbers
  // printed exactly), marked as read: for settings passed through to another library (OMPL's
  // planner parameters, "ompl.range: 5").
  std::map<std::string, std::string> passthrough(const std::string& prefix) const;

  // Throws ConfigError listing every key that no accessor read (call after configuring).
  void require_all_used() const;

 private:
  const ParameterValue* find(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  std::map<std::string, ParameterValue> values_;
  std::string owner_;  // "controller pid_apf", for messages
  mutable std::set<std::string> used_;
};

std::string to_string(const ParameterValue& v);

}  // namespace auvnav::controllers
