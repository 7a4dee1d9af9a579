#include <algorithm>
#include <cmath>
#include <type_traits>

#include <auvnav/controllers/guidance.hpp>
#include <auvnav/learning/mdp/reward.hpp>

namespace auvnav::learning {
namespace {

// Eq. 35-36: damp the rate when the error is small, push to turn when it is large.
double rate_term(double error, double rate, double k, double k_turn, double large) {
  if (std::abs(error) <= large && std::abs(rate) > 0.1) return -k * rate * rate;
  if (std::abs(error) > large && std::abs(rate) < 0.1) return -k_turn / (std::abs(rate) + 0.1);
  return 0.0;
}

}  // namespace

namespace {

// Every constant with its name, once, for writing and reading alike.
template <class Settings, class Visit>
void each_constant(Settings& s, Visit visit) {
  visit("scale", s.scale), visit("goal_bonus", s.goal_bonus), visit("k1", s.k1);
  visit("k21", s.k21), visit("k22", s.k22), visit("k3", s.k3), visit("rho_o", s.rho_o);
  visit("obstacle_floor", s.obstacle_floor), visit("k41", s.k41), visit("k42", s.k42);
  visit("k_turn", s.k_turn), visit("turn_error", s.turn_error), visit("k51", s.k51);
  visit("k52", s.k52), visit("k53", s.k53), visit("tau1", s.tau1);
  visit("collision_penalty", s.collision_penalty), visit("k_progress", s.k_progress);
}

}  // namespace

nlohmann::json to_json(const RewardSettings& s) {
  nlohmann::json j = nlohmann::json::object();
  each_constant(s, [&j](const char* key, const auto& value) { j[key] = value; });
  return j;
}

RewardSettings reward_settings_from_json(const nlohmann::json& j) {
  RewardSettings s;
  if (!j.is_object()) return s;
  each_constant(s, [&j](const char* key, auto& value) {
    if (j.contains(key)) value = j.at(key).get<std::decay_t<decltype(value)>>();
  });
  return s;
}

RewardTerms RewardFunction::operator()(const controllers::Perception& p, bool reached,
                                       bool failed) {
  const sim::VehicleState& s = *p.vehicle;
  RewardTerms t;
  const controllers::LosAngles los = controllers::los_angles(s, p.target->position);
  t.goal = reached ? s_.goal_bonus : -s_.k1 * los.distance;
  // Progress only toward the same target: after a capture the distance jumps to the next one.
  if (!reached && previous_distance_ >= 0 && previous_target_ == p.target_index)
    t.progress = s_.k_progress * (previous_distance_ - los.distance);
  previous_distance_ = los.distance;
  previous_target_ = p.target_index;
  const double e_psi = sim::wrap_angle(los.heading - s.yaw);
  const double e_theta = los.elevation - s.pitch;
  t.los = -s_.k21 * e_psi * e_psi - s_.k22 * e_theta * e_theta;
  if (p.nearest && !p.nearest->empty()) {
    const maps::NearbyObstacle& o = p.nearest->front();
    const double d = std::max(o.distance, 0.0);
    if (d <= s_.rho_o) {
      const double x = 1.0 / (d + 0.1) - 1.0 / s_.rho_o;
      const double dg_over_do = los.distance / std::max(d, 1e-3);
      t.obstacle = std::max(-0.5 * s_.k3 * o.radius * x * x - s_.k3 * o.radius * x * dg_over_do,
                            s_.obstacle_floor);
    }
  }
  t.pitch_rate = rate_term(e_theta, s.q(), s_.k41, s_.k_turn, s_.turn_error);
  t.yaw_rate = rate_term(e_psi, s.r(), s_.k42, s_.k_turn, s_.turn_error);
  // Eq. 37: distance of the command from the moving average of the previous tau1 commands.
  const sim::ActuatorCommand& now = s.actuators;
  if (!history_.empty()) {
    sim::ActuatorCommand avg{0, 0, 0};
    for (const sim::ActuatorCommand& h : history_) {
      avg.thrust += h.thrust, avg.stern_plane += h.stern_plane, avg.rudder += h.rudder;
    }
    const double n = static_cast<double>(history_.size());
    t.thrust = -s_.k51 * std::abs(avg.thrust / n - now.thrust);
    t.stern = -s_.k52 * std::abs(sim::rad_to_deg(avg.stern_plane / n - now.stern_plane));
    t.rudder = -s_.k53 * std::abs(sim::rad_to_deg(avg.rudder / n - now.rudder));
  }
  history_.push_back(now);
  if (static_cast<int>(history_.size()) > s_.tau1) history_.pop_front();
  t.collision = failed ? s_.collision_penalty : 0.0;
  t.total = s_.scale * (t.goal + t.progress + t.los + t.obstacle + t.pitch_rate + t.yaw_rate +
                        t.thrust + t.stern + t.rudder + t.collision);
  return t;
}

}  // namespace auvnav::learning
