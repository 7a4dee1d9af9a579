// Offline datasets: the HDF5 round trip, shards that merge back into the unsharded collection,
// and bad files refused with a message that names the key.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <hdf5.h>
#include <iterator>
#include <set>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/data/replay.hpp>
#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/scenario.hpp>

#include "error_of.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

std::string temp_file(const std::string& name) {
  return (fs::temp_directory_path() / ("auvnav_ds_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

missions::ScenarioFamily small_suite() {
  return missions::load_suite(AUVNAV_EXAMPLES_DIR "/suites/dynamic100.yaml");
}

Dataset collect(const std::vector<std::string>& controllers, int episodes, missions::Shard shard,
                int threads) {
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  CollectSettings s;
  s.controllers = controllers;
  s.episodes = episodes;
  s.shard = shard;
  s.threads = threads;
  s.progress = false;
  return collect_dataset(small_suite(), s,
                         [&](const std::string& n) { return registry.create(n, {}); },
                         {{"suite", "dynamic100.yaml"}});
}

void expect_same(const Dataset& a, const Dataset& b) {
  EXPECT_EQ(a.observations, b.observations);
  EXPECT_EQ(a.next_observations, b.next_observations);
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.rewards, b.rewards);
  EXPECT_EQ(a.terminals, b.terminals);
  EXPECT_EQ(a.timeouts, b.timeouts);
  EXPECT_EQ(a.episode_ids, b.episode_ids);
  EXPECT_EQ(a.step_sources, b.step_sources);
  EXPECT_EQ(a.sources, b.sources);
  ASSERT_EQ(a.episodes.size(), b.episodes.size());
  for (std::size_t i = 0; i < a.episodes.size(); ++i) {
    EXPECT_EQ(a.episodes[i].id, b.episodes[i].id);
    EXPECT_EQ(a.episodes[i].steps, b.episodes[i].steps);
    EXPECT_EQ(a.episodes[i].episode_return, b.episodes[i].episode_return);
  }
}

TEST(Collect, TransitionsChainWithinEpisodesAndActionsAreTheAppliedIncrements) {
  const Dataset d = collect({"pid_apf", "los_pid"}, 3, {}, 2);
  ASSERT_EQ(d.episodes.size(), 6u);
  EXPECT_EQ(d.episodes[1].id, 1);  // task 0, los_pid
  EXPECT_EQ(d.episodes[2].task, 1);
  for (const DatasetEpisode& e : d.episodes) {
    const auto first = static_cast<std::size_t>(e.first);
    const auto last = first + static_cast<std::size_t>(e.steps) - 1;
    for (std::size_t i = first; i < last; ++i) {
      // next_observation of one step is the observation of the next.
      for (int k = 0; k < kPaperObservationWidth; ++k)
        ASSERT_EQ(d.next_observations[i * kPaperObservationWidth + k],
                  d.observations[(i + 1) * kPaperObservationWidth + k]);
      ASSERT_FALSE(d.terminals[i] || d.timeouts[i]);
      // The previous-command part of the observation moves by exactly the recorded action.
      const float rudder_before = d.observations[i * kPaperObservationWidth + 29];
      const float rudder_after = d.next_observations[i * kPaperObservationWidth + 29];
      ASSERT_NEAR((rudder_after - rudder_before) * 30.0f, d.actions[i * kActionWidth + 2], 1e-4);
    }
    EXPECT_TRUE(d.terminals[last] || d.timeouts[last]);
    EXPECT_EQ(d.terminals[last] != 0, e.status != 3) << "timeouts are not terminal";
  }
  for (float a : d.actions)
    ASSERT_LE(std::abs(a), 1.0f);
}

TEST(Collect, ShardsMergeIntoTheUnshardedCollectionAndThreadsChangeNothing) {
  const Dataset whole = collect({"pid_apf", "los_pid"}, 5, {}, 1);
  const Dataset parallel = collect({"pid_apf", "los_pid"}, 5, {}, 2);
  expect_same(whole, parallel);
  const Dataset s0 = collect({"pid_apf", "los_pid"}, 5, {0, 2}, 2);
  const Dataset s1 = collect({"pid_apf", "los_pid"}, 5, {1, 2}, 2);
  const Dataset merged = merge_datasets({s1, s0}, {"s1", "s0"});
  expect_same(whole, merged);
  EXPECT_THROW(merge_datasets({s0, s0}, {"s0", "s0 again"}), std::runtime_error);
}

TEST(Dataset, RoundTripsThroughHdf5) {
  const Dataset d = collect({"pid_apf"}, 2, {}, 2);
  const std::string path = temp_file("roundtrip.h5");
  write_dataset(path, d);
  const Dataset back = read_dataset(path);
  expect_same(d, back);
  EXPECT_EQ(back.metadata.at("controllers"), nlohmann::json({"pid_apf"}));
  EXPECT_EQ(back.metadata.at("observation_layout"), "auvnav-paper");
  const auto summary = summarize_dataset(back);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].episodes, 2);
  EXPECT_EQ(summary[0].steps, static_cast<long>(d.size()));
  fs::remove(path);
}

