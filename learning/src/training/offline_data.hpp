// The dataset as offline training reads it (private to learning): validated, repriced if asked,
// grouped into decisions, in a replay buffer with each head's rows and the clonable marks.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/data/replay.hpp>
#include <auvnav/learning/training/offline.hpp>

namespace auvnav::learning::detail {

struct OfflineData {
  ReplayBuffer replay;
  std::vector<std::vector<std::size_t>> head_rows;  // per head, its sources' rows
  std::size_t transitions = 0;
  nlohmann::json rewards;   // the reward's constants, repricing included
  nlohmann::json metadata;  // the dataset's
};

// @throws std::runtime_error naming the file and the config key (clone_sources, heads) when
// the dataset cannot train this config: fewer rows than a batch, a source it does not hold.
OfflineData load_offline_data(const TrainOfflineConfig& config, const std::string& path);

}  // namespace auvnav::learning::detail
