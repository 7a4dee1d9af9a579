// The one interface every controller implements: classical (LOS-PID, PID-APF, OMPL + LOS),
// learned (SAC, CQL, TorchScript) or a user's plugin.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <auvnav/maps/sonar.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/remus100.hpp>

namespace auvnav::controllers {

using sim::Vec3;

// A waypoint of a mission (MOOS-IvP's waypoint behaviour: a point and a capture radius).
struct Target {
  Vec3 position = Vec3::Zero();  // NED, m
  double capture_radius = 2.0;   // m: reached when the vehicle's origin is this close
  std::optional<double> speed;   // m/s through the water, if the leg asks for one
};

// What a controller needs to know once per mission.
struct MissionContext {
  const std::vector<Target>* targets = nullptr;  // in order
  const sim::Remus100* vehicle = nullptr;        // model, limits, control step
  const maps::WorldMap* map = nullptr;           // static and moving obstacles
  std::uint64_t seed = 0;  // the mission's: a controller that draws random numbers seeds from it
  const maps::SonarSpec* sonar = nullptr;  // the sonar the vehicle carries, if any
};

// What a controller sees at each control step. Everything is measured, nothing is predicted.
struct Perception {
  const sim::VehicleState* vehicle = nullptr;
  Vec3 ground_velocity = Vec3::Zero();  // over ground, NED (DVL bottom lock / INS), m/s
  int target_index = 0;                 // into MissionContext::targets
  const Target* target = nullptr;
  const Target* next_target = nullptr;  // the one after `target`; nullptr at the last
  const std::vector<maps::NearbyObstacle>* nearest = nullptr;  // nearest first
  const maps::WorldMap* map = nullptr;     // set when the controller asks for map access
  double time = 0.0;                       // s since the start of the mission
  int step = 0;                            // control steps since the start of the mission
  const maps::SonarScan* sonar = nullptr;  // the latest scan, when the mission has a sonar
};

// What a controller asks of the episode loop.
struct Capabilities {
  bool map_access = false;    // Perception::map is set
  bool global_plan = false;   // plans through every target at reset (may take time)
  bool observation = false;   // consumes the learned-policy observation vector
  int nearest_obstacles = 2;  // how many neighbours Perception::nearest holds
  // A sonar the controller reads: a mission that carries none is flown with this one (a mission's
  // own sonar is kept; the controller checks it at reset).
  std::optional<maps::SonarSpec> sonar;
};

class Controller {
 public:
  virtual ~Controller() = default;

  virtual Capabilities capabilities() const { return {}; }

  // Start of a mission: forget everything from a previous one. After reset the controller must
  // behave exactly as a newly configured one (the contract test checks this).
  virtual void reset(const MissionContext& context) = 0;

  // The mission moved on to target `index` (also called for target 0 after reset).
  virtual void on_target(int /*index*/) {}

  // One control step: the actuator command requested (thrust N, stern plane rad, rudder rad).
  // The vehicle applies rate and range limits to it. Must not throw.
  virtual sim::ActuatorCommand act(const Perception& perception) = 0;

  // A few words on how the episode just ended was flown, kept in its record (a selector says
  // how often each member flew). Asked once, after the last act(); empty by default.
  virtual std::string episode_note() const { return {}; }
};

}  // namespace auvnav::controllers