TEST(Dataset, MergesDifferentCollectionsByRenumbering) {
  const Dataset a = collect({"pid_apf"}, 2, {}, 2);
  const Dataset b = collect({"los_pid"}, 2, {}, 2);
  const Dataset m = merge_datasets({a, b}, {"a", "b"});
  ASSERT_EQ(m.episodes.size(), 4u);
  EXPECT_EQ(m.sources, (std::vector<std::string>{"pid_apf", "los_pid"}));
  EXPECT_EQ(m.episodes[2].id, 2);
  EXPECT_EQ(m.episodes[2].source, 1);
  EXPECT_EQ(m.size(), a.size() + b.size());
}

// Rewrites one key of a good file through the HDF5 C API, as a damaged or foreign file would.
void replace_key(const std::string& path, const std::string& key, const std::vector<float>& v,
                 hsize_t rows, hsize_t width) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, key.c_str(), H5P_DEFAULT);
  if (rows > 0) {
    const hsize_t dims[2] = {rows, width};
    const hid_t space = H5Screate_simple(width ? 2 : 1, dims, nullptr);
    const hid_t set =
        H5Dcreate2(f, key.c_str(), H5T_NATIVE_FLOAT, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(set);
    H5Sclose(space);
  }
  H5Fclose(f);
}

void expect_refused(const std::string& path, const std::string& words) {
  try {
    read_dataset(path);
    ADD_FAILURE() << "accepted " << path;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Dataset, RefusesMissingKeysWrongShapesNanRewardsAndOtherLayouts) {
  const Dataset d = collect({"pid_apf"}, 1, {}, 1);
  const std::string path = temp_file("bad.h5");
  const auto n = static_cast<hsize_t>(d.size());

  write_dataset(path, d);
  replace_key(path, "rewards", {}, 0, 0);
  expect_refused(path, "missing key 'rewards'");

  write_dataset(path, d);
  replace_key(path, "actions", std::vector<float>(n * 2, 0.f), n, 2);
  expect_refused(path, "key 'actions' has shape (" + std::to_string(n) + ", 2), expected (N, 3)");

  write_dataset(path, d);
  std::vector<float> rewards = d.rewards;
  rewards[3] = std::nanf("");
  replace_key(path, "rewards", rewards, n, 0);
  expect_refused(path, "key 'rewards' row 3 is not finite");

  // A transition credited to a source that is not its episode's (an offline trainer indexes its
  // per-source tables by it).
  Dataset foreign = d;
  foreign.step_sources[2] = 7;
  write_dataset(path, foreign);
  expect_refused(path, "key 'infos/source' or 'infos/episode_id' row 2 is not its episode's");

  write_dataset(path, d);
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "metadata/auvnav", H5P_DEFAULT);
    nlohmann::json meta = d.metadata;
    meta["sources"] = d.sources;
    meta["observation_layout"] = "someone-else";
    meta["observation_version"] = 3;
    meta["observation_width"] = 30;
    const std::string text = meta.dump();
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, text.size());
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t set =
        H5Dcreate2(f, "metadata/auvnav", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str());
    H5Dclose(set), H5Sclose(space), H5Tclose(type), H5Fclose(f);
  }
  expect_refused(path, "observation layout someone-else v3");

  std::ofstream(path) << "not a dataset\n";
  expect_refused(path, "not an HDF5 file");
  fs::remove(path);
}

// A file that contradicts itself (edited or assembled by hand) is refused naming the key: a
// source named twice, a success flag against its status, a return that is not its rewards' sum,
// an episode id given twice.
TEST(Dataset, RefusesEpisodesThatContradictThemselves) {
  const Dataset d = collect({"pid_apf"}, 2, {}, 1);
  ASSERT_EQ(d.episodes.size(), 2u);
  const std::string path = temp_file("contradicting.h5");
  const auto refused = [&](Dataset bad, const std::string& words) {
    write_dataset(path, bad);
    expect_refused(path, words);
  };
  Dataset twice = d;
  twice.sources = {"pid_apf", "pid_apf"};
  refused(twice, "sources 0 and 1 are both 'pid_apf'");
  Dataset flag = d;
  flag.episodes[0].success = !flag.episodes[0].success;
  refused(flag, "key 'episodes/success': episodes row 0 says");
  Dataset sum = d;
  sum.episodes[1].episode_return += 5;
  refused(sum, "key 'episodes/return': episodes row 1 is");
  Dataset ids = d;
  ids.episodes[1].id = ids.episodes[0].id;
  for (auto r = static_cast<std::size_t>(ids.episodes[1].first); r < ids.size(); ++r)
    ids.episode_ids[r] = ids.episodes[0].id;
  refused(ids, "repeats episode " + std::to_string(ids.episodes[0].id) + " of row 0");
  fs::remove(path);
}

