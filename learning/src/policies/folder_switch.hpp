// How a policy folder says select flies it (select.json), and how select's member names become
// folders: shared by the select controller and the export of a switching policy, so that the two
// read a folder alike. Private to the learning library.
#pragma once

#include <string>
#include <vector>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/policies/selector_controller.hpp>

namespace auvnav::learning {

// select.json's {"among": "a+b", "margin": m} (the margin optional), else the defaults.
struct FolderSwitch {
  std::string among = "actor+pid_apf+sac";
  double margin = kDefaultSwitchMargin;
};

// The folder's switch; the defaults when it has no select.json.
// @throws controllers::ConfigError naming select.json when it does not parse as above or its
// margin is outside [0, kMaxSwitchMargin].
FolderSwitch folder_switch(const std::string& dir);

// Every piece between '+'s, empty ones included ("a+" is "a" and "").
std::vector<std::string> split_members(const std::string& among);

// A relative path (a name with a '/') as seen from `dir`; other names as they are.
std::string beside(const std::string& dir, const std::string& name);

// A member is the folder's own actor ("actor"), another policy folder (a path with a '/', or a
// sub-folder of `dir` that is no registered controller's name), or a registered controller;
// returns the folder, empty for a controller.
std::string member_folder(const std::string& name, const std::string& dir,
                          const controllers::Registry& registry);

}  // namespace auvnav::learning
