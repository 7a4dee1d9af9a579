// CQL with a switching actor of several heads (CqlConfig::heads): each head learns from its own
// sources' rows, the policy flies the head the critics value most, and the trained folder flies
// as `select`.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <unistd.h>
#include <utility>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/iql.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

#include "error_of.hpp"
#include "nn/critic_pass.hpp"
#include "offline_fixtures.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

using fixtures::message_of;
using fixtures::text_of;
using fixtures::tiny;

const float kActionOfA[3] = {0.6f, -0.4f, 0.2f};
const float kActionOfB[3] = {-0.5f, 0.3f, -0.7f};

// Two sources over the same four tasks, each logging one constant action (A's and B's), so that
// what a head learned says whose rows it learned from.
const std::string& two_source_dataset() {
  static const std::string path = [] {
    controllers::Registry registry;
    controllers::register_builtin_controllers(registry);
    CollectSettings s;
    s.controllers = {"pid_apf", "los_pid"};
    s.episodes = 4;
    s.progress = false;
    Dataset d =
        collect_dataset(missions::load_suite(AUVNAV_EXAMPLES_DIR "/suites/dynamic100.yaml"), s,
                        [&](const std::string& n) { return registry.create(n, {}); }, {});
    d.sources = {"a", "b"};
    for (std::size_t i = 0; i < d.size(); ++i)
      for (int j = 0; j < 3; ++j)
        d.actions[3 * i + j] = d.step_sources[i] == 0 ? kActionOfA[j] : kActionOfB[j];
    const std::string p =
        (fs::temp_directory_path() / ("auvnav_heads_" + std::to_string(::getpid()) + ".h5"))
            .string();
    write_dataset(p, d);
    return p;
  }();
  return path;
}

TrainOfflineConfig two_heads(long updates) {
  TrainOfflineConfig c = load_train_offline_config("");
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 1;
  c.sac = tiny();
  c.settings.cql.sampled_actions = 2;
  c.heads = {{"a"}, {"b"}};
  c.total_updates = c.eval_every = c.checkpoint_every = updates;
  return c;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

TEST(CqlHeads, EachHeadLearnsTheActionsOfItsOwnSources) {
  TrainOfflineConfig c = two_heads(300);
  c.settings.cql.bc_steps = 300;  // cloning only: each head's mean goes to its sources' one action
  const fs::path out = scratch("auvnav_heads_own");
  train_offline(c, two_source_dataset(), out.string(), Start::kAfresh, "test");
  // On observations of the data (the first rows, A's), the mean of each head's greedy action
  // (A and B differ by 0.7 or more in every channel).
  const Dataset d = read_dataset(two_source_dataset());
  const torch::Tensor obs =
      torch::from_blob(const_cast<float*>(d.observations.data()), {50, kPaperObservationWidth})
          .clone();
  const torch::Tensor a = load_actor((out / "policy" / "head-0").string())->greedy(obs).mean(0);
  const torch::Tensor b = load_actor((out / "policy" / "head-1").string())->greedy(obs).mean(0);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(a[j].item<float>(), kActionOfA[j], 0.15) << "head 0, channel " << j;
    EXPECT_NEAR(b[j].item<float>(), kActionOfB[j], 0.15) << "head 1, channel " << j;
  }
  fs::remove_all(out);
}

TEST(CqlHeads, TheSwitchFliesEachRowsHeadOfHighestValue) {
  Cql cql(tiny(), {}, 5, 3);
  ActorCritic& agent = cql.model();
  ASSERT_EQ(agent.heads(), 3);
  torch::manual_seed(9);
  const torch::Tensor obs = torch::randn({64, kPaperObservationWidth});
  const torch::Tensor chosen = agent.switch_greedy(obs);
  std::vector<torch::Tensor> proposals;
  for (int k = 0; k < 3; ++k)
    proposals.push_back(agent.policy(k)->greedy(obs));
  // Each row's values by hand: the input is the observation beside the action.
  std::vector<int> picked(3, 0);
  for (long i = 0; i < obs.size(0); ++i) {
    int best = -1;
    float best_q = 0;
    for (int k = 0; k < 3; ++k) {
      const torch::Tensor in = torch::cat({obs[i], proposals[k][i]}).view({1, -1});
      const float q = agent.critics()->forward(in).min().item<float>();
      if (best < 0 || q > best_q) best = k, best_q = q;
    }
    ++picked[best];
    EXPECT_TRUE(torch::allclose(chosen[i], proposals[best][i])) << "row " << i;
  }
  // Untrained heads differ, so the switch is no single head.
  EXPECT_LT(*std::max_element(picked.begin(), picked.end()), 64);
}

