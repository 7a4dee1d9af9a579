// CQL on logged data, and the TorchScript export of an actor.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <torch/script.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/iql.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/policies/critic_choice.hpp>
#include <auvnav/learning/policies/greedy_policy.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/torchscript.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/missions/scenario.hpp>

#include "error_of.hpp"
#include "nn/critic_pass.hpp"
#include "offline_fixtures.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

using fixtures::message_of;
using fixtures::small_dataset;
using fixtures::tiny;

TEST(Cql, ThePenaltyPushesQOfUnseenActionsBelowQOfLoggedOnes) {
  const Dataset d = read_dataset(small_dataset());
  ReplayBuffer replay(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    replay.add(&d.observations[i * kPaperObservationWidth], &d.actions[i * kActionWidth],
               d.rewards[i], &d.next_observations[i * kPaperObservationWidth], d.terminals[i] != 0);
  CqlConfig cql;
  cql.sampled_actions = 4;
  Cql agent(tiny(), cql, 5);
  sim::Rng rng(9);
  UpdateStats first, last;
  for (int i = 0; i < 300; ++i) {
    last = agent.update(replay.sample(64, rng), rng);
    if (i == 0) first = last;
  }
  // The gap log-sum-exp(Q) - Q(data) is what the penalty minimizes.
  EXPECT_LT(last.cql_gap, first.cql_gap);
  EXPECT_EQ(last.cql_weight, 5.0);
  EXPECT_TRUE(std::isfinite(last.critic_loss));
}

ReplayBuffer replay_of(const Dataset& d) {
  ReplayBuffer replay(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    replay.add(&d.observations[i * kPaperObservationWidth], &d.actions[i * kActionWidth],
               d.rewards[i], &d.next_observations[i * kPaperObservationWidth], d.terminals[i] != 0);
  return replay;
}

std::vector<torch::Tensor> all_parameters(ActorCritic& m) {
  std::vector<torch::Tensor> all;
  for (Actor& a : m.actors())
    for (const torch::Tensor& p : a->parameters())
      all.push_back(p);
  for (const torch::Tensor& p : m.critics()->parameters())
    all.push_back(p);
  for (const torch::Tensor& p : m.target_critics()->parameters())
    all.push_back(p);
  return all;
}

// The largest difference between two models' parameters (0: the same bits).
double parameter_difference(ActorCritic& a, ActorCritic& b) {
  const auto pa = all_parameters(a), pb = all_parameters(b);
  double worst = 0;
  for (std::size_t i = 0; i < pa.size(); ++i)
    worst = std::max(worst, (pa[i] - pb[i]).abs().max().item<double>());
  return worst;
}

using MakeAlgorithm = std::function<std::unique_ptr<Algorithm>(const SacConfig&)>;

// Three updates of the algorithm `make` builds with `c`, on its own draws, with the update
// threads given.
std::unique_ptr<Algorithm> three_updates(const MakeAlgorithm& make, const SacConfig& c, int threads,
                                         int heads) {
  static const ReplayBuffer replay = replay_of(read_dataset(small_dataset()));
  std::unique_ptr<Algorithm> agent = make(c);
  agent->model().set_update_threads(threads);
  sim::Rng rng(3);
  for (int i = 0; i < 3; ++i) {
    const Batch b = replay.sample(64, rng);
    std::vector<Batch> per_head;
    for (int k = 0; k < heads && heads > 1; ++k)
      per_head.push_back(replay.sample(32, rng));
    agent->update(b, rng, per_head);
  }
  return agent;
}

// Batch shards decide the arithmetic, threads only who does it: two shards give the same bits on
// one thread as on two, for SAC and for CQL in the forms that pause the shards for a batch-wide
// weight (Lagrange, TD3+BC's term) and with two heads; and they follow one shard to rounding.
TEST(BatchShards, TwoThreadsGiveTheBitsOfOneAndOneShardWithinRounding) {
  CqlConfig paused;
  paused.sampled_actions = 3;
  paused.lagrange = true;
  paused.bc_weight = 0.5;
  CqlConfig plain;
  plain.sampled_actions = 3;
  plain.bc_steps = 1;
  struct Case {
    std::string name;
    MakeAlgorithm make;
    int heads;
  };
  const std::vector<Case> cases{
      {"sac", [](const SacConfig& c) { return std::make_unique<Sac>(c, 5); }, 1},
      {"cql, lagrange and bc_weight",
       [&](const SacConfig& c) { return std::make_unique<Cql>(c, paused, 5); }, 1},
      {"cql, two heads", [&](const SacConfig& c) { return std::make_unique<Cql>(c, plain, 5, 2); },
       2}};
  SacConfig sharded = tiny();
  sharded.batch_shards = 2;
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    auto one_thread = three_updates(k.make, sharded, 1, k.heads);
    auto two_threads = three_updates(k.make, sharded, 2, k.heads);
    auto unsharded = three_updates(k.make, tiny(), 1, k.heads);
    EXPECT_EQ(parameter_difference(one_thread->model(), two_threads->model()), 0.0);
    const double rounding = parameter_difference(one_thread->model(), unsharded->model());
    EXPECT_GT(rounding, 0.0);  // the shards' sums are not the whole batch's
    EXPECT_LT(rounding, 1e-5);
  }
}

TEST(BatchShards, ASettingOfMoreShardsThanRowsIsRefusedByName) {
  nlohmann::json j = tiny().to_json();
  j["batch_shards"] = j["batch"].get<int>() + 1;
  EXPECT_NE(message_of([&] { SacConfig::from_json(j); }).find("sac.batch_shards"),
            std::string::npos);
}

TEST(TrainOffline, AValidationOfNoEpisodesIsRefusedNamingTheLine) {
  const fs::path file = fs::temp_directory_path() / "auvnav_no_validation_episodes.yaml";
  std::ofstream(file) << "total_updates: 10\nvalidation:\n  episodes: 0\n";
  EXPECT_NE(message_of([&] {
              load_train_offline_config(file.string());
            }).find(file.string() + ":3: validation.episodes: 0, expected a whole number >= 1"),
            std::string::npos);
  fs::remove(file);
}

// The hand-written passes against LibTorch's autograd on the same ensemble: Q of B states with
// M actions each, and the gradients of a random linear function of Q.
TEST(CriticPass, ForwardAndBackwardEqualAutograd) {
  torch::manual_seed(3);
  const long b = 7, m = 5;
  EnsembleMlp net(2, kPaperObservationWidth + kActionWidth, 16, 3, 1);
  const torch::Tensor states = torch::randn({b, kPaperObservationWidth});
  const torch::Tensor actions = torch::rand({b, m, kActionWidth}) * 2 - 1;
  const torch::Tensor weights = torch::randn({2, b, m});

  // Autograd: every (state, action) row written out.
  torch::Tensor act = actions.clone().requires_grad_(true);
  const torch::Tensor rows =
      torch::cat({states.unsqueeze(1).expand({b, m, kPaperObservationWidth}), act}, 2)
          .reshape({b * m, -1});
  const torch::Tensor q_ref = net->forward(rows).view({2, b, m});
  (q_ref * weights).sum().backward();
  std::vector<torch::Tensor> grads_ref;
  for (const auto& p : net->parameters()) {
    grads_ref.push_back(p.grad().clone());
    p.mutable_grad().zero_();
  }

  CriticTape tape;
  const torch::Tensor q = critic_forward(*net, states, actions, &tape);
  EXPECT_TRUE(torch::allclose(q, q_ref.detach(), 1e-5, 1e-6));
  const torch::Tensor da = critic_backward(*net, tape, weights, CriticGradients::kBoth);
  const auto params = net->parameters();
  for (std::size_t i = 0; i < params.size(); ++i)
    EXPECT_TRUE(torch::allclose(params[i].grad(), grads_ref[i], 1e-4, 1e-5)) << "parameter " << i;
  // dL/da summed over the twins is what autograd gives the shared action.
  EXPECT_TRUE(torch::allclose(da.sum(0), act.grad(), 1e-4, 1e-5));
}

// The controllers' matrix-vector path gives the actor's greedy action to float rounding.
TEST(GreedyPolicy, ActsAsTheActorsGreedyForward) {
  torch::manual_seed(4);
  Actor actor(kPaperObservationWidth, kActionWidth, 128, 4);
  GreedyPolicy policy(actor);
  sim::Rng rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    Observation o(kPaperObservationWidth);
    for (float& x : o)
      x = static_cast<float>(3 * rng.normal());
    const torch::Tensor in = torch::from_blob(o.data(), {1, kPaperObservationWidth}).clone();
    const torch::Tensor ref = actor->greedy(in).detach();
    const Action a = policy.act(o);
    for (int i = 0; i < kActionWidth; ++i)
      EXPECT_NEAR(a[static_cast<std::size_t>(i)], ref[0][i].item<float>(), 2e-6) << trial;
  }
}

