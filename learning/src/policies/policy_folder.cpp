#include <cmath>
#include <filesystem>
#include <fstream>

#include <auvnav/learning/agents/actor_critic.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {

namespace fs = std::filesystem;

namespace {

nlohmann::json policy_meta(const SacConfig& config, const nlohmann::json& provenance) {
  return {{"policy_format", kPolicyFormat},
          {"observation_layout", config.observation->name},
          {"observation_version", config.observation->version},
          {"observation_width", config.observation->width},
          {"action_width", kActionWidth},
          {"hidden", config.hidden},
          {"layers", config.layers},
          {"critics", config.critics},
          {"action_repeat", config.action_repeat},
          {"provenance", provenance}};
}

// Format 1 to 2: the fields format 1 could leave out, at the values they then meant.
void upgrade(nlohmann::json& meta, const std::string& file) {
  const int format = meta.value("policy_format", 1);
  if (format > kPolicyFormat || format < 1)
    throw std::runtime_error(file + ": policy_format " + std::to_string(format) +
                             ", this auvnav reads formats 1 to " + std::to_string(kPolicyFormat));
  if (format == 1) {
    if (!meta.contains("critics")) meta["critics"] = 2;
    if (!meta.contains("action_repeat")) meta["action_repeat"] = 1;
    meta["policy_format"] = kPolicyFormat;
  }
}

// The file's checksum against actor.json's, when actor.json records one (folders written before
// 2026-12-24 do not).
void verify_checksum(const nlohmann::json& meta, const fs::path& file) {
  const std::string name = file.filename().string();
  if (!meta.contains("checksums") || !meta["checksums"].contains(name)) return;
  const std::string recorded = meta["checksums"][name].get<std::string>();
  const std::string actual = sim::file_checksum(file);
  if (actual != recorded)
    throw std::runtime_error(file.string() + ": checksum " + actual +
                             ", where actor.json records " + recorded +
                             " (the file was changed or damaged after it was written)");
}

// Records `file`'s checksum in the actor.json beside it.
void record_checksum(nlohmann::json& meta, const fs::path& file) {
  meta["checksums"][file.filename().string()] = sim::file_checksum(file);
}

// A count of actor.json: a whole number in [lo, hi] (2.5 was flown as 2, heads -1 as a switch).
void require_count(const nlohmann::json& meta, const char* key, long lo, long hi,
                   const std::string& file) {
  const nlohmann::json& v = meta.at(key);
  const double x = v.is_number() ? v.get<double>() : std::nan("");
  if (!(x >= lo && x <= hi) || x != std::floor(x))
    throw std::runtime_error(file + ": " + key + " " + v.dump() + ", expected a whole number " +
                             std::to_string(lo) + " to " + std::to_string(hi));
}

}  // namespace

nlohmann::json load_policy_meta(const std::string& dir) {
  const std::string file = (fs::path(dir) / "actor.json").string();
  std::ifstream in(file);
  if (!in)
    throw std::runtime_error(file +
                             ": cannot open (expected a policy folder with actor.json and "
                             "actor.pt)");
  nlohmann::json meta;
  try {
    meta = nlohmann::json::parse(in);
    upgrade(meta, file);
    require_count(meta, "observation_version", 1, 1000000, file);
    require_count(meta, "observation_width", 1, 1000000, file);
    if (meta.contains("action_width"))
      require_count(meta, "action_width", kActionWidth, kActionWidth, file);
    require_layout(meta.at("observation_layout").get<std::string>(),
                   meta.at("observation_version").get<int>(),
                   meta.at("observation_width").get<int>(), file);
    // Read here so that a missing or mistyped size is reported with the file's name.
    require_count(meta, "hidden", 1, 65536, file);
    require_count(meta, "layers", 1, 64, file);
    require_count(meta, "critics", 1, 64, file);
    require_count(meta, "action_repeat", 1, 1000, file);
    if (meta.contains("heads")) require_count(meta, "heads", 2, 64, file);
    if (meta.contains("checksums"))
      for (const auto& [name, sum] : meta.at("checksums").items())
        if (!sum.is_string())
          throw std::runtime_error(file + ": checksums." + name + " " + sum.dump() +
                                   ", expected a string such as \"fnv1a64:...\"");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(file + ": " + e.what());
  }
  return meta;
}

