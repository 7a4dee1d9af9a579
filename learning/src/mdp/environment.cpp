#include <algorithm>
#include <cmath>

#include <auvnav/learning/mdp/environment.hpp>

namespace auvnav::learning {

sim::ActuatorCommand apply_action(const sim::ActuatorCommand& held, const Action& a,
                                  const ActionScale& s) {
  auto clip = [](float x) {
    return std::isfinite(x) ? std::clamp(static_cast<double>(x), -1.0, 1.0) : 0.0;
  };
  return {held.thrust + clip(a[0]) * s.thrust, held.stern_plane + clip(a[1]) * s.stern_plane,
          held.rudder + clip(a[2]) * s.rudder};
}

Action action_between(const sim::ActuatorCommand& held, const sim::ActuatorCommand& applied,
                      const ActionScale& s) {
  auto unit = [](double d, double scale) {
    return static_cast<float>(std::clamp(d / scale, -1.0, 1.0));
  };
  return {unit(applied.thrust - held.thrust, s.thrust),
          unit(applied.stern_plane - held.stern_plane, s.stern_plane),
          unit(applied.rudder - held.rudder, s.rudder)};
}

EndFlags end_flags(missions::EpisodeStatus status) {
  using missions::EpisodeStatus;
  EndFlags f;
  f.failed = status == EpisodeStatus::collision || status == EpisodeStatus::diverged;
  f.terminated = f.failed || status == EpisodeStatus::success;
  f.truncated = status == EpisodeStatus::timeout;
  return f;
}

Environment::Environment(std::shared_ptr<const sim::Remus100> vehicle, const RewardSettings& reward,
                         const ObservationLayout& layout)
    : vehicle_(std::move(vehicle)), reward_(reward), layout_(&layout) {}

void Environment::start(const missions::Mission& mission) {
  mission_ = mission;
  mission_.sonar = fit_sonar(*layout_, mission.sonar, "mission '" + mission.name + "'");
  episode_.emplace(mission_, vehicle_, *world_, 2);
  reward_.reset();
}

Observation Environment::reset(const missions::Mission& mission) {
  world_.emplace(mission.world);
  start(mission);
  return observe();
}

Observation Environment::reset(const missions::Mission& mission, const maps::WorldMap& world) {
  world_.emplace(world);
  start(mission);
  return observe();
}

const controllers::Perception& Environment::perceive() {
  // Layouts that need a sonar also track the moving obstacles, which they find in the map.
  return episode_->perceive(layout_->needs_sonar ? missions::Episode::MapView::kWithMap
                                                 : missions::Episode::MapView::kNearestOnly);
}

Observation Environment::observe() {
  return encode_observation(*layout_, perceive());
}

EnvStep Environment::step(const Action& action) {
  EnvStep out;
  const int reached_before = episode_->summary().targets_reached;
  episode_->step(apply_action(episode_->vehicle().actuators, action));
  const missions::EpisodeSummary& s = episode_->summary();
  const EndFlags end = end_flags(s.status);
  out.status = s.status;
  const controllers::Perception& p = perceive();
  out.observation = encode_observation(*layout_, p);
  out.terms = reward_(p, s.targets_reached > reached_before, end.failed);
  out.reward = out.terms.total;
  out.terminated = end.terminated;
  out.truncated = end.truncated;
  return out;
}

Action Environment::applied_action(const Action& action) const {
  const sim::ActuatorCommand& held = episode_->vehicle().actuators;
  return action_between(held, vehicle_->apply_limits(held, apply_action(held, action)));
}

}  // namespace auvnav::learning
