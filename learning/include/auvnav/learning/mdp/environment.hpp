// The paper's MDP over the episode loop that `auvnav run` uses (missions::Episode): not a second
// simulator. Actions in [-1, 1]^3 are the increments of eq. 23-24 (1 N, 1 deg, 1 deg per step)
// added to the held actuator command; the vehicle then applies its limits as for any controller.
#pragma once

#include <array>
#include <memory>
#include <optional>

#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/mdp/reward.hpp>
#include <auvnav/missions/episode.hpp>

namespace auvnav::learning {

// Thrust, stern-plane and rudder increments, each in [-1, 1] in units of ActionScale.
using Action = std::array<float, kActionWidth>;

// What one unit of action adds to each actuator (eq. 23-24).
struct ActionScale {
  double thrust = 1.0;                      // N per unit action
  double stern_plane = sim::deg_to_rad(1);  // rad per unit action
  double rudder = sim::deg_to_rad(1);       // rad per unit action
};

// The actuator request an action makes from the held command: each channel clipped to [-1, 1]
// (a non-finite one read as 0), scaled and added. The vehicle's limits are not applied here.
sim::ActuatorCommand apply_action(const sim::ActuatorCommand& held, const Action& a,
                                  const ActionScale& scale = {});
// The action that moves `held` to `applied` (what a dataset records for any controller), in
// [-1, 1] per channel after the vehicle's limits.
Action action_between(const sim::ActuatorCommand& held, const sim::ActuatorCommand& applied,
                      const ActionScale& scale = {});

// How an episode status ends a transition: terminated (success, contact, divergence: no
// bootstrapping past it), truncated (step limit or leg timeout), and whether it failed.
struct EndFlags {
  bool terminated = false, truncated = false, failed = false;
};
EndFlags end_flags(missions::EpisodeStatus status);

// What one Environment::step reports: the next observation, the reward (its total and each
// term), the end flags and the episode's status after the step.
struct EnvStep {
  Observation observation;
  double reward = 0.0;
  RewardTerms terms;
  bool terminated = false;  // success, collision, divergence: no bootstrapping past it
  bool truncated = false;   // step limit or leg timeout
  missions::EpisodeStatus status = missions::EpisodeStatus::running;
};

// One vehicle flying one mission at a time as the MDP: reset starts an episode, step applies one
// action, observed in one layout (auvnav-paper: the nearest-obstacles view, two obstacles; a
// layout that needs a sonar flies every mission with the layout's fan, fit_sonar).
class Environment {
 public:
  // An environment without an episode: call reset before anything else. `reward` prices every
  // step, `layout` encodes every observation.
  explicit Environment(std::shared_ptr<const sim::Remus100> vehicle,
                       const RewardSettings& reward = {},
                       const ObservationLayout& layout = kPaperLayout);
  // The episode points at the mission held here: an environment stays where it was built.
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  // Starts `mission` (copied; the world is built here unless given, and a given one is copied)
  // and returns its first observation. A mission that starts the hull in contact is over at
  // once: the first step then reports the collision. @throws std::invalid_argument when the
  // mission carries a sonar the layout cannot read (fit_sonar).
  Observation reset(const missions::Mission& mission);
  Observation reset(const missions::Mission& mission, const maps::WorldMap& world);
  // Adds `action` (apply_action) to the held actuator command and steps the episode once. Once
  // the episode has ended, the vehicle stays where it is and each step reports the end again,
  // reward included: callers stop at the first step that is terminated or truncated.
  EnvStep step(const Action& action);
  // The increment `action` would apply from here, after the vehicle's limits: what a dataset
  // records, and so what the critics learned to value.
  Action applied_action(const Action& action) const;

  // The episode in flight and its mission (after reset only).
  const missions::Episode& episode() const { return *episode_; }
  const missions::Mission& mission() const { return mission_; }
  const ObservationLayout& layout() const { return *layout_; }

 private:
  const controllers::Perception& perceive();
  Observation observe();
  void start(const missions::Mission& mission);

  std::shared_ptr<const sim::Remus100> vehicle_;
  RewardFunction reward_;
  const ObservationLayout* layout_;
  missions::Mission mission_;
  std::optional<maps::WorldMap> world_;
  std::optional<missions::Episode> episode_;
};

}  // namespace auvnav::learning