Observation test_observation(int trial) {
  Observation o(kPaperObservationWidth);
  for (float& x : o)
    x = static_cast<float>(3 * std::sin(trial + 0.37 * (&x - o.data())));
  return o;
}

// Exploring draws tanh(mean + std * n) from the actor's own Gaussian, n from the given generator.
TEST(GreedyPolicy, SamplesFromTheActorsGaussian) {
  torch::manual_seed(5);
  Actor actor(kPaperObservationWidth, kActionWidth, 128, 4);
  GreedyPolicy policy(actor);
  sim::Rng rng(3), noise(3);
  for (int trial = 0; trial < 20; ++trial) {
    Observation o = test_observation(trial);
    const torch::Tensor in = torch::from_blob(o.data(), {1, kPaperObservationWidth}).clone();
    const auto [mean, log_std] = actor->forward(in);
    const Action a = policy.sample(o, rng);
    for (int i = 0; i < kActionWidth; ++i) {
      const double expected = std::tanh(mean[0][i].item<double>() +
                                        std::exp(log_std[0][i].item<double>()) * noise.normal());
      EXPECT_NEAR(a[static_cast<std::size_t>(i)], expected, 1e-5) << trial;
    }
    EXPECT_NE(a, policy.act(o));
  }
}

// The proposals are the greedy action, then what `sample` would have drawn from the same
// generator.
TEST(GreedyPolicy, ProposalsAreTheMeanThenTheActorsDraws) {
  torch::manual_seed(6);
  Actor actor(kPaperObservationWidth, kActionWidth, 32, 2);
  GreedyPolicy policy(actor), reference(actor);
  sim::Rng rng(9), same(9);
  const Observation o = test_observation(1);
  const std::vector<Action> p = policy.candidates(o, 4, rng);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0], reference.act(o));
  for (std::size_t k = 1; k < p.size(); ++k)
    EXPECT_EQ(p[k], reference.sample(o, same)) << k;
}

