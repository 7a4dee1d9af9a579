#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <auvnav/missions/episode.hpp>

namespace auvnav::missions {
namespace {

sim::VehicleState start_state(const Mission& m) {
  sim::VehicleState s;
  s.position = m.start.position;
  s.yaw = sim::wrap_angle(m.start.heading);
  s.pitch = m.start.pitch;
  s.velocity[0] = m.start.speed;
  s.actuators.thrust = 3.0;  // the smallest thrust the vehicle allows
  return s;
}

maps::Capsule hull_of(const sim::VehicleState& s, const sim::Remus100& model) {
  return maps::hull_capsule(s, model.parameters());
}

}  // namespace

const char* to_string(EpisodeStatus s) {
  switch (s) {
    case EpisodeStatus::running:
      return "running";
    case EpisodeStatus::success:
      return "success";
    case EpisodeStatus::collision:
      return "collision";
    case EpisodeStatus::timeout:
      return "timeout";
    case EpisodeStatus::diverged:
      return "diverged";
    case EpisodeStatus::controller_error:
      return "controller_error";
  }
  return "unknown";
}

std::vector<std::string> episode_status_names() {
  std::vector<std::string> names;
  for (int k = 0; k < kEpisodeStatusCount; ++k)
    names.emplace_back(to_string(static_cast<EpisodeStatus>(k)));
  return names;
}

std::optional<EpisodeStatus> episode_status_from_string(const std::string& name) {
  for (int k = 0; k < kEpisodeStatusCount; ++k)
    if (name == to_string(static_cast<EpisodeStatus>(k))) return static_cast<EpisodeStatus>(k);
  return std::nullopt;
}

Episode::Episode(const Mission& mission, std::shared_ptr<const sim::Remus100> vehicle,
                 const maps::WorldMap& world, int nearest_obstacles,
                 const std::optional<maps::SonarSpec>& fitted_sonar)
    : mission_(&mission),
      sim_(std::move(vehicle), sim::Ocean(mission.ocean), start_state(mission),
           sim::mix_seed(mission.seed, 0)),
      world_(world),
      targets_(mission.target_list()),
      nearest_k_(nearest_obstacles),
      sonar_noise_(sim::stream_seed(mission.seed, sim::RngStream::kSonarNoise)) {
  world_.set_time(0.0);
  if (mission.sonar || fitted_sonar) {
    sonar_.emplace(mission.sonar ? *mission.sonar : *fitted_sonar);
    update_sonar();  // the first scan is due at once, before the first act()
  }
  summary_.target_count = static_cast<int>(targets_.size());
  Vec3 from = mission.start.position;
  for (const controllers::Target& t : targets_) {
    summary_.straight_line += (t.position - from).norm();
    from = t.position;
  }
  summary_.min_clearance = world_.clearance(hull_of(sim_.state(), sim_.model()));
  if (summary_.min_clearance <= 0) end(EpisodeStatus::collision, "the hull starts in contact");
}

const controllers::Perception& Episode::perceive(MapView view) {
  const sim::VehicleState& s = sim_.state();
  nearest_ = world_.nearest(s.position, static_cast<std::size_t>(nearest_k_));
  perception_.vehicle = &s;
  perception_.ground_velocity = sim::ground_velocity(s, sim_.ocean_state().current);
  perception_.target_index = target_;
  const int current = std::min<int>(target_, summary_.target_count - 1);
  perception_.target = &targets_[static_cast<std::size_t>(current)];
  perception_.next_target = current + 1 < summary_.target_count
                                ? &targets_[static_cast<std::size_t>(current + 1)]
                                : nullptr;
  perception_.nearest = &nearest_;
  perception_.map = view == MapView::kWithMap ? &world_ : nullptr;
  perception_.time = s.time;
  perception_.step = summary_.steps;
  perception_.sonar = sonar_scan();
  return perception_;
}

void Episode::update_sonar() {
  const sim::VehicleState& s = sim_.state();
  const double roll = 0.0;  // the 5-DOF vehicle does not roll
  sonar_->update(sonar_state_, s.time, world_, s.position, roll, s.pitch, s.yaw, &sonar_noise_);
}

const StepRecord& Episode::step(const sim::ActuatorCommand& requested) {
  last_.requested = requested;
  last_.target = target_;
  if (done()) return last_;
  const Vec3 before = sim_.state().position;
  const sim::StepStatus status = sim_.step(requested);
  ++summary_.steps;
  const sim::VehicleState& s = sim_.state();
  summary_.sim_time = s.time;
  last_.state = s;
  if (status != sim::StepStatus::ok) {
    end(EpisodeStatus::diverged,
        std::string("the simulation diverged (") + sim::to_string(status) + ")");
    return last_;
  }
  summary_.path_length += (s.position - before).norm();
  world_.set_time(s.time);
  if (sonar_) update_sonar();
  last_.clearance = world_.clearance(hull_of(s, sim_.model()));
  summary_.min_clearance = std::min(summary_.min_clearance, last_.clearance);
  if (last_.clearance <= 0 || world_.in_collision(hull_of(s, sim_.model()))) {
    end(EpisodeStatus::collision,
        "the hull touched an obstacle at t = " + std::to_string(s.time) + " s");
    return last_;
  }
  const controllers::Target& t = targets_[static_cast<std::size_t>(target_)];
  if ((s.position - t.position).norm() <= t.capture_radius) {
    ++summary_.targets_reached;
    ++target_;
    leg_start_time_ = s.time;
    if (target_ == summary_.target_count) {
      end(EpisodeStatus::success, "every target reached");
      return last_;
    }
  }
  const auto& leg_timeout = mission_->targets[static_cast<std::size_t>(target_)].timeout;
  if (leg_timeout && s.time - leg_start_time_ > *leg_timeout) {
    end(EpisodeStatus::timeout,
        "target " + std::to_string(target_) + " not reached within its timeout");
  } else if (summary_.steps >= mission_->limits.max_steps) {
    end(EpisodeStatus::timeout,
        "the step limit of " + std::to_string(mission_->limits.max_steps) + " was reached");
  }
  return last_;
}

void Episode::fail_controller(const std::string& what) {
  if (!done()) end(EpisodeStatus::controller_error, what);
}

void Episode::end(EpisodeStatus status, std::string detail) {
  summary_.status = status;
  summary_.detail = std::move(detail);
}

namespace {

// Runs one call into the controller; a throw of any kind (a plugin may throw anything) ends the
// episode as controller_error, naming the call. False when it threw.
template <class Call>
bool call_controller(Episode& episode, const char* what, Call&& call) {
  try {
    call();
    return true;
  } catch (const std::exception& e) {
    episode.fail_controller(std::string(what) + " threw: " + e.what());
  } catch (...) {
    episode.fail_controller(std::string(what) + " threw something that is not a std::exception");
  }
  return false;
}

}  // namespace

EpisodeResult run_episode(const Mission& mission, controllers::Controller& controller,
                          std::shared_ptr<const sim::Remus100> vehicle, const maps::WorldMap& world,
                          const RunOptions& options) {
  const controllers::Capabilities caps = controller.capabilities();
  Episode episode(mission, std::move(vehicle), world,
                  std::max(caps.nearest_obstacles, options.min_nearest_obstacles), caps.sonar);
  EpisodeResult result;
  if (const maps::SonarScan* scan = episode.sonar_scan())
    result.sonar_beams = static_cast<int>(scan->ranges.size());
  controllers::MissionContext context{&episode.targets(), &episode.model(), &episode.world(),
                                      mission.seed, episode.sonar_spec()};
  call_controller(episode, "reset()", [&] {
    controller.reset(context);
    controller.on_target(0);
  });
  using Clock = std::chrono::steady_clock;
  int target = 0;
  while (!episode.done()) {
    const controllers::Perception& p =
        episode.perceive(caps.map_access || options.map_access ? Episode::MapView::kWithMap
                                                               : Episode::MapView::kNearestOnly);
    sim::ActuatorCommand command;
    const auto t0 = Clock::now();
    if (!call_controller(episode, "act()", [&] { command = controller.act(p); })) break;
    result.summary.controller_seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (options.observer) options.observer->before_step(p);
    const StepRecord& rec = episode.step(command);
    if (options.record) {
      result.trajectory.push_back(rec);
      if (const maps::SonarScan* scan = episode.sonar_scan()) {
        for (const double range : scan->ranges)
          result.sonar_ranges.push_back(static_cast<float>(range));
      }
    }
    if (options.observer) options.observer->after_step(episode, rec);
    if (!episode.done() && episode.target_index() != target) {
      target = episode.target_index();
      call_controller(episode, "on_target()", [&] { controller.on_target(target); });
    }
  }
  const double controller_seconds = result.summary.controller_seconds;
  result.summary = episode.summary();
  result.summary.controller_seconds = controller_seconds;
  try {
    result.summary.controller_note = controller.episode_note();
  } catch (const std::exception& e) {
    result.summary.controller_note = std::string("episode_note() threw: ") + e.what();
  } catch (...) {
    result.summary.controller_note = "episode_note() threw something that is not a std::exception";
  }
  return result;
}

}  // namespace auvnav::missions
