// Offline datasets: logged transitions in the D4RL layout, in one HDF5 file (docs/datasets.md).
//
//   observations (N, W) f32, actions (N, 3) f32, rewards (N,) f32, next_observations (N, W) f32
//   (W the observation layout's width: 30 for auvnav-paper)
//   terminals (N,) bool, timeouts (N,) bool
//   infos/episode_id (N,) i64, infos/source (N,) i32 (an index into the source names)
//   episodes/{id, source, task, status, success, return, first, steps}: one row per episode
//   metadata/auvnav: the JSON metadata (layout, action scale, reward, suite, command, and
//   status_names: episodes/status's names by number, missions::EpisodeStatus's numbering)
//
// Files are written under a temporary name and renamed, so a killed writer never leaves a file
// that looks complete; reading validates every key, shape and value before anything trains.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/mdp/observation.hpp>

namespace auvnav::learning {

// One episode's row of episodes/: where its transitions are and how it ended.
struct DatasetEpisode {
  std::int64_t id = 0;      // unique in a collection: task * controllers + controller
  std::int32_t source = 0;  // index into Dataset::sources
  std::int32_t task = 0;    // mission index in the suite
  std::int32_t status = 0;  // missions::EpisodeStatus's number (success 1; docs/outputs.md)
  bool success = false;
  double episode_return = 0;
  std::int64_t first = 0;  // row of its first transition
  std::int64_t steps = 0;
};

// A dataset in memory, one entry (or row of W or 3 floats) per transition in each per-step
// array; the file's layout above. Whoever fills one keeps its arrays and episodes consistent:
// read_dataset checks a file's, the other functions here assume it.
struct Dataset {
  std::vector<float> observations, actions, rewards, next_observations;
  std::vector<std::uint8_t> terminals, timeouts;
  std::vector<std::int64_t> episode_ids;
  std::vector<std::int32_t> step_sources;
  std::vector<std::string> sources;  // controller names
  std::vector<DatasetEpisode> episodes;
  nlohmann::json metadata = nlohmann::json::object();
  const ObservationLayout* layout = &kPaperLayout;  // of observations and next_observations

  std::size_t size() const { return rewards.size(); }
  std::size_t observation_width() const { return static_cast<std::size_t>(layout->width); }
  // Appends episode `e` of `from` (with its transitions), renumbering its source into ours (a
  // source name new here is added). `e` must lie within `from`'s transitions.
  // @throws std::out_of_range when e.source is not an index into from.sources;
  // std::invalid_argument when `from` holds another observation layout.
  void append_episode(const Dataset& from, const DatasetEpisode& e);
};

// Writes `data` to `path` in the layout above, atomically (a temporary file renamed into place).
// @throws std::runtime_error naming the file and the key when a write fails.
void write_dataset(const std::string& path, const Dataset& data);

// Reads and validates: every key present, consistent shapes, finite values, actions in [-1, 1],
// episodes that cover the transitions in order, an observation layout this build encodes.
// @throws std::runtime_error naming the file and the key: no such file, not HDF5, a key missing
// or of another shape or type, metadata that is not JSON, another observation layout, a status
// number or name (metadata status_names) that is not a missions::EpisodeStatus. Statuses come
// back in EpisodeStatus's numbering whatever numbering the file's status_names gives.
Dataset read_dataset(const std::string& path);

// Episodes of several files in one. Shards of one collection (same suite, seed, controllers,
// episode count and reward) are merged by episode id, giving exactly the unsharded file; files of
// different collections are concatenated in order, episode ids renumbered after the previous.
// `names` holds one name a part (its file), for the messages and the metadata's merged_from.
// @throws std::runtime_error when `parts` is empty, when two parts hold other observation layouts
// or were priced with other reward
// constants, or, for shards, when an episode id or a shard comes twice or a shard is missing;
// std::invalid_argument when `names` does not hold one name a part.
Dataset merge_datasets(const std::vector<Dataset>& parts, const std::vector<std::string>& names);

// The same episodes as transitions of `repeat` steps each, for a policy that holds each decision
// `repeat` steps (SacConfig::action_repeat): the observation where the block starts, the mean of
// its applied increments (holding the mean gives the same actuator command at the block's end,
// short of saturation), the sum of its rewards, the next observation, terminal and timeout of its
// last step. A block is cut short where its episode ends. repeat 1 returns the data unchanged.
// @throws std::invalid_argument when repeat < 1.
Dataset group_decisions(const Dataset& data, int repeat);

// The same episodes priced as if logged with `collision_penalty` (the reward's constant, before
// its scale) in place of the metadata's: the last reward of every failed episode (collision or
// divergence, the episodes the penalty was charged to) and its return move by
// scale * (new - old), and the metadata records the new constant. Lets offline training weigh a
// failure against the dense terms differently from the reward the data were logged with.
// @throws std::runtime_error naming the key when the metadata's `reward` lacks a number `scale` or
// `collision_penalty`, or naming the episode when a failed episode does not end in a terminal.
Dataset with_collision_penalty(Dataset data, double collision_penalty);

// One source's episodes, steps, successes and mean episode return (`auvnav dataset info`).
struct SourceSummary {
  std::string source;
  long episodes = 0, steps = 0, successes = 0;
  double mean_return = 0;
};
// One summary per source, in the order of Dataset::sources (a source without episodes: zeros).
// @throws std::out_of_range when an episode's source is not an index into the sources.
std::vector<SourceSummary> summarize_dataset(const Dataset& data);

}  // namespace auvnav::learning