// A policy folder with its critics: actor.json, actor.pt and critics.pt.
fs::path policy_with_critics(EnsembleMlp& critics) {
  const fs::path dir = fs::temp_directory_path() / ("auvnav_choice_" + std::to_string(::getpid()));
  Actor actor(kPaperObservationWidth, kActionWidth, 32, 2);
  save_actor(actor, tiny(), {{"purpose", "test"}}, dir.string());
  save_critics(critics, dir.string());
  return dir;
}

// The value of a proposal is the smaller twin's Q(s, a), computed here by the ensemble module's
// own forward on [s, a] (not the hand-written pass CriticChoice uses); the choice is its argmax.
TEST(CriticChoice, TakesTheProposalOfHighestValueByTheSmallerTwin) {
  torch::manual_seed(8);
  EnsembleMlp critics(2, kPaperObservationWidth + kActionWidth, 32, 2, 1);
  const fs::path dir = policy_with_critics(critics);
  CriticChoice choice(dir.string());
  const Observation o = test_observation(2);
  std::vector<Action> proposals;
  for (int k = 0; k < 6; ++k)
    proposals.push_back({0.3f * k - 0.8f, std::sin(1.0f * k), 0.5f - 0.2f * k});
  torch::NoGradGuard guard;
  const torch::Tensor s =
      torch::from_blob(const_cast<float*>(o.data()), {1, kPaperObservationWidth})
          .expand({6, kPaperObservationWidth});
  const torch::Tensor a =
      torch::from_blob(proposals.data(), {6, kActionWidth}, torch::kFloat).clone();
  const torch::Tensor want = std::get<0>(critics->forward(torch::cat({s, a}, 1)).min(0)).view({6});
  const std::vector<float> got = choice.values(o, proposals);
  ASSERT_EQ(got.size(), 6u);
  for (int k = 0; k < 6; ++k)
    EXPECT_NEAR(got[static_cast<std::size_t>(k)], want[k].item<float>(), 1e-5) << k;
  const long best = want.argmax().item<long>();
  EXPECT_EQ(choice.choose(o, proposals), proposals[static_cast<std::size_t>(best)]);
  fs::remove_all(dir);
}

