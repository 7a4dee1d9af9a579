// Every controller the command line can fly: the built-in ones, the learned ones, and those of
// the plugin libraries given.
#pragma once

#include <string>
#include <vector>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>

namespace auvnav::apps {

inline controllers::Registry all_controllers(const std::vector<std::string>& plugins) {
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  learning::register_learning_controllers(registry);
  for (const std::string& lib : plugins)
    registry.load_plugin(lib);
  return registry;
}

}  // namespace auvnav::apps
