#include "offline_data.hpp"

#include <algorithm>

#include <auvnav/learning/data/dataset.hpp>

namespace auvnav::learning::detail {

namespace {

// The index of source `name` in `data`; refused naming the config key, the file and its sources.
std::size_t source_index(const Dataset& data, const std::string& name, const std::string& key,
                         const std::string& dataset_path) {
  const auto it = std::find(data.sources.begin(), data.sources.end(), name);
  if (it != data.sources.end()) return static_cast<std::size_t>(it - data.sources.begin());
  std::string known;
  for (const std::string& s : data.sources)
    known += (known.empty() ? "" : ", ") + s;
  throw std::runtime_error(key + ": '" + name + "' is not a source of " + dataset_path +
                           " (its sources: " + known + ")");
}

// Per source of `data`, whether the actor may clone its actions: all when `names` is empty.
std::vector<bool> clonable_sources(const Dataset& data, const std::vector<std::string>& names,
                                   const std::string& dataset_path) {
  std::vector<bool> out(data.sources.size(), names.empty());
  for (const std::string& name : names)
    out[source_index(data, name, "clone_sources", dataset_path)] = true;
  return out;
}

// Per source of `data`, the actor head that learns from its rows (-1: none).
std::vector<int> head_of_sources(const Dataset& data,
                                 const std::vector<std::vector<std::string>>& heads,
                                 const std::string& dataset_path) {
  std::vector<int> out(data.sources.size(), -1);
  for (std::size_t k = 0; k < heads.size(); ++k)
    for (const std::string& name : heads[k]) {
      int& head = out[source_index(data, name, "heads", dataset_path)];
      if (head >= 0)
        throw std::runtime_error("heads: '" + name + "' is in heads " + std::to_string(head) +
                                 " and " + std::to_string(k) + "; a source belongs to one head");
      head = static_cast<int>(k);
    }
  return out;
}

Dataset read_for_training(const TrainOfflineConfig& c, const std::string& path) {
  Dataset logged = read_dataset(path);
  if (c.dataset.collision_penalty) try {
      logged = with_collision_penalty(std::move(logged), *c.dataset.collision_penalty);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error(path + ": " + e.what());
    }
  return group_decisions(logged, c.sac.action_repeat);
}

}  // namespace

OfflineData load_offline_data(const TrainOfflineConfig& c, const std::string& path) {
  const Dataset data = read_for_training(c, path);
  const auto batch = static_cast<std::size_t>(c.sac.batch);
  if (data.size() < batch)
    throw std::runtime_error(path + ": " + std::to_string(data.size()) +
                             " transitions, fewer than one batch");
  const std::vector<bool> clonable = clonable_sources(data, c.clone_sources, path);
  const std::vector<int> head_of = head_of_sources(data, c.heads, path);
  OfflineData out{ReplayBuffer(data.size(), *data.layout),
                  std::vector<std::vector<std::size_t>>(c.heads.size()), data.size(),
                  data.metadata.value("reward", nlohmann::json()), data.metadata};
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto source = static_cast<std::size_t>(data.step_sources[i]);
    if (const int k = head_of[source]; k >= 0)
      out.head_rows[static_cast<std::size_t>(k)].push_back(i);
    const auto reward = static_cast<float>(c.dataset.reward_scale * data.rewards[i]);
    const std::size_t w = data.observation_width();
    out.replay.add(&data.observations[i * w], &data.actions[i * kActionWidth], reward,
                   &data.next_observations[i * w], data.terminals[i] != 0, clonable[source]);
  }
  for (std::size_t k = 0; k < c.heads.size(); ++k)
    if (out.head_rows[k].size() < batch)
      throw std::runtime_error(path + ": head " + std::to_string(k) + "'s sources have " +
                               std::to_string(out.head_rows[k].size()) +
                               " transitions, fewer than a batch");
  return out;
}

}  // namespace auvnav::learning::detail