// Options that cannot work are refused when the controller is made: explore with proposals, a
// fractional count, and proposals without critics (naming the missing file).
TEST(CriticChoice, BadProposalsAreRefusedNamingWhatIsWrong) {
  torch::manual_seed(8);
  EnsembleMlp critics(2, kPaperObservationWidth + kActionWidth, 32, 2, 1);
  const fs::path dir = policy_with_critics(critics);
  controllers::Registry registry;
  register_learning_controllers(registry);
  const std::string spec = "policy:model=" + dir.string();
  EXPECT_NO_THROW(registry.create_from_spec(spec + ":proposals=4"));
  EXPECT_THROW(registry.create_from_spec(spec + ":proposals=4:explore=true"),
               controllers::ConfigError);
  EXPECT_THROW(registry.create_from_spec(spec + ":proposals=2.5"), controllers::ConfigError);
  fs::remove(dir / "critics.pt");
  try {
    registry.create_from_spec(spec + ":proposals=4");
    ADD_FAILURE() << "expected a refusal";
  } catch (const controllers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("critics.pt"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(registry.create_from_spec(spec));  // greedy needs no critics
  fs::remove_all(dir);
}

TEST(TrainCql, ResumingGivesTheSameResultAsAnUninterruptedRun) {
  TrainOfflineConfig c = load_train_offline_config("");
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 2;
  c.sac = tiny();
  c.sac.policy_average = 0.1;  // the averaged policy is what ships: it must resume too
  c.settings.cql.sampled_actions = 3;
  c.settings.cql.bc_steps = 45;  // the resume at 30 falls inside the cloning warm start
  c.total_updates = 60;
  c.eval_every = 60;
  c.checkpoint_every = 30;
  const fs::path root =
      fs::temp_directory_path() / ("auvnav_cql_resume_" + std::to_string(::getpid()));
  const TrainResult r = fixtures::train_straight_and_resumed(c, root);
  EXPECT_EQ(r.updates, 60);
  {  // the exported critics resume too
    EnsembleMlp qa = load_critics((root / "straight" / "policy").string());
    EnsembleMlp qb = load_critics((root / "resumed" / "policy").string());
    EXPECT_TRUE(fixtures::same_parameters(*qa, *qb));
  }
  Actor a = load_actor((root / "straight" / "policy").string());
  Actor b = load_actor((root / "resumed" / "policy").string());
  EXPECT_TRUE(fixtures::same_parameters(*a, *b));
  fs::remove_all(root);
}

// A run killed between checkpoints had logged rows past its last one, the last perhaps cut short;
// the resumed run logs them again, once.
TEST(TrainCql, AResumeDropsTheRowsLoggedPastItsCheckpoint) {
  TrainOfflineConfig c = load_train_offline_config("");
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 2;
  c.sac = tiny();
  c.settings.cql.sampled_actions = 3;
  c.total_updates = 20;
  c.eval_every = 10;
  c.checkpoint_every = 20;
  const fs::path out =
      fs::temp_directory_path() / ("auvnav_cql_killed_" + std::to_string(::getpid()));
  fs::remove_all(out);
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  {  // what a kill after update 30 leaves behind the checkpoint at 20, the last row cut short
    std::ofstream eval(out / "eval.csv", std::ios::app);
    eval << "30,99,99,0,0,0,0,0,0\n4";
  }
  c.total_updates = 40;
  train_offline(c, small_dataset(), out.string(), Start::kFromCheckpoint, "test");
  std::ifstream eval(out / "eval.csv");
  std::string line;
  std::getline(eval, line);
  std::vector<std::string> rows;
  while (std::getline(eval, line))
    rows.push_back(line.substr(0, line.find(',', line.find(',') + 1)));  // updates,episodes
  EXPECT_EQ(rows, (std::vector<std::string>{"10,2", "20,2", "30,2", "40,2"}));
  fs::remove_all(out);
}

TEST(DatasetHandling, ACollisionPenaltyIsKeptOnlyWhenGivenAndMustBeANumber) {
  EXPECT_FALSE(DatasetHandling::from_json(nlohmann::json::object()).collision_penalty);
  EXPECT_FALSE(
      DatasetHandling::from_json(nlohmann::json::object()).to_json().contains("collision_penalty"));
  const DatasetHandling dear = DatasetHandling::from_json({{"collision_penalty", -10000}});
  ASSERT_TRUE(dear.collision_penalty);
  EXPECT_EQ(*dear.collision_penalty, -10000.0);
  EXPECT_EQ(*DatasetHandling::from_json(dear.to_json()).collision_penalty, -10000.0);
  try {
    DatasetHandling::from_json({{"collision_penalty", "dear"}});
    FAIL() << "expected a refusal";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("dataset.collision_penalty: expected a finite number"),
              std::string::npos)
        << e.what();
  }
}

// Ten updates of a tiny network, one evaluation and one checkpoint at the end.
TrainOfflineConfig ten_updates() {
  TrainOfflineConfig c = load_train_offline_config("");
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 1;
  c.sac = tiny();
  c.settings.cql.sampled_actions = 2;
  c.total_updates = c.eval_every = c.checkpoint_every = 10;
  return c;
}

// checkpoints/latest names a checkpoint of this run or nothing: one naming another run's folder
// resumed from it and then deleted it there; an empty one beside a checkpoint started afresh and
// deleted the checkpoint.
TEST(TrainCql, ALatestNamingNoCheckpointOfTheRunIsRefused) {
  const TrainOfflineConfig c = ten_updates();
  const fs::path out =
      fs::temp_directory_path() / ("auvnav_cql_latest_" + std::to_string(::getpid()));
  fs::remove_all(out);
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  ASSERT_TRUE(fs::exists(out / "checkpoints" / "update-10" / "state.json"));
  const auto resume_with = [&](const std::string& latest) {
    std::ofstream(out / "checkpoints" / "latest") << latest;
    return test_support::error_of(
        [&] { train_offline(c, small_dataset(), out.string(), Start::kFromCheckpoint, "test"); });
  };
  for (const char* elsewhere : {"../../other/checkpoints/update-40\n", "/tmp\n"})
    EXPECT_NE(resume_with(elsewhere).find("expected the name of a checkpoint of this run"),
              std::string::npos)
        << resume_with(elsewhere);
  EXPECT_NE(resume_with("").find("missing or empty, but "), std::string::npos) << resume_with("");
  EXPECT_TRUE(fs::exists(out / "checkpoints" / "update-10" / "state.json"));
  EXPECT_EQ(resume_with("update-10\n"), "(no error)");
  // A checkpoint's tensor file cut short or missing is named (LibTorch's message named none).
  const fs::path adam = out / "checkpoints" / "update-10" / "critic_adam.pt";
  fs::resize_file(adam, 300);
  EXPECT_NE(resume_with("update-10\n").find("critic_adam.pt: cannot be read as an optimizer state"),
            std::string::npos)
      << resume_with("update-10\n");
  fs::remove(adam);
  EXPECT_NE(resume_with("update-10\n").find("critic_adam.pt: missing"), std::string::npos);
  fs::remove_all(out);
}

// A steps schedule is the same run as one stopped at the step and resumed with the new rates
// (how models/cql_heads was first made, in two commands), bit for bit.
TEST(TrainOffline, AStepsScheduleIsAResumeWithTheNewRates) {
  const fs::path root = fs::temp_directory_path() / ("auvnav_schedule_" + std::to_string(getpid()));
  TrainOfflineConfig scheduled = ten_updates();
  scheduled.total_updates = scheduled.eval_every = 20;
  scheduled.lr_schedule.kind = LearningRateSchedule::Kind::kSteps;
  scheduled.lr_schedule.at = {10};
  scheduled.lr_schedule.actor_lr = {3e-5};
  scheduled.lr_schedule.critic_lr = {2e-5};
  train_offline(scheduled, small_dataset(), (root / "scheduled").string(), Start::kAfresh, "test");
  TrainOfflineConfig first = ten_updates(), then = ten_updates();
  then.total_updates = 20;
  then.sac.actor_lr = 3e-5;
  then.sac.critic_lr = 2e-5;
  train_offline(first, small_dataset(), (root / "two").string(), Start::kAfresh, "test");
  train_offline(then, small_dataset(), (root / "two").string(), Start::kFromCheckpoint, "test");
  for (const char* file : {"actor.pt", "critics.pt", "critics_target.pt", "actor_adam.pt"})
    EXPECT_EQ(fixtures::text_of(root / "scheduled" / "checkpoints" / "update-20" / file),
              fixtures::text_of(root / "two" / "checkpoints" / "update-20" / file))
        << file;
  // And the rates did change: a run that keeps them ends elsewhere.
  TrainOfflineConfig constant = scheduled;
  constant.lr_schedule = {};
  train_offline(constant, small_dataset(), (root / "constant").string(), Start::kAfresh, "test");
  EXPECT_NE(fixtures::text_of(root / "scheduled" / "checkpoints" / "update-20" / "actor.pt"),
            fixtures::text_of(root / "constant" / "checkpoints" / "update-20" / "actor.pt"));
  fs::remove_all(root);
}

TEST(LearningRateSchedule, StepsAndCosineGiveTheRatesTheyName) {
  LearningRateSchedule steps;
  steps.kind = LearningRateSchedule::Kind::kSteps;
  steps.at = {10, 20};
  steps.actor_lr = {5, 6};
  steps.critic_lr = {7, 8};
  EXPECT_EQ(steps.rates(9, 30, 1, 2), std::make_pair(1.0, 2.0));
  EXPECT_EQ(steps.rates(10, 30, 1, 2), std::make_pair(5.0, 7.0));
  EXPECT_EQ(steps.rates(29, 30, 1, 2), std::make_pair(6.0, 8.0));
  LearningRateSchedule cosine;
  cosine.kind = LearningRateSchedule::Kind::kCosine;
  cosine.final_factor = 0.2;
  EXPECT_DOUBLE_EQ(cosine.rates(0, 100, 1, 2).first, 1.0);
  EXPECT_DOUBLE_EQ(cosine.rates(50, 100, 1, 2).second, 2 * 0.6);  // 0.2 + 0.8 * 0.5
  EXPECT_DOUBLE_EQ(cosine.rates(100, 100, 1, 2).first, 0.2);
}

// A checkpoint of a newer format is refused by name, and nothing of the run is lost.
TEST(TrainOffline, ACheckpointOfANewerFormatIsRefusedByName) {
  const fs::path out = fs::temp_directory_path() / ("auvnav_format_" + std::to_string(getpid()));
  const TrainOfflineConfig c = ten_updates();
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  const fs::path state = out / "checkpoints" / "update-10" / "state.json";
  nlohmann::json j = nlohmann::json::parse(fixtures::text_of(state));
  EXPECT_EQ(j.at("checkpoint_format"), 2);
  j["checkpoint_format"] = 3;
  std::ofstream(state) << j.dump();
  const std::string eval = fixtures::text_of(out / "eval.csv");
  const std::string why = message_of(
      [&] { train_offline(c, small_dataset(), out.string(), Start::kFromCheckpoint, "test"); });
  EXPECT_NE(why.find(state.string() + ": checkpoint_format 3, this auvnav reads formats 1 to 2"),
            std::string::npos)
      << why;
  EXPECT_EQ(fixtures::text_of(out / "eval.csv"), eval);
  fs::remove_all(out);
}

// A count of state.json outside its range (an edited or damaged checkpoint) is refused naming
// the key, not taken as the run's progress.
TEST(TrainOffline, ACheckpointCountOutOfRangeIsRefusedByKey) {
  const fs::path out = fs::temp_directory_path() / ("auvnav_counts_" + std::to_string(getpid()));
  const TrainOfflineConfig c = ten_updates();
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  const fs::path state = out / "checkpoints" / "update-10" / "state.json";
  const nlohmann::json good = nlohmann::json::parse(fixtures::text_of(state));
  const auto refusal = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json j = good;
    j[key] = value;
    std::ofstream(state) << j.dump();
    return message_of(
        [&] { train_offline(c, small_dataset(), out.string(), Start::kFromCheckpoint, "test"); });
  };
  const std::string updates = refusal("updates", -5);
  EXPECT_NE(updates.find("state.json: updates -5, expected a whole number 0 to 1e15"),
            std::string::npos)
      << updates;
  const std::string wall = refusal("wall_seconds", "soon");
  EXPECT_NE(wall.find("wall_seconds \"soon\", expected a finite number >= 0"), std::string::npos)
      << wall;
  fs::remove_all(out);
}

