#include "config_reading.hpp"

#include <cmath>
#include <dlfcn.h>
#include <map>
#include <vector>

#include <torch/torch.h>

#include <auvnav/learning/agents/actor_critic.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {

namespace detail {

namespace fs = std::filesystem;

namespace {

// The values --set gave, by identity (merging shares nodes, so they stay the same nodes).
thread_local std::vector<std::pair<YAML::Node, std::string>> t_set_values;

void remember_set_value(const YAML::Node& value, const std::string& assignment) {
  t_set_values.emplace_back(value, assignment);
  if (value.IsMap())
    for (const auto& kv : value) {
      t_set_values.emplace_back(kv.first, assignment);
      remember_set_value(kv.second, assignment);
    }
  if (value.IsSequence())
    for (const auto& item : value)
      remember_set_value(item, assignment);
}

// A key given twice in one mapping, anywhere in the file: yaml-cpp keeps the first silently.
// Also bounds the values a file may expand to: aliases of aliases ("billion laughs") would make
// every later walk over the config take for ever.
constexpr long kMaxConfigValues = 1'000'000;

void refuse_duplicate_keys(const YAML::Node& node, const std::string& path,
                           const std::string& section, long& values) {
  if (++values > kMaxConfigValues)
    throw std::runtime_error(path + ": more than " + std::to_string(kMaxConfigValues) +
                             " values (aliases expanding?); a training config holds a few dozen");
  if (node.IsSequence())
    for (const auto& item : node)
      refuse_duplicate_keys(item, path, section, values);
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>("");
    const std::string name = section.empty() ? key : section + "." + key;
    const auto [it, fresh] = first_line.emplace(key, kv.first.Mark().line + 1);
    if (!fresh)
      throw std::runtime_error(path + ":" + std::to_string(kv.first.Mark().line + 1) + ": " + name +
                               ": given twice (first at line " + std::to_string(it->second) +
                               "; only one value may be given)");
    refuse_duplicate_keys(kv.second, path, name, values);
  }
}

YAML::Node parse_file(const std::string& path) {
  sim::check_input_file(path, "a training config", std::uintmax_t(64) << 20);
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(path + ": cannot open the training config");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(path + ":" + std::to_string(e.mark.line + 1) +
                             ": not valid YAML: " + e.msg);
  }
  long values = 0;
  refuse_duplicate_keys(root, path, "", values);
  return root;
}

// `over` onto `under`: mappings merge key by key, `key: null` removes, anything else replaces.
// The nodes are shared, not copied, so that messages still name the line a value came from.
YAML::Node merged(const YAML::Node& under, const YAML::Node& over) {
  if (!under.IsDefined() || !under.IsMap() || !over.IsMap()) return over;
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : under)
    out[kv.first.as<std::string>()] = kv.second;
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    if (kv.second.IsNull())
      out.remove(key);
    else
      out[key] = merged(under[key], kv.second);
  }
  return out;
}

YAML::Node with_bases(const std::string& path, int depth) {
  YAML::Node root = parse_file(path);
  if (!root.IsMap()) throw std::runtime_error(path + ": expected a mapping of settings");
  const YAML::Node base = root["base"];
  if (!base.IsDefined()) return root;
  const std::string where = place(path, base) + ": base: ";
  if (!base.IsScalar() || base.Scalar().empty())
    throw std::runtime_error(where + "expected the file name of another config");
  if (depth >= 8) throw std::runtime_error(where + "a chain of more than 8 bases (a cycle?)");
  root.remove("base");
  const std::string file = (fs::path(path).parent_path() / base.Scalar()).string();
  return merged(with_bases(file, depth + 1), root);
}

// `key.path=value` into root, the value read as YAML.
void apply_set(YAML::Node& root, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::runtime_error("--set '" + assignment + "': expected key.path=value");
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("--set '" + assignment + "': the value is not valid YAML: " + e.msg);
  }
  const std::string path = assignment.substr(0, eq);
  YAML::Node node = root;
  for (std::size_t start = 0;;) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (key.empty()) throw std::runtime_error("--set '" + assignment + "': an empty key");
    if (dot == std::string::npos) {
      if (value.IsNull())
        node.remove(key);  // key=null removes it
      else
        node[key] = value;
      remember_set_value(value, assignment);
      return;
    }
    if (node[key].IsDefined() && !node[key].IsMap())
      throw std::runtime_error("--set '" + assignment + "': " + path.substr(0, dot) +
                               " is not a section");
    YAML::Node child = node[key];
    node.reset(child);
    start = dot + 1;
  }
}

}  // namespace

std::string place(const std::string& path, const YAML::Node& at) {
  for (const auto& [node, assignment] : t_set_values)
    if (node.is(at)) return "--set " + assignment;
  if (at.Mark().is_null()) return path;  // a node the merge of the bases made: no line of its own
  return path + ":" + std::to_string(at.Mark().line + 1);
}