// Collections are deterministic: merging a file with its copy, or with another collection of
// the same suite and seed by a common controller, would count those flights twice.
TEST(Dataset, TheSameCollectionTwiceIsNotMerged) {
  const Dataset a = collect({"pid_apf"}, 2, {}, 1);
  const std::string message = test_support::error_of([&] {
    merge_datasets({a, a}, {"a.h5", "copy.h5"});
  });
  EXPECT_NE(message.find("copy.h5 and a.h5 fly the same tasks of the same suite and seed with "
                         "pid_apf"),
            std::string::npos)
      << message;
  const Dataset longer = collect({"los_pid", "pid_apf"}, 3, {}, 1);
  EXPECT_NE(test_support::error_of([&] {
              merge_datasets({a, longer}, {"a.h5", "longer.h5"});
            }).find("with pid_apf"),
            std::string::npos);
}

// Metadata rewritten as a variable-length string, as h5py writes a Python str (a user editing a
// dataset's metadata in Python), is read as auvnav's own fixed-length one.
TEST(Dataset, MetadataAsAVariableLengthStringIsRead) {
  const Dataset d = collect({"pid_apf"}, 1, {}, 1);
  const std::string path = temp_file("vlen.h5");
  write_dataset(path, d);
  nlohmann::json meta = read_dataset(path).metadata;
  meta["sources"] = d.sources;
  meta["edited"] = "in Python";
  {
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    H5Ldelete(f, "metadata/auvnav", H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, H5T_VARIABLE);
    H5Tset_cset(type, H5T_CSET_UTF8);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t set =
        H5Dcreate2(f, "metadata/auvnav", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::string text = meta.dump();
    const char* p = text.c_str();
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p);
    H5Dclose(set), H5Sclose(space), H5Tclose(type), H5Fclose(f);
  }
  EXPECT_EQ(read_dataset(path).metadata.at("edited"), "in Python");
  fs::remove(path);
}

TEST(Dataset, AFailedWriteLeavesTheOldFileAndNoTemporary) {
  const Dataset d = collect({"pid_apf"}, 1, {}, 1);
  const std::string path = temp_file("keep.h5");
  write_dataset(path, d);
  const auto size_before = fs::file_size(path);
  EXPECT_NO_THROW(read_dataset(path));
  // A directory where the file should go makes the rename fail after the temporary is written.
  const std::string blocked = temp_file("blocked.h5");
  fs::create_directories(blocked + "/x");
  EXPECT_THROW(write_dataset(blocked, d), std::runtime_error);
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(entry.path().string().find(blocked + ".tmp"), std::string::npos) << entry.path();
  EXPECT_EQ(fs::file_size(path), size_before);
  fs::remove_all(blocked);
  fs::remove(path);
}