// SAC-N: more than the twins train, export and load back as one ensemble.
TEST(TrainCql, AnEnsembleOfMoreCriticsTrainsAndTravelsWithThePolicy) {
  TrainOfflineConfig c = ten_updates();
  c.sac.critics = 4;
  const fs::path out = fs::temp_directory_path() / ("auvnav_cql_n_" + std::to_string(::getpid()));
  fs::remove_all(out);
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  EnsembleMlp critics = load_critics((out / "policy").string());
  const torch::Tensor q =
      critics->forward(torch::zeros({1, kPaperObservationWidth + kActionWidth}));
  EXPECT_EQ(q.size(0), 4);
  EXPECT_TRUE(torch::isfinite(q).all().item<bool>());
  EXPECT_THROW(SacConfig::from_json({{"critics", 1}}), std::runtime_error);
  fs::remove_all(out);
}

TEST(TrainCql, AResumeWithOtherCriticsOrAnotherCollisionPriceIsRefusedNamingTheSetting) {
  const TrainOfflineConfig c = ten_updates();
  const fs::path out =
      fs::temp_directory_path() / ("auvnav_cql_resume_bad_" + std::to_string(::getpid()));
  fs::remove_all(out);
  train_offline(c, small_dataset(), out.string(), Start::kAfresh, "test");
  TrainOfflineConfig more = c;
  more.total_updates = 20;
  more.sac.critics = 4;
  auto resume = [&] {
    train_offline(more, small_dataset(), out.string(), Start::kFromCheckpoint, "test");
  };
  const std::string other_critics = message_of(resume);
  EXPECT_NE(other_critics.find("sac.critics"), std::string::npos) << other_critics;
  more.sac.critics = 2;
  more.dataset.collision_penalty = -5000.0;
  const std::string other_price = message_of(resume);
  EXPECT_NE(other_price.find("dataset.collision_penalty"), std::string::npos) << other_price;
  fs::remove_all(out);
}