YAML::Node load_config_file(const std::string& path, const ConfigOverrides& overrides) {
  t_set_values.clear();
  YAML::Node root = merged(YAML::Node(YAML::NodeType::Map), with_bases(path, 0));
  for (const std::string& s : overrides.sets)
    apply_set(root, s);
  if (overrides.seed) root["seed"] = *overrides.seed;
  return root;
}

nlohmann::json read_section(const YAML::Node& root, const char* name, const std::string& path,
                            const std::set<std::string>& word_keys) {
  nlohmann::json j = nlohmann::json::object();
  const YAML::Node section = root[name];
  if (!section.IsDefined()) return j;
  if (!section.IsMap()) throw std::runtime_error(path + ": " + name + ": expected a mapping");
  for (const auto& kv : section) {
    const std::string key = kv.first.as<std::string>();
    const std::string where = place(path, kv.second) + ": " + name + "." + key + ": ";
    if (!kv.second.IsScalar()) throw std::runtime_error(where + "expected a number");
    const std::string text = kv.second.Scalar();
    if (word_keys.count(key))
      j[key] = text;
    else if (text == "true" || text == "false")
      j[key] = text == "true";
    else
      try {
        j[key] = kv.second.as<double>();
      } catch (const YAML::Exception&) {
        throw std::runtime_error(where + "'" + text + "' is not a number");
      }
  }
  return j;
}

RewardSettings read_reward(const YAML::Node& r, const std::string& path) {
  check_keys(
      r,
      {"scale", "goal_bonus", "k1", "k21", "k22", "k3", "rho_o", "obstacle_floor", "k41", "k42",
       "k_turn", "turn_error", "k51", "k52", "k53", "tau1", "collision_penalty", "k_progress"},
      path, "reward");
  RewardSettings w;
  // Finite weights of the documented signs: a NaN or a reversed penalty trains nonsense quietly.
  constexpr double kBig = 1e9;
  read_in(r, "scale", w.scale, path, 1e-9, 1e3);
  read_in(r, "goal_bonus", w.goal_bonus, path, -kBig, kBig);
  for (auto [key, value] : {std::pair{"k1", &w.k1},
                            {"k21", &w.k21},
                            {"k22", &w.k22},
                            {"k3", &w.k3},
                            {"k41", &w.k41},
                            {"k42", &w.k42},
                            {"k_turn", &w.k_turn},
                            {"k_progress", &w.k_progress},
                            {"k51", &w.k51},
                            {"k52", &w.k52},
                            {"k53", &w.k53}})
    read_in(r, key, *value, path, 0, kBig);
  read_in(r, "rho_o", w.rho_o, path, 1e-3, 1e3);
  read_in(r, "obstacle_floor", w.obstacle_floor, path, -kBig, 0);
  read_in(r, "turn_error", w.turn_error, path, 1e-6, 3.1416);
  read_in(r, "tau1", w.tau1, path, 1, 1000);
  read_in(r, "collision_penalty", w.collision_penalty, path, -kBig, 0);
  return w;
}

}  // namespace detail

void set_compute_threads(int threads) {
  torch::set_num_threads(threads);
  // LibTorch links the system BLAS; OpenBLAS keeps its own thread pool, which
  // torch::set_num_threads does not reach and which spins against a busy second core.
  using SetThreads = void (*)(int);
  if (auto f = reinterpret_cast<SetThreads>(::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    f(threads);
}

void use_threads(ActorCritic& model, int threads) {
  const bool sharded = model.config().batch_shards > 1;
  set_compute_threads(sharded ? 1 : threads);
  model.set_update_threads(sharded ? threads : 1);
}

RewardSettings load_reward_config(const std::string& path) {
  const YAML::Node root = detail::load_config_file(path);
  if (!root["reward"].IsDefined())
    throw std::runtime_error(path + ": no reward: section (expected the reward constants)");
  return detail::read_reward(root["reward"], path);
}

std::pair<double, double> LearningRateSchedule::rates(long n, long total, double actor,
                                                      double critic) const {
  if (kind == Kind::kSteps) {
    for (std::size_t i = at.size(); i-- > 0;)
      if (n >= at[i]) return {actor_lr[i], critic_lr[i]};
    return {actor, critic};
  }
  if (kind == Kind::kCosine) {
    const double progress = std::min(1.0, static_cast<double>(n) / static_cast<double>(total));
    const double factor = final_factor + (1 - final_factor) * 0.5 * (1 + std::cos(M_PI * progress));
    return {actor * factor, critic * factor};
  }
  return {actor, critic};
}

}  // namespace auvnav::learning