// Two episodes of 7 and 3 steps grouped in decisions of 3: blocks of 3, 3, 1 and 3, with values
// worked out by hand from the rows below (row i: observation i, action (i, -i, 0.5), reward i).
TEST(Dataset, GroupsStepsIntoDecisionsWithinEpisodes) {
  Dataset d;
  d.sources = {"a", "b"};
  for (int i = 0; i < 10; ++i) {
    for (std::size_t k = 0; k < kPaperObservationWidth; ++k) {
      d.observations.push_back(static_cast<float>(i));
      d.next_observations.push_back(static_cast<float>(i + 1));
    }
    d.actions.insert(d.actions.end(), {0.1f * i, -0.1f * i, 0.5f});
    d.rewards.push_back(static_cast<float>(i));
    d.terminals.push_back(i == 6);
    d.timeouts.push_back(i == 9);
    d.episode_ids.push_back(i < 7 ? 0 : 1);
    d.step_sources.push_back(i < 7 ? 0 : 1);
  }
  d.episodes = {{0, 0, 0, 0, true, 21.0, 0, 7}, {1, 1, 1, 0, false, 24.0, 7, 3}};
  const Dataset g = group_decisions(d, 3);
  ASSERT_EQ(g.size(), 4u);
  EXPECT_EQ(g.rewards, (std::vector<float>{0 + 1 + 2, 3 + 4 + 5, 6, 7 + 8 + 9}));
  EXPECT_EQ(g.observations[1 * kPaperObservationWidth], 3.0f);
  EXPECT_EQ(g.next_observations[1 * kPaperObservationWidth], 6.0f);  // after row 5
  EXPECT_EQ(g.next_observations[2 * kPaperObservationWidth], 7.0f);  // the episode's last step
  EXPECT_EQ(g.observations[3 * kPaperObservationWidth], 7.0f);  // the next episode starts afresh
  EXPECT_NEAR(g.actions[0], 0.1f, 1e-6);                        // mean of 0, 0.1, 0.2
  EXPECT_NEAR(g.actions[1], -0.1f, 1e-6);
  EXPECT_NEAR(g.actions[3 * 2], 0.6f, 1e-6);  // block of row 6 alone
  EXPECT_NEAR(g.actions[3 * 3], 0.8f, 1e-6);  // mean of 0.7, 0.8, 0.9
  EXPECT_EQ(g.actions[3 * 3 + 2], 0.5f);
  EXPECT_EQ(g.terminals, (std::vector<std::uint8_t>{0, 0, 1, 0}));
  EXPECT_EQ(g.timeouts, (std::vector<std::uint8_t>{0, 0, 0, 1}));
  EXPECT_EQ(g.episode_ids, (std::vector<std::int64_t>{0, 0, 0, 1}));
  EXPECT_EQ(g.step_sources, (std::vector<std::int32_t>{0, 0, 0, 1}));
  ASSERT_EQ(g.episodes.size(), 2u);
  EXPECT_EQ(g.episodes[1].first, 3);
  EXPECT_EQ(g.episodes[1].steps, 1);
  EXPECT_EQ(g.episodes[0].steps, 3);
  const Dataset same = group_decisions(d, 1);
  EXPECT_EQ(same.rewards, d.rewards);
}

// Repricing failures offline gives the rewards a collection logged with that penalty records.
TEST(Dataset, RepricedFailuresEqualFlightsLoggedWithThatPenalty) {
  auto fly = [](double penalty) {
    controllers::Registry registry;
    controllers::register_builtin_controllers(registry);
    CollectSettings s;
    s.controllers = {"los_pid"};  // no avoidance: many of its flights collide
    s.episodes = 12;
    s.threads = 1;
    s.progress = false;
    s.reward.collision_penalty = penalty;
    return collect_dataset(small_suite(), s,
                           [&](const std::string& n) { return registry.create(n, {}); }, {});
  };
  const Dataset logged = fly(RewardSettings{}.collision_penalty), wanted = fly(-12345.0);
  const Dataset repriced = with_collision_penalty(logged, -12345.0);
  ASSERT_EQ(repriced.size(), wanted.size());
  int failed = 0;
  for (const DatasetEpisode& e : wanted.episodes)
    failed += end_flags(static_cast<missions::EpisodeStatus>(e.status)).failed;
  ASSERT_GT(failed, 0) << "the test needs flights that fail";
  int moved = 0;
  for (std::size_t i = 0; i < wanted.size(); ++i) {
    EXPECT_NEAR(repriced.rewards[i], wanted.rewards[i], 1e-4f * std::abs(wanted.rewards[i]))
        << "row " << i;
    moved += repriced.rewards[i] != logged.rewards[i];
  }
  EXPECT_EQ(moved, failed);  // one reward per failed flight, no other
  for (std::size_t i = 0; i < wanted.episodes.size(); ++i)
    EXPECT_NEAR(repriced.episodes[i].episode_return, wanted.episodes[i].episode_return, 1e-3);
  EXPECT_EQ(repriced.metadata.at("reward").at("collision_penalty"), -12345.0);
  EXPECT_EQ(repriced.observations, logged.observations);
  EXPECT_EQ(repriced.actions, logged.actions);
}

TEST(Dataset, AFailedFlightThatDoesNotEndInATerminalIsNotRepriced) {
  Dataset d;
  d.metadata["reward"] = {{"scale", 0.01}, {"collision_penalty", -3000.0}};
  d.rewards = {1.0f, 2.0f};
  d.terminals = {0, 0};  // a collision must end in a terminal
  d.episodes = {
      {7, 0, 0, static_cast<std::int32_t>(missions::EpisodeStatus::diverged), false, 3.0, 0, 2}};
  try {
    with_collision_penalty(d, -1.0);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("episode 7"), std::string::npos) << e.what();
  }
  d.terminals = {0, 1};  // diverged flights pay the penalty too
  EXPECT_FLOAT_EQ(with_collision_penalty(d, -1000.0).rewards[1], 2.0f + 0.01f * 2000.0f);
}

