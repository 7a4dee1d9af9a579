#include <cmath>
#include <sstream>

#include <auvnav/controllers/parameters.hpp>

namespace auvnav::controllers {

std::string to_string(const ParameterValue& v) {
  std::ostringstream s;
  if (const auto* b = std::get_if<bool>(&v)) s << (*b ? "true" : "false");
  if (const auto* d = std::get_if<double>(&v)) s << *d;
  if (const auto* t = std::get_if<std::string>(&v)) s << '"' << *t << '"';
  if (const auto* l = std::get_if<std::vector<double>>(&v)) {
    s << '[';
    for (std::size_t i = 0; i < l->size(); ++i)
      s << (i ? ", " : "") << (*l)[i];
    s << ']';
  }
  return s.str();
}

const ParameterValue* Parameters::find(const std::string& key) const {
  used_.insert(key);
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second;
}

void Parameters::fail(const std::string& key, const std::string& message) const {
  throw ConfigError((owner_.empty() ? "" : owner_ + ": ") + "parameter '" + key +
                    "' = " + to_string(values_.at(key)) + ": " + message);
}

double Parameters::number(const std::string& key, double fallback) const {
  const ParameterValue* v = find(key);
  if (!v) return fallback;
  const auto* d = std::get_if<double>(v);
  if (!d) fail(key, "expected a number");
  if (!std::isfinite(*d)) fail(key, "expected a finite number");
  return *d;
}

double Parameters::number_in(const std::string& key, double fallback, double lo, double hi) const {
  const double d = number(key, fallback);
  if (has(key) && (d < lo || d > hi)) {
    std::ostringstream range;
    range << "expected a number in [" << lo << ", " << hi << "]";
    fail(key, range.str());
  }
  return d;
}

long Parameters::whole_in(const std::string& key, long fallback, double lo, double hi) const {
  const double d = number_in(key, static_cast<double>(fallback), lo, hi);
  if (d != std::floor(d)) fail(key, "expected a whole number");
  return static_cast<long>(d);
}

bool Parameters::flag(const std::string& key, bool fallback) const {
  const ParameterValue* v = find(key);
  if (!v) return fallback;
  const auto* b = std::get_if<bool>(v);
  if (!b) fail(key, "expected true or false");
  return *b;
}

std::string Parameters::text(const std::string& key, const std::string& fallback) const {
  const ParameterValue* v = find(key);
  if (!v) return fallback;
  const auto* t = std::get_if<std::string>(v);
  if (!t) fail(key, "expected a string");
  return *t;
}

std::vector<double> Parameters::numbers(const std::string& key,
                                        const std::vector<double>& fallback) const {
  const ParameterValue* v = find(key);
  if (!v) return fallback;
  if (const auto* l = std::get_if<std::vector<double>>(v)) return *l;
  fail(key, "expected a list of numbers");
}

std::map<std::string, std::string> Parameters::passthrough(const std::string& prefix) const {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : values_) {
    if (key.rfind(prefix, 0) != 0) continue;
    used_.insert(key);
    std::string text = to_string(value);
    if (const auto* t = std::get_if<std::string>(&value)) text = *t;
    out[key.substr(prefix.size())] = text;
  }
  return out;
}

void Parameters::require_all_used() const {
  std::vector<std::string> unknown;
  for (const auto& [key, value] : values_) {
    if (!used_.count(key)) unknown.push_back(key);
  }
  if (unknown.empty()) return;
  std::string msg = (owner_.empty() ? "" : owner_ + ": ") + "unknown parameter";
  msg += unknown.size() > 1 ? "s " : " ";
  for (std::size_t i = 0; i < unknown.size(); ++i)
    msg += (i ? ", '" : "'") + unknown[i] + "'";
  msg += " (known: ";
  bool first = true;
  for (const std::string& k : used_) {  // every key an accessor asked for
    msg += (first ? "" : ", ") + k;
    first = false;
  }
  throw ConfigError(msg + ")");
}

}  // namespace auvnav::controllers
