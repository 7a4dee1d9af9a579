#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <auvnav/learning/agents/settings.hpp>

#include "nn/critic_pass.hpp"

namespace auvnav::learning {
namespace {

// Settings' values by key, each refused naming "section.key", its value and what was expected.
[[noreturn]] void refuse(const std::string& name, const nlohmann::json& v,
                         const std::string& expected) {
  throw std::runtime_error(name + " = " + v.dump() + ": expected " + expected);
}

int whole_in(const nlohmann::json& v, const std::string& name, int lo, int hi) {
  const double x = v.get<double>();
  if (!(x >= lo && x <= hi) || x != std::floor(x))
    refuse(name, v, "a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  return static_cast<int>(x);
}

double at_least_zero(const nlohmann::json& v, const std::string& name) {
  const double x = v.get<double>();
  if (!(x >= 0 && std::isfinite(x)))
    refuse(name, v, "a finite " + name.substr(name.find('.') + 1) + " >= 0");
  return x;
}

double positive(const nlohmann::json& v, const std::string& name) {
  const double x = v.get<double>();
  if (!(x > 0 && std::isfinite(x))) refuse(name, v, "a number > 0");
  return x;
}

// lo < x < hi, or lo < x <= hi when `upper_closed`; lo <= x when `lower_closed`.
double between(const nlohmann::json& v, const std::string& name, double lo, double hi,
               bool lower_closed, bool upper_closed) {
  const double x = v.get<double>();
  const bool ok = (lower_closed ? x >= lo : x > lo) && (upper_closed ? x <= hi : x < hi);
  if (!ok) {
    std::ostringstream range;
    range << lo << (lower_closed ? " <= " : " < ") << name.substr(name.find('.') + 1)
          << (upper_closed ? " <= " : " < ") << hi;
    refuse(name, v, range.str());
  }
  return x;
}

}  // namespace

nlohmann::json SacConfig::to_json() const {
  return {{"hidden", hidden},
          {"layers", layers},
          {"actor_lr", actor_lr},
          {"critic_lr", critic_lr},
          {"alpha_lr", alpha_lr},
          {"gamma", gamma},
          {"tau", tau},
          {"target_entropy", target_entropy},
          {"initial_alpha", initial_alpha},
          {"batch", batch},
          {"critics", critics},
          {"action_repeat", action_repeat},
          {"bfloat16", bfloat16},
          {"policy_average", policy_average},
          {"batch_shards", batch_shards}};
}

SacConfig SacConfig::from_json(const nlohmann::json& j) {
  SacConfig c;
  for (const auto& [key, value] : j.items()) {
    if (key == "bfloat16") {
      if (!value.is_boolean()) throw std::runtime_error("sac.bfloat16: expected true or false");
      c.bfloat16 = value.get<bool>();
      continue;
    }
    if (!value.is_number()) throw std::runtime_error("sac." + key + ": expected a number");
    const std::string name = "sac." + key;
    if (key == "hidden")
      c.hidden = whole_in(value, name, 1, 65536);
    else if (key == "layers")
      c.layers = whole_in(value, name, 1, 64);
    else if (key == "actor_lr")
      c.actor_lr = positive(value, name);
    else if (key == "critic_lr")
      c.critic_lr = positive(value, name);
    else if (key == "alpha_lr")
      c.alpha_lr = positive(value, name);
    else if (key == "gamma")
      c.gamma = between(value, name, 0, 1, false, false);
    else if (key == "tau")
      c.tau = between(value, name, 0, 1, false, true);
    else if (key == "target_entropy")
      c.target_entropy = between(value, name, -1e6, 1e6, true, true);
    else if (key == "initial_alpha")
      c.initial_alpha = positive(value, name);
    else if (key == "batch")
      c.batch = whole_in(value, name, 1, 10000000);
    else if (key == "critics")
      c.critics = whole_in(value, name, 2, 64);
    else if (key == "action_repeat")
      c.action_repeat = whole_in(value, name, 1, 1000);
    else if (key == "policy_average")
      c.policy_average = between(value, name, 0, 1, true, true);
    else if (key == "batch_shards")
      c.batch_shards = whole_in(value, name, 1, 16);
    else
      throw std::runtime_error("sac." + key + ": unknown key");
  }
  if (c.batch_shards > c.batch)
    throw std::runtime_error("sac.batch_shards = " + std::to_string(c.batch_shards) +
                             ": expected at most sac.batch (" + std::to_string(c.batch) + ")");
  if (c.bfloat16 && !cpu_has_bf16_matmul())
    throw std::runtime_error(
        "sac.bfloat16: this CPU has no bfloat16 matrix instructions (AMX-BF16 or "
        "AVX512-BF16), where bfloat16 would only be slower; set it to false");
  return c;
}

nlohmann::json CqlConfig::to_json() const {
  return {{"weight", weight},         {"sampled_actions", sampled_actions}, {"lagrange", lagrange},
          {"target_gap", target_gap}, {"backup_entropy", backup_entropy},   {"bc_steps", bc_steps},
          {"bc_weight", bc_weight}};
}

CqlConfig CqlConfig::from_json(const nlohmann::json& j) {
  CqlConfig c;
  for (const auto& [key, value] : j.items()) {
    const bool flag = key == "lagrange" || key == "backup_entropy";
    if (flag ? !value.is_boolean() : !value.is_number())
      throw std::runtime_error("cql." + key +
                               (flag ? ": expected true or false" : ": expected a number"));
    const std::string name = "cql." + key;
    if (key == "weight")
      c.weight = positive(value, name);
    else if (key == "sampled_actions")
      c.sampled_actions = whole_in(value, name, 1, 1024);
    else if (key == "lagrange")
      c.lagrange = value.get<bool>();
    else if (key == "target_gap")
      c.target_gap = between(value, name, -1e9, 1e9, true, true);
    else if (key == "backup_entropy")
      c.backup_entropy = value.get<bool>();
    else if (key == "bc_steps")
      c.bc_steps = whole_in(value, name, 0, 2000000000);
    else if (key == "bc_weight")
      c.bc_weight = at_least_zero(value, name);
    else
      throw std::runtime_error("cql." + key + ": unknown key");
  }
  return c;
}

nlohmann::json IqlConfig::to_json() const {
  nlohmann::json j = {
      {"expectile", expectile},
      {"temperature", temperature},
      {"max_weight", max_weight},
      {"extraction", extraction == Extraction::kMaxQ ? "max_q" : "weighted_cloning"}};
  if (extraction == Extraction::kMaxQ) j["bc_weight"] = bc_weight;
  return j;
}

IqlConfig IqlConfig::from_json(const nlohmann::json& j) {
  IqlConfig c;
  bool bc_weight_set = false;
  for (const auto& [key, value] : j.items()) {
    if (key == "extraction") {
      const std::string name = value.is_string() ? value.get<std::string>() : "";
      if (name == "weighted_cloning")
        c.extraction = Extraction::kWeightedCloning;
      else if (name == "max_q")
        c.extraction = Extraction::kMaxQ;
      else
        throw std::runtime_error("iql.extraction: expected weighted_cloning or max_q, got " +
                                 value.dump());
      continue;
    }
    if (!value.is_number()) throw std::runtime_error("iql." + key + ": expected a number");
    const std::string name = "iql." + key;
    if (key == "bc_weight") {
      c.bc_weight = at_least_zero(value, name);
      bc_weight_set = true;
    } else if (key == "expectile")
      c.expectile = between(value, name, 0, 1, false, false);
    else if (key == "temperature")
      c.temperature = at_least_zero(value, name);
    else if (key == "max_weight")
      c.max_weight = positive(value, name);
    else
      throw std::runtime_error("iql." + key + ": unknown key");
  }
  if (bc_weight_set && c.extraction != Extraction::kMaxQ)
    throw std::runtime_error("iql.bc_weight: only used with extraction: max_q");
  return c;
}

nlohmann::json DatasetHandling::to_json() const {
  nlohmann::json j = {{"reward_scale", reward_scale}};
  if (collision_penalty) j["collision_penalty"] = *collision_penalty;
  return j;
}

DatasetHandling DatasetHandling::from_json(const nlohmann::json& j) {
  DatasetHandling d;
  for (const auto& [key, value] : j.items()) {
    if (!value.is_number() || !std::isfinite(value.get<double>()))
      throw std::runtime_error("dataset." + key + ": expected a finite number");
    if (key == "reward_scale")
      d.reward_scale = value.get<double>();
    else if (key == "collision_penalty")
      d.collision_penalty = value.get<double>();
    else
      throw std::runtime_error("dataset." + key +
                               ": unknown key (expected reward_scale or collision_penalty)");
  }
  if (!(d.reward_scale > 0)) throw std::runtime_error("dataset.reward_scale: expected > 0");
  return d;
}

}  // namespace auvnav::learning
