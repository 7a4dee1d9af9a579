// Exploration noise for any controller, in the paper's action space: the increment a controller
// asks for (its request minus the held command, over the per-step rate limit, within [-1, 1]) plus
// Gaussian noise, clipped again. Logged flights of a deterministic controller then also hold the
// states one step off its track and how it recovers from them, which a learner flying its own
// (imperfect) copy of that controller will visit.
#pragma once

#include <cstdint>
#include <memory>

#include <auvnav/controllers/controller.hpp>
#include <auvnav/controllers/parameters.hpp>

namespace auvnav::controllers {

struct ActionNoise {
  double sigma = 0.0;      // standard deviation, in increments of the rate limit (1 = 1 N, 1 deg)
  int hold = 1;            // control steps each draw is held for
  std::uint64_t seed = 0;  // mixed with the mission's seed

  // Reads (and marks as read) `action_noise`, `noise_hold` and `noise_seed`, which every
  // controller accepts. Throws ConfigError naming the key for a value out of range.
  static ActionNoise from(const Parameters& p);
};

// `controller` with `noise` added to every command (returned as is when sigma is 0). Draws come
// from a generator seeded by the mission's seed and noise.seed at every reset, so a flight is the
// same whichever thread or process flies it.
std::unique_ptr<Controller> with_action_noise(std::unique_ptr<Controller> controller,
                                              const ActionNoise& noise);

}  // namespace auvnav::controllers