TEST(TrainCql, RepricingADatasetWithoutRewardConstantsIsRefusedNamingTheFile) {
  Dataset d = read_dataset(small_dataset());
  d.metadata.erase("reward");
  const std::string path =
      (fs::temp_directory_path() / ("auvnav_cql_no_reward_" + std::to_string(::getpid()) + ".h5"))
          .string();
  write_dataset(path, d);
  TrainOfflineConfig c = load_train_offline_config("");
  c.dataset.collision_penalty = -10000.0;
  const fs::path out = fs::temp_directory_path() / "auvnav_cql_no_reward_out";
  const std::string why =
      message_of([&] { train_offline(c, path, out.string(), Start::kAfresh, "test"); });
  EXPECT_NE(why.find(path), std::string::npos) << why;
  EXPECT_NE(why.find("metadata 'reward'"), std::string::npos) << why;
  EXPECT_FALSE(fs::exists(out / "train.csv"));
  fs::remove(path);
  fs::remove_all(out);
}

TEST(TrainCql, RefusesADatasetWithMissingKeysBeforeTraining) {
  const std::string bad = (fs::temp_directory_path() / "auvnav_cql_not_h5.h5").string();
  std::ofstream(bad) << "x";
  const fs::path out = fs::temp_directory_path() / "auvnav_cql_bad_out";
  EXPECT_THROW(
      train_offline(load_train_offline_config(""), bad, out.string(), Start::kAfresh, "test"),
      std::runtime_error);
  EXPECT_FALSE(fs::exists(out / "train.csv"));
  fs::remove(bad);
}

