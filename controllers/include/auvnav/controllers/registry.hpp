// Controllers by name: the built-in ones, registered explicitly, and those of plugin libraries.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <auvnav/controllers/controller.hpp>
#include <auvnav/controllers/parameters.hpp>

// Bumped whenever Controller, Perception, MissionContext or Registry change in a way that breaks
// binary compatibility; a plugin built against another version is refused. 3: episode_note;
// 4: NearbyObstacle::surface; 5: Perception::next_target, Capabilities::sonar.
#define AUVNAV_CONTROLLER_INTERFACE_VERSION 5

namespace auvnav::controllers {

// Builds a configured controller, or throws ConfigError naming the parameter.
using Factory = std::function<std::unique_ptr<Controller>(const Parameters&)>;

// A controller and its parameters as one command-line word: "name" or
// "name:key=value:key=value", e.g. "sac:explore=true:seed=2". A value is a flag (true/false),
// a number, or else text.
struct ControllerSpec {
  std::string name;
  Parameters parameters;
};
// Throws ConfigError naming the spec and the part that is not key=value.
ControllerSpec parse_controller_spec(const std::string& spec);
// The spec as one word again, its parameters in key order ("select:model=models/cql_heads"):
// what results print and record, so that two controllers of one name are told apart.
std::string format_controller_spec(const ControllerSpec& spec);

class Registry {
 public:
  // Throws std::invalid_argument if the name is taken or empty.
  void add(const std::string& name, const std::string& description, Factory factory);

  // A configured controller. Throws ConfigError for an unknown name (listing the known ones) or
  // for bad or unknown parameters. Every controller also takes `action_noise`, `noise_hold` and
  // `noise_seed` (action_noise.hpp): exploration noise on its commands, for collecting data.
  std::unique_ptr<Controller> create(const std::string& name, Parameters params) const;

  // The same from a command line's controller spec (parse_controller_spec).
  std::unique_ptr<Controller> create_from_spec(const std::string& spec) const;

  // The registry running the factory that calls this, on this thread: for factories that build
  // other controllers (learning's `select`), so that they hold no registry's address, which a
  // copy or a move would leave dangling. Throws std::logic_error outside a factory.
  static const Registry& creating();

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }
  std::vector<std::string> names() const;
  const std::string& description(const std::string& name) const;

  // Loads a shared library and lets it register its controllers. Controllers made by a plugin
  // must not outlive the registry that loaded it. Throws std::runtime_error naming
  // the library when it cannot be opened, lacks the registration function, or was built against
  // another interface version. Returns the names it added.
  std::vector<std::string> load_plugin(const std::string& path);

 private:
  struct Entry {
    std::string description;
    Factory factory;
  };
  // Declared first so that it is destroyed last: the factories below hold code of these
  // libraries, so the libraries are closed only after the entries are gone.
  std::vector<std::shared_ptr<void>> libraries_;
  std::map<std::string, Entry> entries_;
};

// Registers los_pid and pid_apf (and, as later components add theirs, the rest).
void register_builtin_controllers(Registry& registry);

}  // namespace auvnav::controllers

// What a plugin library exports: its interface version, and a function that adds its controllers.
// Use it once in a plugin's source:  AUVNAV_CONTROLLER_PLUGIN(my_register_function)
#define AUVNAV_CONTROLLER_PLUGIN(register_function)                                         \
  extern "C" __attribute__((visibility("default"))) int auvnav_plugin_interface_version() { \
    return AUVNAV_CONTROLLER_INTERFACE_VERSION;                                             \
  }                                                                                         \
  extern "C" __attribute__((visibility("default"))) void auvnav_plugin_register(            \
      auvnav::controllers::Registry* registry) {                                            \
    register_function(*registry);                                                           \
  }
