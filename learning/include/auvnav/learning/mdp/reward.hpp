// The paper's reward (eq. 30-38), every constant configurable, every term reported on its own so
// that shaping can be inspected. Defaults and the reason for each: docs/learning.md.
#pragma once

#include <deque>

#include <nlohmann/json.hpp>

#include <auvnav/controllers/controller.hpp>

namespace auvnav::learning {

// The reward's constants, as the reward: section of a config names them. No range is checked,
// here or by the config readers: a negative tau1 or a zero rho_o is taken as given.
struct RewardSettings {
  // The per-step terms are all penalties, so an episode that ends early looks good unless ending
  // badly costs more than any timeout: the worst step is about -2.7 (raw), 800 of them about
  // -2200, above the -3000 of a collision or divergence. The LOS term is the strongest dense
  // signal: it is what teaches the policy to point at the target before it ever reaches one.
  double scale = 0.01;            // k (eq. 38): returns of order 10
  double goal_bonus = 1000.0;     // r_g inside the capture radius (eq. 30)
  double k1 = 0.005;              // r_g = -k1 d_g elsewhere, per m
  double k21 = 0.1, k22 = 0.1;    // r_los = -k21 e_psi^2 - k22 e_theta^2 (eq. 33)
  double k3 = 1.0;                // r_obs gain (eq. 34)
  double rho_o = 8.0;             // r_obs influence distance, m
  double obstacle_floor = -1000;  // r_obs is never below this (eq. 34's max)
  double k41 = 0.1, k42 = 0.1;    // r_q, r_r damping branch: -k q^2 (eq. 35-36)
  double k_turn = 0.05;           // weight of the paper's -1/(|q| + 0.1) "turn now" branch
  double turn_error = 1.0;        // rad: "large" pitch/heading error in eq. 35-36
  double k51 = 0.01, k52 = 0.01, k53 = 0.01;  // r_T, r_ds, r_dr per N and per degree (eq. 37)
  int tau1 = 5;                               // moving-average window of eq. 37, steps
  double collision_penalty = -3000.0;  // added once on contact or divergence (the episode ends)
  // Not in the paper: potential-based progress shaping, k_progress per metre closed on the
  // current target (Ng, Harada, Russell 1999: it leaves the optimal policy unchanged). The
  // paper's -k1 d_g says where the target is but barely changes from one step to the next;
  // this term is what made the policy learn to fly at the target (docs/learning.md). 0 = paper.
  double k_progress = 20.0;
};

// Every constant by name, as configs spell them (for datasets' and policies' metadata).
nlohmann::json to_json(const RewardSettings& s);
// Back from to_json (a dataset's "reward" metadata); a constant not named keeps its default.
// @throws nlohmann::json::exception when a named constant is not a number.
RewardSettings reward_settings_from_json(const nlohmann::json& j);

// One step's reward term by term, each raw (before the scale k), and their scaled sum.
struct RewardTerms {
  double goal = 0, progress = 0, los = 0, obstacle = 0, pitch_rate = 0, yaw_rate = 0, thrust = 0,
         stern = 0, rudder = 0, collision = 0;
  double total = 0;  // scale * sum
};

// Tracks the command history eq. 37 needs and the distance the progress term compares with;
// one per episode.
class RewardFunction {
 public:
  explicit RewardFunction(const RewardSettings& s = {}) : s_(s) {}
  // Forgets the episode's history: call at the start of every episode.
  void reset() {
    history_.clear();
    previous_distance_ = -1;
  }
  const RewardSettings& settings() const { return s_; }

  // The reward of arriving in `p` (after the step) with the actuators it shows, `reached` when a
  // target was captured in the step and `failed` on contact or divergence (p.vehicle and
  // p.target must be set). Call once a step: it records the step's command and distance.
  RewardTerms operator()(const controllers::Perception& p, bool reached, bool failed);

 private:
  RewardSettings s_;
  std::deque<sim::ActuatorCommand> history_;
  double previous_distance_ = -1;  // to the same target one step before; < 0 when none
  int previous_target_ = -1;
};

}  // namespace auvnav::learning