// As `select` flies it: a row keeps its head until another is worth more than the margin.
TEST(CqlHeads, TheSwitchKeepsEachRowsHeadUnlessAnotherIsWorthTheMargin) {
  Cql cql(tiny(), {}, 5, 3);
  ActorCritic& agent = cql.model();
  torch::manual_seed(11);
  const torch::Tensor first = torch::randn({64, kPaperObservationWidth});
  const torch::Tensor then = torch::randn({64, kPaperObservationWidth});
  std::vector<std::int64_t> flying;
  // No head flies yet: each row takes its best, as without a margin.
  EXPECT_TRUE(torch::equal(agent.switch_greedy(first, &flying, 1e9), agent.switch_greedy(first)));
  ASSERT_EQ(flying.size(), 64u);
  const std::vector<std::int64_t> before = flying;

  // Each row's values by hand; the margin is the median gain of a better head, so that about
  // half of the rows whose best head changed take it.
  std::vector<std::vector<float>> q(64, std::vector<float>(3));
  std::vector<float> gaps;
  for (long i = 0; i < 64; ++i) {
    for (int k = 0; k < 3; ++k) {
      const torch::Tensor a = agent.policy(k)->greedy(then[i].view({1, -1}));
      const torch::Tensor in = torch::cat({then[i], a[0]}).view({1, -1});
      q[i][k] = agent.critics()->forward(in).min().item<float>();
    }
    const float gap = *std::max_element(q[i].begin(), q[i].end()) - q[i][before[i]];
    if (gap > 0) gaps.push_back(gap);
  }
  ASSERT_GE(gaps.size(), 8u) << "too few rows whose best head changed to test the margin";
  // Midway between two gains, so that batched and by-hand values (which differ in the last
  // bits) fall on the same side of it.
  std::sort(gaps.begin(), gaps.end());
  const std::size_t half = gaps.size() / 2;
  ASSERT_GT(gaps[half] - gaps[half - 1], 1e-5f);
  const double margin = 0.5 * (gaps[half - 1] + gaps[half]);
  const torch::Tensor flown = agent.switch_greedy(then, &flying, margin);
  int kept = 0, changed = 0;
  for (long i = 0; i < 64; ++i) {
    const long best = std::max_element(q[i].begin(), q[i].end()) - q[i].begin();
    const long expected = q[i][best] > q[i][before[i]] + margin ? best : before[i];
    EXPECT_EQ(flying[i], expected) << "row " << i;
    const torch::Tensor own =
        agent.policy(static_cast<int>(expected))->greedy(then[i].view({1, -1}));
    EXPECT_TRUE(torch::allclose(flown[i], own[0])) << "row " << i;
    if (best != before[i]) (expected == before[i] ? kept : changed) += 1;
  }
  // Both sides of the rule were exercised: better heads that took over, and some that did not.
  EXPECT_EQ(kept + changed, static_cast<int>(gaps.size()));
  EXPECT_GT(changed, 0);
  EXPECT_GT(kept, 0);
}

