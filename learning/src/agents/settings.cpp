#include <cmath>
#include <stdexcept>

#include <auvnav/learning/agents/settings.hpp>

#include "nn/critic_pass.hpp"

namespace auvnav::learning {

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
    if (key == "hidden")
      c.hidden = value.get<int>();
    else if (key == "layers")
      c.layers = value.get<int>();
    else if (key == "actor_lr")
      c.actor_lr = value.get<double>();
    else if (key == "critic_lr")
      c.critic_lr = value.get<double>();
    else if (key == "alpha_lr")
      c.alpha_lr = value.get<double>();
    else if (key == "gamma")
      c.gamma = value.get<double>();
    else if (key == "tau")
      c.tau = value.get<double>();
    else if (key == "target_entropy")
      c.target_entropy = value.get<double>();
    else if (key == "initial_alpha")
      c.initial_alpha = value.get<double>();
    else if (key == "batch")
      c.batch = value.get<int>();
    else if (key == "critics")
      c.critics = value.get<int>();
    else if (key == "action_repeat")
      c.action_repeat = value.get<int>();
    else if (key == "policy_average")
      c.policy_average = value.get<double>();
    else if (key == "batch_shards")
      c.batch_shards = value.get<int>();
    else
      throw std::runtime_error("sac." + key + ": unknown key");
  }
  if (c.critics < 2) throw std::runtime_error("sac.critics: expected at least 2 (the twins)");
  if (c.hidden < 1 || c.layers < 1 || c.batch < 1 || c.action_repeat < 1 || c.gamma <= 0 ||
      c.gamma >= 1 || c.tau <= 0 || c.tau > 1 || c.actor_lr <= 0 || c.critic_lr <= 0 ||
      c.alpha_lr <= 0 || c.initial_alpha <= 0 || c.policy_average < 0 || c.policy_average > 1) {
    throw std::runtime_error(
        "sac: sizes must be >= 1, 0 < gamma < 1, 0 < tau <= 1, rates and alpha > 0, "
        "0 <= policy_average <= 1");
  }
  if (c.batch_shards < 1 || c.batch_shards > 16 || c.batch_shards > c.batch)
    throw std::runtime_error("sac.batch_shards: expected 1 to 16, and at most sac.batch");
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
    if (key == "weight")
      c.weight = value.get<double>();
    else if (key == "sampled_actions")
      c.sampled_actions = value.get<int>();
    else if (key == "lagrange")
      c.lagrange = value.get<bool>();
    else if (key == "target_gap")
      c.target_gap = value.get<double>();
    else if (key == "backup_entropy")
      c.backup_entropy = value.get<bool>();
    else if (key == "bc_steps")
      c.bc_steps = static_cast<long>(value.get<double>());
    else if (key == "bc_weight")
      c.bc_weight = value.get<double>();
    else
      throw std::runtime_error("cql." + key + ": unknown key");
  }
  if (!(c.weight > 0) || c.sampled_actions < 1 || !(c.bc_weight >= 0) || c.bc_steps < 0)
    throw std::runtime_error(
        "cql: weight must be > 0, sampled_actions >= 1, bc_weight >= 0, "
        "bc_steps >= 0");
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
    if (key == "bc_weight") {
      c.bc_weight = value.get<double>();
      bc_weight_set = true;
    } else if (key == "expectile")
      c.expectile = value.get<double>();
    else if (key == "temperature")
      c.temperature = value.get<double>();
    else if (key == "max_weight")
      c.max_weight = value.get<double>();
    else
      throw std::runtime_error("iql." + key + ": unknown key");
  }
  if (!(c.expectile > 0 && c.expectile < 1) || !(c.temperature >= 0) || !(c.max_weight > 0) ||
      !std::isfinite(c.temperature) || !std::isfinite(c.max_weight))
    throw std::runtime_error(
        "iql: expected 0 < expectile < 1, a finite temperature >= 0 and max_weight > 0");
  if (!(c.bc_weight >= 0) || !std::isfinite(c.bc_weight))
    throw std::runtime_error("iql.bc_weight: expected a finite number >= 0");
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
