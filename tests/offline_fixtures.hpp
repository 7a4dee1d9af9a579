// What the offline-learning tests (test_cql.cpp, test_iql.cpp) share: networks small enough to
// train in milliseconds, and a few real pid_apf flights logged to an HDF5 file once per process.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <unistd.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/iql.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::learning::fixtures {

inline SacConfig tiny() {
  SacConfig c;
  c.hidden = 32;
  c.layers = 2;
  c.batch = 64;
  c.critic_lr = c.actor_lr = 1e-3;
  return c;
}

// pid_apf over the first four tasks of dynamic100, in a file of this process's own.
inline const std::string& small_dataset() {
  static const std::string path = [] {
    controllers::Registry registry;
    controllers::register_builtin_controllers(registry);
    CollectSettings s;
    s.controllers = {"pid_apf"};
    s.episodes = 4;
    s.progress = false;
    const Dataset d =
        collect_dataset(missions::load_suite(AUVNAV_EXAMPLES_DIR "/suites/dynamic100.yaml"), s,
                        [&](const std::string& n) { return registry.create(n, {}); }, {});
    const std::string p = (std::filesystem::temp_directory_path() /
                           ("auvnav_offline_" + std::to_string(::getpid()) + ".h5"))
                              .string();
    write_dataset(p, d);
    return p;
  }();
  return path;
}

// Two networks with the same parameters, bit for bit.
inline bool same_parameters(torch::nn::Module& x, torch::nn::Module& y) {
  const auto px = x.parameters(), py = y.parameters();
  if (px.size() != py.size()) return false;
  for (std::size_t i = 0; i < px.size(); ++i)
    if (!torch::equal(px[i], py[i])) return false;
  return true;
}

// A file's whole text.
inline std::string text_of(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What `f` threw, or "(nothing thrown)".
inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(nothing thrown)";
}

// Trains `c` into root/straight in one go, and into root/resumed stopped at checkpoint_every and
// resumed; returns the resumed run's result. The caller compares the two folders.
inline TrainResult train_straight_and_resumed(const TrainOfflineConfig& c,
                                              const std::filesystem::path& root) {
  std::filesystem::remove_all(root);
  train_offline(c, small_dataset(), (root / "straight").string(), Start::kAfresh, "test");
  TrainOfflineConfig half = c;
  half.total_updates = c.checkpoint_every;
  train_offline(half, small_dataset(), (root / "resumed").string(), Start::kAfresh, "test");
  return train_offline(c, small_dataset(), (root / "resumed").string(), Start::kFromCheckpoint,
                       "test");
}

}  // namespace auvnav::learning::fixtures