TEST(CqlHeads, TheTrainedFolderFliesAsSelectAndResumesExactly) {
  TrainOfflineConfig c = two_heads(20);
  c.sac.policy_average = 0.1;
  c.settings.cql.bc_steps = 5;
  c.checkpoint_every = 10;
  const fs::path root = scratch("auvnav_heads_resume");
  train_offline(c, two_source_dataset(), (root / "straight").string(), Start::kAfresh, "test");
  TrainOfflineConfig half = c;
  half.total_updates = 10;
  train_offline(half, two_source_dataset(), (root / "resumed").string(), Start::kAfresh, "test");
  train_offline(c, two_source_dataset(), (root / "resumed").string(), Start::kFromCheckpoint,
                "test");
  for (const char* head : {"head-0", "head-1"}) {
    Actor x = load_actor((root / "straight" / "policy" / head).string());
    Actor y = load_actor((root / "resumed" / "policy" / head).string());
    EXPECT_TRUE(fixtures::same_parameters(*x, *y)) << head;
  }
  const fs::path policy = root / "straight" / "policy";
  EnsembleMlp qx = load_critics(policy.string());
  EnsembleMlp qy = load_critics((root / "resumed" / "policy").string());
  EXPECT_TRUE(fixtures::same_parameters(*qx, *qy));
  std::ifstream select_file(policy / "select.json");
  const nlohmann::json select = nlohmann::json::parse(select_file);
  EXPECT_EQ(select.at("among"), "head-0+head-1");
  EXPECT_EQ(select.at("margin"), kDefaultSwitchMargin);
  std::ifstream meta(policy / "actor.json");
  EXPECT_EQ(nlohmann::json::parse(meta).at("heads"), 2);

  // No single actor: refused naming the way to fly it.
  const std::string why = message_of([&] { load_actor(policy.string()); });
  EXPECT_NE(why.find("select:model=" + policy.string()), std::string::npos) << why;
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  register_learning_controllers(registry);
  auto flown = registry.create_from_spec("select:model=" + policy.string() + ":margin=0");
  const missions::Mission mission =
      missions::load_mission(AUVNAV_EXAMPLES_DIR "/missions/fig13_multi_target_a.yaml");
  const missions::EpisodeResult r = missions::run_episode(
      mission, *flown, std::make_shared<const sim::Remus100>(), maps::WorldMap(mission.world));
  EXPECT_FALSE(r.trajectory.empty());
  // The note counts the decisions each head flew: one per action_repeat steps, begun or not.
  long head0 = -1, head1 = -1, switches = -1;
  ASSERT_EQ(std::sscanf(r.summary.controller_note.c_str(), "head-0=%ld head-1=%ld switches=%ld",
                        &head0, &head1, &switches),
            3)
      << r.summary.controller_note;
  const int repeat = c.sac.action_repeat;
  EXPECT_EQ(head0 + head1, (r.summary.steps + repeat - 1) / repeat);
  EXPECT_GE(switches, 0);
  EXPECT_LE(switches, head0 + head1 - 1);
  fs::remove_all(root);
}

// Training's evaluation row is the saved folder flown as `select` over the same tasks: the
// curves are the shipped policy's. Two heads of constant increments drive the actuators into
// their limits, where the critics must value what the vehicle applies; margin 0 (recorded in
// select.json) lets untrained critics switch heads.
TEST(CqlHeads, TrainingEvaluatesWhatSelectFlies) {
  TrainOfflineConfig c = two_heads(20);
  c.settings.cql.bc_steps = 5;
  c.switch_margin = 0;
  c.validation_episodes = 3;
  const fs::path out = scratch("auvnav_heads_eval");
  train_offline(c, two_source_dataset(), out.string(), Start::kAfresh, "test");
  std::ifstream eval(out / "eval.csv");
  std::string header, row;
  ASSERT_TRUE(std::getline(eval, header) && std::getline(eval, row));

  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  register_learning_controllers(registry);
  auto flown = registry.create_from_spec("select:model=" + (out / "policy").string());
  const missions::ScenarioFamily family = missions::load_suite(c.validation_suite);
  int successes = 0, collisions = 0, timeouts = 0;
  long switches = 0;
  double path = 0, clearance = 0;
  for (int i = 0; i < c.validation_episodes; ++i) {
    const missions::Mission m = missions::generate_mission(family, i);
    const missions::EpisodeSummary s =
        missions::run_episode(m, *flown, std::make_shared<const sim::Remus100>(),
                              maps::WorldMap(m.world))
            .summary;
    successes += s.status == missions::EpisodeStatus::success;
    collisions += s.status == missions::EpisodeStatus::collision;
    timeouts += s.status == missions::EpisodeStatus::timeout;
    switches += std::stol(s.controller_note.substr(s.controller_note.find("switches=") + 9));
    path += s.path_length / c.validation_episodes;
    clearance += s.min_clearance / c.validation_episodes;
  }
  char expected[128];
  std::snprintf(expected, sizeof expected, "20,%d,%d,%d,%d,%.3f,%.3f,", c.validation_episodes,
                successes, collisions, timeouts, path, clearance);
  EXPECT_EQ(row.rfind(expected, 0), 0u) << "eval.csv: " << row << "\nselect: " << expected;
  EXPECT_GT(switches, 0) << "no switch: the rows would agree whatever the valuing";
  fs::remove_all(out);
}

