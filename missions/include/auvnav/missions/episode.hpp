// The episode loop that every mission run, comparison, dataset collection and learning
// environment shares: perceive -> act -> limit and integrate -> advance the world -> check
// collision and capture -> record.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <auvnav/controllers/controller.hpp>
#include <auvnav/missions/mission.hpp>
#include <auvnav/sim/simulator.hpp>

namespace auvnav::missions {

// How an episode ended. Its numbers (running 0, success 1, collision 2, timeout 3, diverged 4,
// controller_error 5) are the one numbering of every output that stores a status as a number:
// datasets' episodes/status and compare's comparison.log (docs/outputs.md). Files on disk hold
// these numbers: append new statuses at the end, never reorder.
enum class EpisodeStatus { running, success, collision, timeout, diverged, controller_error };
inline constexpr int kEpisodeStatusCount = 6;
static_assert(static_cast<int>(EpisodeStatus::controller_error) + 1 == kEpisodeStatusCount);
const char* to_string(EpisodeStatus s);
// Every status's name by its number ("running", "success", ...), as the outputs list them.
std::vector<std::string> episode_status_names();
// The status of that name (to_string's), or none.
std::optional<EpisodeStatus> episode_status_from_string(const std::string& name);

struct StepRecord {
  sim::VehicleState state;         // after the step
  sim::ActuatorCommand requested;  // what the controller asked for
  double clearance = 0.0;          // hull to the nearest obstacle surface after the step, m
  int target = 0;                  // target being flown to during the step
};

struct EpisodeSummary {
  EpisodeStatus status = EpisodeStatus::running;
  std::string detail;  // why it ended, in words
  int targets_reached = 0;
  int target_count = 0;
  double min_clearance = 0.0;  // m, over every step (negative: contact depth)
  double path_length = 0.0;    // m over ground
  double straight_line = 0.0;  // m, start -> target 0 -> target 1 ... in straight legs
  int steps = 0;
  double sim_time = 0.0;            // s
  double controller_seconds = 0.0;  // wall time spent in act(), s
  std::string controller_note;      // the controller's episode_note()
};

// One mission flown once. Owns the simulator, the world (its own copy: moving obstacles have
// their own time) and the random streams, so episodes can run in parallel.
class Episode {
 public:
  // `fitted_sonar`: the sonar the vehicle carries when the mission carries none (a controller's
  // Capabilities::sonar); the mission's own is kept.
  Episode(const Mission& mission, std::shared_ptr<const sim::Remus100> vehicle,
          const maps::WorldMap& world, int nearest_obstacles = 2,
          const std::optional<maps::SonarSpec>& fitted_sonar = std::nullopt);

  bool done() const { return summary_.status != EpisodeStatus::running; }
  const EpisodeSummary& summary() const { return summary_; }
  const Mission& mission() const { return *mission_; }
  const sim::VehicleState& vehicle() const { return sim_.state(); }
  const maps::WorldMap& world() const { return world_; }
  const sim::Remus100& model() const { return sim_.model(); }
  int target_index() const { return target_; }
  const std::vector<controllers::Target>& targets() const { return targets_; }
  // The sonar's latest scan (the one Perception::sonar points to), if the mission has a sonar.
  const maps::SonarScan* sonar_scan() const { return sonar_ ? &sonar_state_.last : nullptr; }
  // The sonar the vehicle carries, if any.
  const maps::SonarSpec* sonar_spec() const { return sonar_ ? &sonar_->spec() : nullptr; }

  // Whether a controller's perception holds the world map (controllers ask for it by
  // Capabilities::map_access) or only the nearest obstacles.
  enum class MapView { kNearestOnly, kWithMap };
  // What the controller sees now (valid until the next step).
  const controllers::Perception& perceive(MapView view);

  // Applies one command; returns the record of the step. Ends the episode on success, contact,
  // step limit, leg timeout or divergence.
  const StepRecord& step(const sim::ActuatorCommand& requested);

  // Marks the episode ended by a controller fault (the loop goes on with other episodes).
  void fail_controller(const std::string& what);

 private:
  void end(EpisodeStatus status, std::string detail);
  // Scans when the sonar is due, from the vehicle's pose in the world at the vehicle's time.
  void update_sonar();

  const Mission* mission_;
  sim::Simulator sim_;
  maps::WorldMap world_;
  std::vector<controllers::Target> targets_;
  int nearest_k_;
  int target_ = 0;
  double leg_start_time_ = 0.0;
  std::vector<maps::NearbyObstacle> nearest_;
  std::optional<maps::Sonar> sonar_;
  maps::SonarState sonar_state_;
  sim::Rng sonar_noise_;  // its own stream, so that the sonar leaves every other draw as it was
  controllers::Perception perception_;
  StepRecord last_;
  EpisodeSummary summary_;
};

// Sees every step of run_episode as it happens (dataset collection records transitions with
// it), so that recording needs no second episode loop.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  // What the controller is about to act on (valid only during the call).
  virtual void before_step(const controllers::Perception& now) = 0;
  // The step just taken; the episode may be perceived again from here.
  virtual void after_step(Episode& episode, const StepRecord& record) = 0;
};

struct RunOptions {
  bool record = true;             // keep every step's record
  int min_nearest_obstacles = 0;  // perceive at least this many, whatever the controller needs
  bool map_access = false;        // perceive with the map, whatever the controller needs
  StepObserver* observer = nullptr;
};

struct EpisodeResult {
  EpisodeSummary summary;
  std::vector<StepRecord> trajectory;
  // With a sonar, the latest scan's ranges after each recorded step (m, max_range where nothing
  // returned), sonar_beams a step in beam order (maps/sonar.hpp): float, 4 bytes a beam.
  int sonar_beams = 0;
  std::vector<float> sonar_ranges;
};

// Flies `mission` with `controller` from reset to the end. Never throws for what happens in
// flight (a controller exception ends the episode with controller_error).
EpisodeResult run_episode(const Mission& mission, controllers::Controller& controller,
                          std::shared_ptr<const sim::Remus100> vehicle, const maps::WorldMap& world,
                          const RunOptions& options = {});

}  // namespace auvnav::missions