TEST(Dataset, RepricingWithoutTheRewardConstantsIsRefusedNamingThem) {
  Dataset d;
  d.metadata["reward"] = {{"scale", 0.01}};
  try {
    with_collision_penalty(d, -1.0);
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("collision_penalty"), std::string::npos) << e.what();
  }
}

// A dataset of one one-step episode per status given, valid for read_dataset.
Dataset one_step_episodes(const std::vector<missions::EpisodeStatus>& statuses) {
  Dataset d;
  d.sources = {"x"};
  for (std::size_t i = 0; i < statuses.size(); ++i) {
    d.observations.insert(d.observations.end(), kPaperObservationWidth, 0.5f);
    d.next_observations.insert(d.next_observations.end(), kPaperObservationWidth, 0.25f);
    d.actions.insert(d.actions.end(), kActionWidth, 0.0f);
    d.rewards.push_back(1.0f);
    d.terminals.push_back(statuses[i] != missions::EpisodeStatus::timeout);
    d.timeouts.push_back(statuses[i] == missions::EpisodeStatus::timeout);
    d.episode_ids.push_back(static_cast<std::int64_t>(i));
    d.step_sources.push_back(0);
    d.episodes.push_back({static_cast<std::int64_t>(i), 0, static_cast<std::int32_t>(i),
                          static_cast<std::int32_t>(statuses[i]),
                          statuses[i] == missions::EpisodeStatus::success, 1.0,
                          static_cast<std::int64_t>(i), 1});
  }
  return d;
}

std::vector<std::int32_t> stored_statuses(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, "episodes/status", H5P_DEFAULT);
  const hid_t space = H5Dget_space(set);
  std::vector<std::int32_t> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
  H5Dread(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space), H5Dclose(set), H5Fclose(f);
  return v;
}

nlohmann::json stored_metadata(const std::string& path) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t set = H5Dopen2(f, "metadata/auvnav", H5P_DEFAULT);
  const hid_t type = H5Dget_type(set);
  std::string text(H5Tget_size(type), '\0');
  H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.data());
  H5Tclose(type), H5Dclose(set), H5Fclose(f);
  return nlohmann::json::parse(text.c_str());
}

// Rewrites episodes/status and metadata/auvnav, as a file numbered otherwise would hold them.
void restate(const std::string& path, const std::vector<std::int32_t>& statuses,
             const nlohmann::json& meta) {
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  H5Ldelete(f, "episodes/status", H5P_DEFAULT);
  H5Ldelete(f, "metadata/auvnav", H5P_DEFAULT);
  const hsize_t rows = statuses.size();
  hid_t space = H5Screate_simple(1, &rows, nullptr);
  hid_t set = H5Dcreate2(f, "episodes/status", H5T_NATIVE_INT32, space, H5P_DEFAULT, H5P_DEFAULT,
                         H5P_DEFAULT);
  H5Dwrite(set, H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, statuses.data());
  H5Dclose(set), H5Sclose(space);
  const std::string text = meta.dump();
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, text.size());
  space = H5Screate(H5S_SCALAR);
  set = H5Dcreate2(f, "metadata/auvnav", type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str());
  H5Dclose(set), H5Sclose(space), H5Tclose(type), H5Fclose(f);
}