// A checkpoint continues only with the heads it was trained with: fewer would drop a head
// without a word, others would give a head rows it never learned from.
TEST(CqlHeads, AResumeWithOtherHeadsIsRefusedKeepingTheRun) {
  const TrainOfflineConfig c = two_heads(10);
  const fs::path out = scratch("auvnav_heads_other");
  train_offline(c, two_source_dataset(), out.string(), Start::kAfresh, "test");
  // What the run wrote (10 updates: an evaluation and a checkpoint, no train.csv row yet).
  const fs::path checkpoint = out / "checkpoints" / "update-10" / "state.json";
  const std::string curve = text_of(out / "eval.csv"), state = text_of(checkpoint);
  ASSERT_FALSE(curve.empty());
  ASSERT_FALSE(state.empty());
  TrainOfflineConfig swapped = two_heads(20);
  swapped.heads = {{"b"}, {"a"}};
  TrainOfflineConfig one = two_heads(20);
  one.heads.clear();
  for (const auto& [config, want] : std::vector<std::pair<TrainOfflineConfig, std::string>>{
           {swapped, R"(heads [["b"],["a"]], but the checkpoint was trained with [["a"],["b"]])"},
           {one, R"(heads [], but the checkpoint was trained with [["a"],["b"]])"}}) {
    const std::string said = message_of([&] {
      train_offline(config, two_source_dataset(), out.string(), Start::kFromCheckpoint, "test");
    });
    EXPECT_NE(said.find(want), std::string::npos) << said;
    EXPECT_EQ(text_of(out / "eval.csv"), curve);
    EXPECT_EQ(text_of(checkpoint), state);
  }
  fs::remove_all(out);
}

TEST(CqlHeads, BadHeadsAreRefusedNamingWhatIsWrong) {
  auto config_file = [](const std::string& text) {
    const fs::path p = scratch("auvnav_heads_config") += ".yaml";
    std::ofstream(p) << text;
    return p;
  };
  const fs::path ok = config_file("heads: [[sac], [pid_apf, \"pid_apf:action_noise=0.3\"]]\n");
  const TrainOfflineConfig c = load_train_offline_config(ok.string());
  EXPECT_EQ(c.heads.size(), 2u);
  EXPECT_EQ(c.heads[1][1], "pid_apf:action_noise=0.3");
  EXPECT_EQ(c.switch_margin, kDefaultSwitchMargin);
  fs::remove(ok);
  const fs::path margin = config_file("heads: [[sac], [pid_apf]]\nswitch_margin: 0.25\n");
  EXPECT_EQ(load_train_offline_config(margin.string()).switch_margin, 0.25);
  fs::remove(margin);
  for (const auto& [text, want] : std::vector<std::pair<std::string, std::string>>{
           {"heads: [[sac]]\n", ":1: heads: expected a list of two or more heads"},
           {"heads: [sac, pid_apf]\n", ":1: heads: expected a list of two or more heads"},
           {"heads: [[sac], []]\n", ":1: heads: expected a list of two or more heads"},
           {"heads: [[sac], [pid_apf]]\nalgorithm: iql\n",
            "heads: an actor of several heads is trained by cql"},
           {"heads: [[sac], [pid_apf]]\nclone_sources: [sac]\n", "heads and clone_sources"},
           {"switch_margin: 1\n", ":1: switch_margin: given without heads"},
           {"heads: [[sac], [pid_apf]]\nswitch_margin: -1\n",
            ":2: switch_margin: expected a number in [0, 1e9]"},
           {"heads: [[sac], [pid_apf]]\nswitch_margin: 2e9\n",
            ":2: switch_margin: expected a number in [0, 1e9]"},
           {"heads: [[sac], [pid_apf]]\nswitch_margin: wide\n", "switch_margin"}}) {
    const fs::path f = config_file(text);
    const std::string said = message_of([&] { load_train_offline_config(f.string()); });
    EXPECT_NE(said.find(f.string()), std::string::npos) << said;
    EXPECT_NE(said.find(want), std::string::npos) << said;
    fs::remove(f);
  }
  // Against the dataset, before anything is written.
  const fs::path out = scratch("auvnav_heads_bad_out");
  for (const auto& [heads, want] :
       std::vector<std::pair<std::vector<std::vector<std::string>>, std::string>>{
           {{{"a"}, {"c"}},
            "heads: 'c' is not a source of " + two_source_dataset() + " (its sources: a, b)"},
           {{{"a"}, {"a", "b"}}, "heads: 'a' is in heads 0 and 1"}}) {
    TrainOfflineConfig bad = two_heads(10);
    bad.heads = heads;
    const std::string said = message_of(
        [&] { train_offline(bad, two_source_dataset(), out.string(), Start::kAfresh, "test"); });
    EXPECT_NE(said.find(want), std::string::npos) << said;
    EXPECT_FALSE(fs::exists(out / "train.csv"));
  }
  fs::remove_all(out);
}