// The configs that the models' READMEs name as their training commands must keep loading, or
// those commands stop reproducing the models; each opens with one line of purpose and the command
// that runs it, and there are a handful. On a CPU without bfloat16 matrix instructions a bfloat16
// config must be refused saying so, and load with --set sac.bfloat16=false. Sweep files
// (sweep_*) name one of these as their config; their per-variant settings are not loaded here.
TEST(TrainingExamples, EveryConfigLoadsAndSaysWhatItIsFor) {
  int configs = 0;
  for (const auto& entry : fs::directory_iterator(AUVNAV_EXAMPLES_DIR "/training")) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(name);
    ++configs;
    std::ifstream in(entry.path());
    std::string purpose, command;
    std::getline(in, purpose), std::getline(in, command);
    EXPECT_EQ(purpose.rfind("# ", 0), 0u) << purpose;
    EXPECT_NE(
        command.find("#   " + std::string(name.rfind("sweep_", 0) == 0 ? "mpirun" : "auvnav")),
        std::string::npos)
        << command;
    EXPECT_NE(command.find("examples/training/" + name), std::string::npos) << command;
    if (name.rfind("sweep_", 0) == 0) continue;
    const auto load = [&](const ConfigOverrides& overrides) {
      return message_of([&] {
        if (name.rfind("sac", 0) == 0)
          load_train_sac_config(entry.path().string(), overrides);
        else
          load_train_offline_config(entry.path().string(), "", overrides);
      });
    };
    const std::string said = load({});
    if (!cpu_has_bf16_matmul() && said.find("sac.bfloat16: this CPU has no") != std::string::npos)
      EXPECT_EQ(load({std::nullopt, {"sac.bfloat16=false"}}), "(nothing thrown)");
    else
      EXPECT_EQ(said, "(nothing thrown)");
  }
  EXPECT_GE(configs, 5);
  EXPECT_LE(configs, 8);
}

// An unknown key of a config built on a base is named with the file, never with a line 0 (the
// merged keys carry no line).
TEST(TrainingExamples, AnUnknownKeyOverABaseNamesTheFileAndNoLineZero) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav-unknown-key-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "on_base.yaml").string();
  std::ofstream(path) << "base: " AUVNAV_EXAMPLES_DIR "/training/cql_heads.yaml\nobservation: x\n";
  const std::string said = message_of([&] { load_train_offline_config(path, "", {}); });
  fs::remove_all(dir);
  EXPECT_NE(said.find(path + ": observation: unknown key"), std::string::npos) << said;
  EXPECT_EQ(said.find(":0:"), std::string::npos) << said;
}