// One numbering of statuses in every output (docs/outputs.md): EpisodeStatus's, running 0,
// success 1, ..., as datasets' episodes/status and compare's comparison.log store them.
TEST(StatusNumbering, DatasetsAndTheComparisonLogNumberStatusesAlike) {
  using missions::EpisodeStatus;
  const std::vector<std::string> names = {"running", "success",  "collision",
                                          "timeout", "diverged", "controller_error"};
  EXPECT_EQ(missions::episode_status_names(), names);
  EXPECT_EQ(static_cast<int>(EpisodeStatus::success), 1);
  EXPECT_EQ(static_cast<int>(EpisodeStatus::controller_error), 5);
  const std::vector<EpisodeStatus> ended = {EpisodeStatus::success, EpisodeStatus::collision,
                                            EpisodeStatus::timeout, EpisodeStatus::diverged,
                                            EpisodeStatus::controller_error};
  const std::vector<std::int32_t> numbers = {1, 2, 3, 4, 5};

  // comparison.log: the enum lists the names by number, and each run's first value is its number.
  std::vector<missions::EpisodeRecord> records;
  for (std::size_t i = 0; i < ended.size(); ++i) {
    missions::EpisodeRecord r;
    r.task = static_cast<int>(i);
    r.controller = "x";
    r.summary.status = ended[i];
    records.push_back(r);
  }
  std::istringstream log(missions::ompl_benchmark_log(records, {"x"}, nlohmann::json::object()));
  std::string line;
  bool enum_seen = false;
  std::vector<std::int32_t> logged;
  while (std::getline(log, line)) {
    if (line.rfind("episode_status|", 0) == 0) {
      EXPECT_EQ(line, "episode_status|running|success|collision|timeout|diverged|controller_error");
      enum_seen = true;
    }
    if (line == "5 runs")
      for (int k = 0; k < 5 && std::getline(log, line); ++k)
        logged.push_back(std::stoi(line.substr(0, line.find(';'))));
  }
  EXPECT_TRUE(enum_seen);
  EXPECT_EQ(logged, numbers);

  // A dataset: the same numbers in episodes/status, their names in metadata status_names.
  const std::string path = temp_file("statuses.h5");
  write_dataset(path, one_step_episodes(ended));
  EXPECT_EQ(stored_statuses(path), numbers);
  nlohmann::json meta = stored_metadata(path);
  EXPECT_EQ(meta.at("status_names"), nlohmann::json(names));
  std::vector<std::int32_t> back;
  for (const DatasetEpisode& e : read_dataset(path).episodes)
    back.push_back(e.status);
  EXPECT_EQ(back, numbers);

  // A file whose status_names number otherwise (success 0, as comparison.log once did) is read
  // by name; a name or a number that is no status is refused, naming the file.
  meta["status_names"] = {"success", "collision", "timeout", "diverged", "controller_error"};
  restate(path, {0, 1, 2, 3, 4}, meta);
  back.clear();
  for (const DatasetEpisode& e : read_dataset(path).episodes)
    back.push_back(e.status);
  EXPECT_EQ(back, numbers);
  restate(path, {0, 1, 2, 3, 5}, meta);
  expect_refused(path, "key 'episodes/status' row 4 is 5, expected a status number 0 to 4");
  meta["status_names"] = {"success", "collision", "lost", "diverged", "controller_error"};
  restate(path, {0, 1, 2, 3, 4}, meta);
  expect_refused(path, "metadata 'status_names' lists 'lost'");
  fs::remove(path);
}

// pid_apf over the first `episodes` tasks of dynamic100, observed in `layout`.
Dataset collect_in(const ObservationLayout& layout, int episodes) {
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  CollectSettings s;
  s.controllers = {"pid_apf"};
  s.episodes = episodes;
  s.progress = false;
  s.layout = &layout;
  return collect_dataset(small_suite(), s,
                         [&](const std::string& n) { return registry.create(n, {}); },
                         {{"suite", "dynamic100.yaml"}});
}

TEST(Dataset, SonarObservationsAreCollectedAndRoundTripWithTheirLayout) {
  const Dataset d = collect_in(kSonarLayout, 2);
  constexpr std::size_t w = 170;
  ASSERT_EQ(d.layout, &kSonarLayout);
  ASSERT_EQ(d.observation_width(), w);
  ASSERT_EQ(d.episodes.size(), 2u);
  ASSERT_GT(d.size(), 10u);
  ASSERT_EQ(d.observations.size(), d.size() * w);
  ASSERT_EQ(d.next_observations.size(), d.size() * w);
  // Every sonar number is a fraction of the range (1: no return), and the fan saw something.
  long returns = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t b = 21; b < 149; ++b)
      for (const std::vector<float>* o : {&d.observations, &d.next_observations}) {
        const float x = (*o)[i * w + b];
        ASSERT_GE(x, 0.f) << "row " << i << " beam " << b - 21;
        ASSERT_LE(x, 1.f) << "row " << i << " beam " << b - 21;
        returns += x < 1.f;
      }
  EXPECT_GT(returns, 0);
  for (const DatasetEpisode& e : d.episodes) {
    const auto first = static_cast<std::size_t>(e.first);
    for (std::size_t i = first; i + 1 < first + static_cast<std::size_t>(e.steps); ++i) {
      for (std::size_t k = 0; k < w; ++k)
        ASSERT_EQ(d.next_observations[i * w + k], d.observations[(i + 1) * w + k]) << i;
      // The rudder of the previous command (18 + 2) moves by the recorded action.
      ASSERT_NEAR((d.next_observations[i * w + 20] - d.observations[i * w + 20]) * 30.0f,
                  d.actions[i * kActionWidth + 2], 1e-4);
    }
  }
  const std::string path = temp_file("sonar.h5");
  write_dataset(path, d);
  const Dataset back = read_dataset(path);
  EXPECT_EQ(back.layout, &kSonarLayout);
  EXPECT_EQ(back.observation_width(), w);
  EXPECT_EQ(back.metadata.at("observation_layout"), "auvnav-sonar");
  EXPECT_EQ(back.metadata.at("observation_version"), 1);
  EXPECT_EQ(back.metadata.at("observation_width"), 170);
  expect_same(d, back);
  fs::remove(path);
}

