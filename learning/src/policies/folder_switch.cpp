#include "folder_switch.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <auvnav/learning/policies/policy_folder.hpp>

namespace auvnav::learning {

std::vector<std::string> split_members(const std::string& among) {
  std::vector<std::string> names;
  for (std::size_t begin = 0;;) {
    const std::size_t end = among.find('+', begin);
    names.push_back(among.substr(begin, end - begin));
    if (end == std::string::npos) return names;
    begin = end + 1;
  }
}

FolderSwitch folder_switch(const std::string& dir) {
  const std::filesystem::path file = std::filesystem::path(dir) / "select.json";
  FolderSwitch s;
  if (!std::filesystem::exists(file)) return s;
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    s.among = j.at("among").get<std::string>();
    s.margin = j.value("margin", kDefaultSwitchMargin);
  } catch (const std::exception& e) {
    throw controllers::ConfigError(
        file.string() + ": expected {\"among\": \"member+member\", \"margin\": number} (" +
        e.what() + ")");
  }
  if (!(s.margin >= 0 && s.margin <= kMaxSwitchMargin))
    throw controllers::ConfigError(file.string() + ": margin " + nlohmann::json(s.margin).dump() +
                                   ": expected a number in [0, 1e9], as the margin parameter");
  // A trained switch names its heads: a file that names another count was edited or mixed up.
  if (std::filesystem::exists(std::filesystem::path(dir) / "actor.json")) {
    const nlohmann::json meta = load_policy_meta(dir);
    const std::size_t members = split_members(s.among).size();
    if (meta.contains("heads") && meta.at("heads").get<std::size_t>() != members)
      throw controllers::ConfigError(file.string() + ": among \"" + s.among + "\" names " +
                                     std::to_string(members) + " members, but actor.json says " +
                                     meta.at("heads").dump() + " heads");
  }
  return s;
}

std::string beside(const std::string& dir, const std::string& name) {
  const std::filesystem::path path(name);
  if (name.find('/') == std::string::npos || path.is_absolute()) return name;
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

std::string member_folder(const std::string& name, const std::string& dir,
                          const controllers::Registry& registry) {
  if (name == "actor") return dir;
  if (name.find('/') != std::string::npos) return name;
  const std::filesystem::path own = std::filesystem::path(dir) / name;
  if (!registry.contains(name) && std::filesystem::exists(own / "actor.json")) return own.string();
  return "";
}

}  // namespace auvnav::learning