void save_actor(Actor& actor, const SacConfig& config, const nlohmann::json& provenance,
                const std::string& dir) {
  fs::create_directories(dir);
  save_module_file(*actor, (fs::path(dir) / "actor.pt").string());
  nlohmann::json meta = policy_meta(config, provenance);
  record_checksum(meta, fs::path(dir) / "actor.pt");
  sim::write_file_atomically(fs::path(dir) / "actor.json", meta.dump(2) + "\n");
}

void save_switching_policy(const std::vector<Actor*>& heads, EnsembleMlp& critics,
                           const SacConfig& config, const nlohmann::json& provenance, double margin,
                           const std::string& dir) {
  std::string among;
  for (std::size_t k = 0; k < heads.size(); ++k) {
    const std::string name = "head-" + std::to_string(k);
    nlohmann::json own = provenance;
    own["head"] = k;
    save_actor(*heads[k], config, own, (fs::path(dir) / name).string());
    among += (k == 0 ? "" : "+") + name;
  }
  save_critics(critics, dir);
  nlohmann::json meta = policy_meta(config, provenance);
  record_checksum(meta, fs::path(dir) / "critics.pt");
  meta["heads"] = heads.size();
  sim::write_file_atomically(fs::path(dir) / "select.json",
                             nlohmann::json{{"among", among}, {"margin", margin}}.dump() + "\n");
  sim::write_file_atomically(fs::path(dir) / "actor.json", meta.dump(2) + "\n");
}

void save_critics(EnsembleMlp& critics, const std::string& dir) {
  fs::create_directories(dir);
  const fs::path file = fs::path(dir) / "critics.pt";
  save_module_file(*critics, file.string());
  const fs::path json = fs::path(dir) / "actor.json";
  if (!fs::exists(json)) return;
  nlohmann::json meta = nlohmann::json::parse(std::ifstream(json));
  record_checksum(meta, file);
  sim::write_file_atomically(json, meta.dump(2) + "\n");
}

EnsembleMlp load_critics(const std::string& dir) {
  const fs::path file = fs::path(dir) / "critics.pt";
  if (!fs::exists(file))
    throw std::runtime_error(file.string() +
                             ": no such file (a policy folder without the critics; train-sac and "
                             "train-offline write them beside the actor)");
  const nlohmann::json meta = load_policy_meta(dir);
  verify_checksum(meta, file);
  EnsembleMlp critics(meta.at("critics").get<int>(),
                      meta.at("observation_width").get<int>() + kActionWidth,
                      meta.at("hidden").get<int>(), meta.at("layers").get<int>(), 1);
  load_module_file(*critics, file.string(), "actor.json's hidden, layers and critics");
  freeze(*critics);
  return critics;
}

int load_action_repeat(const std::string& dir) {
  return load_policy_meta(dir).at("action_repeat").get<int>();
}

const ObservationLayout& policy_layout(const std::string& dir) {
  const nlohmann::json meta = load_policy_meta(dir);
  return require_layout(meta.at("observation_layout").get<std::string>(),
                        meta.at("observation_version").get<int>(),
                        meta.at("observation_width").get<int>(), dir + "/actor.json");
}

Actor load_actor(const std::string& dir) {
  const nlohmann::json meta = load_policy_meta(dir);
  if (meta.contains("heads"))
    throw std::runtime_error(dir + "/actor.json: a switching policy of " + meta["heads"].dump() +
                             " heads, which has no single actor; fly it with select:model=" + dir);
  Actor actor(meta.at("observation_width").get<int>(), kActionWidth, meta.at("hidden").get<int>(),
              meta.at("layers").get<int>());
  verify_checksum(meta, fs::path(dir) / "actor.pt");
  load_module_file(*actor, (fs::path(dir) / "actor.pt").string(), "actor.json's hidden and layers");
  actor->eval();
  return actor;
}

}  // namespace auvnav::learning