TEST(Dataset, DatasetsOfTwoLayoutsAreNotMerged) {
  const Dataset sonar = collect_in(kSonarLayout, 1), paper = collect_in(kPaperLayout, 1);
  ASSERT_EQ(paper.layout, &kPaperLayout);
  EXPECT_EQ(paper.observations.size(), paper.size() * 30);
  for (const auto& [parts, names] :
       {std::make_pair(std::vector<Dataset>{sonar, paper},
                       std::vector<std::string>{"sonar.h5", "paper.h5"}),
        std::make_pair(std::vector<Dataset>{paper, sonar},
                       std::vector<std::string>{"paper.h5", "sonar.h5"})}) {
    const std::string refused = test_support::error_of([&] { merge_datasets(parts, names); });
    for (const char* words : {"sonar.h5", "paper.h5", "auvnav-sonar", "auvnav-paper"})
      EXPECT_NE(refused.find(words), std::string::npos) << words << " in: " << refused;
  }
  Dataset another_seed = sonar;  // as if collected with --seed 12345
  another_seed.metadata["seed"] = 12345;
  EXPECT_NO_THROW(merge_datasets({sonar, another_seed}, {"a.h5", "b.h5"}));
  Dataset into = paper;
  EXPECT_THROW(into.append_episode(sonar, sonar.episodes[0]), std::invalid_argument);
  EXPECT_EQ(into.size(), paper.size());
}

// Rows whose every number says where it is: row r's observation k is r * 1000 + k.
void add_known_rows(ReplayBuffer& replay, int rows) {
  const auto w = static_cast<std::size_t>(replay.layout().width);
  std::vector<float> obs(w), next(w);
  for (int r = 0; r < rows; ++r) {
    for (std::size_t k = 0; k < w; ++k) {
      obs[k] = static_cast<float>(r * 1000 + static_cast<int>(k));
      next[k] = obs[k] + 0.5f;
    }
    const float act[3] = {static_cast<float>(r) / 100, -0.5f, 0.25f};
    replay.add(obs.data(), act, static_cast<float>(r) * 2, next.data(), r % 4 == 3);
  }
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Replay, SonarRowsRoundTripAndAnotherLayoutIsRefusedNamingBoth) {
  ReplayBuffer saved(32, kSonarLayout);
  EXPECT_EQ(&saved.layout(), &kSonarLayout);
  add_known_rows(saved, 20);
  const std::string path = temp_file("sonar_replay.bin");
  saved.save(path);
  // The header: format 2's magic, the layout's name NUL-padded to 32 bytes, version, width,
  // capacity, size, position, then the rows.
  const std::string bytes = bytes_of(path);
  ASSERT_EQ(bytes.size(), 8 + 32 + 4 + 4 + 3 * 8 + 20 * (170 + 3 + 1 + 170 + 1) * sizeof(float));
  EXPECT_EQ(bytes.substr(0, 8), "AUVRPLY2");
  EXPECT_EQ(bytes.substr(8, 32), std::string("auvnav-sonar") + std::string(20, '\0'));
  std::int32_t version = 0, width = 0;
  std::uint64_t capacity = 0, size = 0, position = 0;
  std::memcpy(&version, bytes.data() + 40, 4);
  std::memcpy(&width, bytes.data() + 44, 4);
  std::memcpy(&capacity, bytes.data() + 48, 8);
  std::memcpy(&size, bytes.data() + 56, 8);
  std::memcpy(&position, bytes.data() + 64, 8);
  EXPECT_EQ(version, 1);
  EXPECT_EQ(width, 170);
  EXPECT_EQ(capacity, 32u);
  EXPECT_EQ(size, 20u);
  EXPECT_EQ(position, 20u);

  ReplayBuffer loaded(32, kSonarLayout);
  loaded.load(path);
  EXPECT_EQ(loaded.size(), 20u);
  sim::Rng r1(7), r2(7);
  const Batch a = saved.sample(64, r1), b = loaded.sample(64, r2);
  ASSERT_EQ(a.obs.size(1), 170);
  EXPECT_TRUE(torch::equal(a.obs, b.obs));
  EXPECT_TRUE(torch::equal(a.act, b.act));
  EXPECT_TRUE(torch::equal(a.reward, b.reward));
  EXPECT_TRUE(torch::equal(a.next_obs, b.next_obs));
  EXPECT_TRUE(torch::equal(a.done, b.done));
  for (long k = 0; k < 64; ++k) {  // each drawn row whole, at the full width
    const float row = std::floor(b.obs[k][0].item<float>() / 1000);
    EXPECT_EQ(b.obs[k][169].item<float>(), row * 1000 + 169);
    EXPECT_EQ(b.next_obs[k][169].item<float>(), row * 1000 + 169.5f);
    EXPECT_EQ(b.reward[k][0].item<float>(), row * 2);
  }
  // Further rows after a load go where the saved buffer's would.
  add_known_rows(saved, 3);
  add_known_rows(loaded, 3);
  sim::Rng r3(8), r4(8);
  EXPECT_TRUE(torch::equal(saved.sample(64, r3).obs, loaded.sample(64, r4).obs));

  ReplayBuffer paper(32);
  add_known_rows(paper, 2);
  const std::string refused = test_support::error_of([&] { paper.load(path); });
  for (const std::string& words : {path, std::string("auvnav-sonar v1 (170 numbers)"),
                                   std::string("auvnav-paper v1 (30 numbers)")})
    EXPECT_NE(refused.find(words), std::string::npos) << words << " in: " << refused;
  EXPECT_EQ(paper.size(), 2u);  // kept what it held
  fs::remove(path);
}