// The shipped switching CQL policies, one recipe with two seeds: each a select folder of two
// heads that says how it was made, refused as a single actor, and flown through the paper's
// multi-target mission (Fig. 13) to every target, with no collision.
TEST(CqlHeads, TheShippedSwitchesFlyTheMultiTargetMission) {
  for (const auto& [folder, seed] : {std::pair<std::string, int>{"cql_heads", 1},
                                     std::pair<std::string, int>{"cql_heads_seed2", 2}}) {
    SCOPED_TRACE(folder);
    const std::string dir = AUVNAV_MODELS_DIR "/" + folder;
    std::ifstream meta_file(dir + "/actor.json");
    const nlohmann::json meta = nlohmann::json::parse(meta_file);
    EXPECT_EQ(meta.at("heads"), 2);
    EXPECT_EQ(meta.at("provenance").at("algorithm"), "cql");
    EXPECT_EQ(meta.at("provenance").at("updates"), 110000);
    EXPECT_EQ(meta.at("provenance").at("seed"), seed);
    std::ifstream select(dir + "/select.json");
    EXPECT_EQ(nlohmann::json::parse(select).at("among"), "head-0+head-1");
    EXPECT_THROW(load_actor(dir), std::runtime_error);

    controllers::Registry registry;
    controllers::register_builtin_controllers(registry);
    register_learning_controllers(registry);
    auto flown = registry.create_from_spec("select:model=" + dir);
    const missions::Mission mission =
        missions::load_mission(AUVNAV_EXAMPLES_DIR "/missions/fig13_multi_target_a.yaml");
    const missions::EpisodeResult r = missions::run_episode(
        mission, *flown, std::make_shared<const sim::Remus100>(), maps::WorldMap(mission.world));
    EXPECT_EQ(r.summary.status, missions::EpisodeStatus::success) << r.summary.detail;
    EXPECT_EQ(r.summary.targets_reached, r.summary.target_count);
    EXPECT_GT(r.summary.min_clearance, 0.0);
  }
}

// A select.json that names another count of members than actor.json's heads (edited or copied
// from another folder) is refused naming both.
TEST(CqlHeads, ASelectFileOfAnotherHeadCountIsRefused) {
  const fs::path dir = fs::temp_directory_path() / ("auvnav_heads_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(AUVNAV_MODELS_DIR "/cql_heads", dir, fs::copy_options::recursive);
  std::ofstream(dir / "select.json") << R"({"among": "head-0+head-1+head-1", "margin": 1})";
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  register_learning_controllers(registry);
  const std::string why =
      test_support::error_of([&] { registry.create_from_spec("select:model=" + dir.string()); });
  EXPECT_NE(why.find("select.json: among \"head-0+head-1+head-1\" names 3 members, but "
                     "actor.json says 2 heads"),
            std::string::npos)
      << why;
  std::ofstream(dir / "select.json") << R"({"among": "head-1+head-0", "margin": 1})";
  EXPECT_EQ(
      test_support::error_of([&] { registry.create_from_spec("select:model=" + dir.string()); }),
      "(no error)");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvnav::learning
