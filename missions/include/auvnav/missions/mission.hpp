// A mission: where the vehicle starts, the targets it must reach in order, the world and the
// ocean it flies in, the controller that flies it, its sonar if any, and the limits. Read from YAML
// files (docs/mission-format.md) or generated from a scenario family.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <auvnav/controllers/controller.hpp>
#include <auvnav/controllers/parameters.hpp>
#include <auvnav/maps/sonar.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/ocean.hpp>

namespace auvnav::missions {

using sim::Vec3;

struct VehicleStart {
  Vec3 position = Vec3::Zero();  // NED, m
  double heading = 0.0;          // rad
  double pitch = 0.0;            // rad
  double speed = 0.0;            // m/s surge at the start
};

struct MissionTarget {
  controllers::Target target;
  std::optional<double> timeout;  // s allowed for this leg
};

struct MissionLimits {
  int max_steps = 800;  // control steps for the whole mission (the paper's 800)
};

struct ControllerChoice {
  std::string name = "pid_apf";
  std::string plugin;  // shared library that registers it, if not built in
  controllers::Parameters parameters;
};

struct Mission {
  std::string name;
  std::string source;  // the file it came from, or the suite and index
  VehicleStart start;
  std::vector<MissionTarget> targets;
  maps::WorldSpec world;
  sim::OceanParameters ocean;
  ControllerChoice controller;
  MissionLimits limits;
  std::optional<maps::SonarSpec> sonar;  // a forward-looking sonar on the nose, if it carries one
  std::uint64_t seed = 0;
  // Where the start and each target were written ("file:line:column"), for later messages.
  std::string start_at;
  std::vector<std::string> targets_at;

  std::vector<controllers::Target> target_list() const;
};

// Every problem found in a mission file, each as "file:line:column: key: what was expected".
class MissionError : public std::runtime_error {
 public:
  explicit MissionError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// Reads and checks a mission file. Map files are resolved relative to the mission file.
Mission load_mission(const std::string& path);
Mission parse_mission(const std::string& yaml_text, const std::string& source_name,
                      const std::string& base_dir = ".");

// Checks what needs the built world: no target inside a static obstacle, the start hull clear of
// every obstacle. Throws MissionError.
void check_mission_geometry(const Mission& mission, const maps::WorldMap& world,
                            const sim::Remus100Parameters& vehicle);

}  // namespace auvnav::missions