// A count or weight out of its range is refused naming the key and the range, before anything
// trains (updates_per_step: 1e9 trained for ever before the first environment step).
TEST(TrainingExamples, OutOfRangeSettingsAreRefusedByKey) {
  const std::string sac = AUVNAV_EXAMPLES_DIR "/training/sac.yaml";
  const auto refusal = [&](const std::string& set) {
    return message_of([&] {
      load_train_sac_config(sac, {std::nullopt, {set, "sac.bfloat16=false"}});
    });
  };
  EXPECT_NE(refusal("updates_per_step=1e9").find("updates_per_step = 1e9: expected 0 to 1000"),
            std::string::npos)
      << refusal("updates_per_step=1e9");
  EXPECT_NE(refusal("parallel_envs=0").find("parallel_envs = 0: expected 1 to"), std::string::npos);
  EXPECT_NE(refusal("reward.k3=-1").find("k3 = -1: expected 0 to"), std::string::npos)
      << refusal("reward.k3=-1");
  EXPECT_NE(refusal("reward.scale=.nan").find("scale = .nan: expected"), std::string::npos)
      << refusal("reward.scale=.nan");
  EXPECT_NE(refusal("reward.collision_penalty=3000").find("collision_penalty = 3000"),
            std::string::npos);
  EXPECT_EQ(refusal("updates_per_step=0.5"), "(nothing thrown)");
  // A buffer smaller than a batch trained nothing and still wrote a policy.
  EXPECT_NE(refusal("replay_capacity=16").find("replay_capacity 16: expected at least sac.batch"),
            std::string::npos)
      << refusal("replay_capacity=16");
  // A section's setting is refused by its own key, at the --set that gave it.
  EXPECT_NE(
      refusal("sac.gamma=2").find("--set sac.gamma=2: sac.gamma = 2.0: expected 0 < gamma < 1"),
      std::string::npos)
      << refusal("sac.gamma=2");
  EXPECT_NE(refusal("sac.batch=2.5").find("sac.batch = 2.5: expected a whole number"),
            std::string::npos)
      << refusal("sac.batch=2.5");
}

// In a file, the same refusals name the file and the line; a key given twice is refused (yaml-cpp
// would keep the first silently).
TEST(TrainingExamples, FileSettingsAreRefusedAtTheirLineAndKeysGivenTwice) {
  const fs::path dir = fs::temp_directory_path() / ("auvnav_keys_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  const auto refusal = [&](const std::string& body) {
    const std::string file = (dir / "c.yaml").string();
    std::ofstream(file) << "suite: " << suite << "\n" << body;
    return message_of([&] { load_train_sac_config(file, {std::nullopt, {"sac.bfloat16=false"}}); });
  };
  const std::string file = (dir / "c.yaml").string();
  EXPECT_NE(refusal("seed: 3\nsac: {hidden: 64,\n      tau: 0}\n")
                .find(file + ":4: sac.tau = 0.0: expected 0 < tau <= 1"),
            std::string::npos)
      << refusal("seed: 3\nsac: {hidden: 64,\n      tau: 0}\n");
  EXPECT_NE(refusal("seed: 3\nseed: 4\n").find(file + ":3: seed: given twice (first at line 2"),
            std::string::npos)
      << refusal("seed: 3\nseed: 4\n");
  EXPECT_NE(refusal("sac: {hidden: 64, hidden: 32}\n").find("sac.hidden: given twice"),
            std::string::npos);
  // Aliases of aliases, 4^15 values: refused at once (every walk over it took for ever).
  std::string bomb = "a: &x0 [1]\n";
  for (int n = 0; n < 15; ++n)
    bomb += "b" + std::to_string(n) + ": &x" + std::to_string(n + 1) + " [*x" + std::to_string(n) +
            ", *x" + std::to_string(n) + ", *x" + std::to_string(n) + ", *x" + std::to_string(n) +
            "]\n";
  EXPECT_NE(refusal(bomb).find("more than 1000000 values (aliases expanding?)"), std::string::npos)
      << refusal(bomb);
  fs::remove_all(dir);
}

TEST(TorchScript, TheExportedPolicyComputesWhatTheActorComputes) {
  torch::manual_seed(3);
  Actor actor(kPaperObservationWidth, kActionWidth, 32, 3);
  const std::string path =
      (fs::temp_directory_path() / ("auvnav_ts_" + std::to_string(::getpid()) + ".pt")).string();
  export_torchscript(actor, kPaperLayout, 5, {{"purpose", "test"}}, path);
  torch::jit::Module m = torch::jit::load(path);
  EXPECT_EQ(m.attr("observation_layout").toStringRef(), "auvnav-paper");
  EXPECT_EQ(m.attr("action_repeat").toInt(), 5);
  torch::NoGradGuard guard;
  const torch::Tensor obs = torch::randn({7, kPaperObservationWidth});
  const torch::Tensor want = actor->greedy(obs);
  const torch::Tensor got = m.forward({obs}).toTensor();
  EXPECT_TRUE(torch::allclose(want, got, 1e-6, 1e-6));
  fs::remove(path);
}

}  // namespace
}  // namespace auvnav::learning
