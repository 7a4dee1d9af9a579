// Seeded randomness. Every random draw in auvnav comes from an Rng owned by the episode that
// uses it, so that one seed gives one result and episodes can run in parallel without sharing.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>

namespace auvnav::sim {

// SplitMix64 finalizer: turns (seed, stream) into a well-mixed seed for an independent stream,
// e.g. one per episode of a suite, so that episode k's draws do not depend on how many episodes
// ran before it or on which thread.
constexpr std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Every stream a component derives its generator from, named in one place so that two components
// never share one by accident. The values are fixed: changing one changes every result drawn
// from it. Streams marked "salt" are XORed into a suite's seed before mixing with the task index;
// the others are mix_seed's stream argument (stream_seed), some plus an offset.
enum class RngStream : std::uint64_t {
  kOfflineTraining = 7,        // offline trainer: batches and the updates' draws
  kOnlineTraining = 77,        // train-sac: batches, exploration and the updates' draws
  kWarmupActions = 1000,       // train-sac's warm-up actions, + the environment slot
  kPolicyExploration = 0xac7,  // a policy controller's exploration, + its `seed` parameter
  kActionNoise = 0x4e015e,     // the action_noise wrapper, + its `noise_seed` parameter
  kPlannerSampler = 0xB1A5,    // OMPL planners' own generators
  kSonarNoise = 0x50a4,        // an episode's sonar: its range noise
  kMissionSeed = 0x5eed,       // salt: a generated mission's episode seed
  kWallsFamily = 0x3a11,       // salt: the walls family's draws
  kPillarsFamily = 0x9111a5,   // salt: the pillars family's
  kBoxesFamily = 0xb0e5,       // salt: the boxes family's
  kHarbourFamily = 0x4a7b,     // salt: the harbour family's
  kSeabedFamily = 0x5eabed,    // salt: the seabed family's
  kTaskRedraw = 0x7ed7a3,      // a generated task drawn again when its structures did not fit
};

// The seed of stream `stream` (+ offset) of `seed`.
constexpr std::uint64_t stream_seed(std::uint64_t seed, RngStream stream,
                                    std::uint64_t offset = 0) {
  return mix_seed(seed, static_cast<std::uint64_t>(stream) + offset);
}
// A seed salted by a stream's value (XOR), for generators mixed with a task index after.
constexpr std::uint64_t salted(std::uint64_t seed, RngStream stream) {
  return seed ^ static_cast<std::uint64_t>(stream);
}

// A copyable random generator. The engine (mt19937_64) has a standardized output sequence, and
// the distributions are written here rather than taken from <random>, whose distributions differ
// between standard libraries: the same seed draws the same numbers with any compiler.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  // Standard normal (Box-Muller; one draw per call keeps the generator state simple to reason
  // about).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1], so the log is finite
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  std::uint64_t next_u64() { return engine_(); }

  bool operator==(const Rng& other) const { return engine_ == other.engine_; }

  // The engine's state as text, for checkpoints; set_state() restores it exactly.
  std::string state() const {
    std::ostringstream out;
    out << engine_;
    return out.str();
  }
  void set_state(const std::string& text) {
    std::istringstream in(text);
    in >> engine_;
    if (!in)
      throw std::invalid_argument(
          "rng: not a generator state (expected the 312 numbers of an mt19937_64 and its "
          "position)");
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace auvnav::sim