template <class T>
void put_raw(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}

// A file of the first format (no layout name), written here byte by byte, holds auvnav-paper
// observations: it loads into a paper buffer, and a sonar buffer refuses it naming both.
TEST(Replay, AFirstFormatFileLoadsAsThePaperLayout) {
  constexpr int rows = 3;
  std::string file = "AUVRPLY1";
  put_raw(file, std::int32_t{1});
  put_raw(file, std::int32_t{30});
  put_raw(file, std::uint64_t{16});
  put_raw(file, std::uint64_t{rows});
  put_raw(file, std::uint64_t{rows});
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < 30; ++k)
      put_raw(file, static_cast<float>(r * 1000 + k));
  for (int r = 0; r < rows; ++r)
    for (float a : {0.1f * static_cast<float>(r), -0.5f, 0.25f})
      put_raw(file, a);
  for (int r = 0; r < rows; ++r)
    put_raw(file, static_cast<float>(r) * 2);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < 30; ++k)
      put_raw(file, static_cast<float>(r * 1000 + k) + 0.5f);
  for (int r = 0; r < rows; ++r)
    put_raw(file, r == rows - 1 ? 1.f : 0.f);
  const std::string path = temp_file("format1_replay.bin");
  std::ofstream(path, std::ios::binary) << file;

  ReplayBuffer paper(16);
  paper.load(path);
  ASSERT_EQ(paper.size(), 3u);
  sim::Rng rng(3);
  const Batch b = paper.sample(40, rng);
  ASSERT_EQ(b.obs.size(1), 30);
  std::set<int> seen;
  for (long k = 0; k < 40; ++k) {
    const int r = static_cast<int>(b.obs[k][0].item<float>()) / 1000;
    ASSERT_GE(r, 0);
    ASSERT_LT(r, rows);
    seen.insert(r);
    for (long j = 0; j < 30; ++j) {
      ASSERT_EQ(b.obs[k][j].item<float>(), static_cast<float>(r * 1000 + j));
      ASSERT_EQ(b.next_obs[k][j].item<float>(), static_cast<float>(r * 1000 + j) + 0.5f);
    }
    EXPECT_EQ(b.act[k][0].item<float>(), 0.1f * static_cast<float>(r));
    EXPECT_EQ(b.act[k][1].item<float>(), -0.5f);
    EXPECT_EQ(b.act[k][2].item<float>(), 0.25f);
    EXPECT_EQ(b.reward[k][0].item<float>(), static_cast<float>(r) * 2);
    EXPECT_EQ(b.done[k][0].item<float>(), r == rows - 1 ? 1.f : 0.f);
  }
  EXPECT_EQ(seen.size(), 3u);

  ReplayBuffer sonar(16, kSonarLayout);
  const std::string refused = test_support::error_of([&] { sonar.load(path); });
  for (const char* words : {"auvnav-paper v1 (30 numbers)", "auvnav-sonar v1 (170 numbers)"})
    EXPECT_NE(refused.find(words), std::string::npos) << words << " in: " << refused;
  EXPECT_EQ(sonar.size(), 0u);
  fs::remove(path);
}

}  // namespace
}  // namespace auvnav::learning
