// IQL on logged data: the weighted regression's backward pass, what the method learns from a
// dataset whose answer is known, and its configuration and checkpoints.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/agents/behaviour_cloning.hpp>
#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/iql.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/data/collect.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/training/offline.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

#include "nn/actor_pass.hpp"
#include "offline_fixtures.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

using fixtures::message_of;
using fixtures::small_dataset;
using fixtures::tiny;

IqlConfig iql(double temperature) {
  IqlConfig c;
  c.temperature = temperature;
  return c;
}

TEST(ActorPass, WeightedRegressionMatchesAutograd) {
  torch::manual_seed(21);
  Actor actor(kPaperObservationWidth, kActionWidth, 16, 2);
  const long n = 9;
  const torch::Tensor obs = torch::randn({n, kPaperObservationWidth});
  const torch::Tensor data = torch::rand({n, kActionWidth}) * 1.8 - 0.9;
  const torch::Tensor grad = torch::randn({n, 1});
  (actor->log_prob(obs, data) * grad).sum().backward();
  std::vector<torch::Tensor> reference;
  for (const auto& p : actor->parameters()) {
    reference.push_back(p.grad().clone());
    p.mutable_grad().zero_();
  }
  ActorTape tape;
  actor_forward(*actor, obs, torch::zeros({n, kActionWidth}), data, &tape);
  actor_backward_weighted(*actor, tape, grad);
  const auto params = actor->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_GT(reference[i].abs().max().item<double>(), 0.0) << i;
    EXPECT_TRUE(torch::allclose(params[i].grad(), reference[i], 1e-4, 1e-5)) << i;
  }
}

// One state, two logged actions in equal numbers ending the episode: +0.5 on the first
// actuator earning 1, -0.5 earning 0. Worked by hand: the value is the 0.7-expectile of
// {0, 1}, 0.7 (0.7 (1 - V) = 0.3 V); the advantages are 0.3 and -0.7; the actor's Gaussian
// fitted to the weights exp(3 A) has the pre-squash mean atanh(0.5) (e^0.9 - e^-2.1) /
// (e^0.9 + e^-2.1), so its greedy action is tanh of that, 0.460. At temperature 0 the weights
// are equal and the actor clones both: 0.
// Half of each, so that no batch leans either way.
Batch two_actions() {
  const long n = 64;
  Batch b;
  b.obs = torch::zeros({n, kPaperObservationWidth});
  b.obs.select(1, 0).fill_(1);
  b.next_obs = b.obs.clone();
  b.act = torch::zeros({n, kActionWidth});
  b.reward = torch::zeros({n, 1});
  for (long i = 0; i < n; ++i) {
    const bool good = i % 2 == 0;
    b.act[i][0] = good ? 0.5f : -0.5f;
    b.reward[i][0] = good ? 1.0f : 0.0f;
  }
  b.done = torch::ones({n, 1});
  return b;
}

double greedy_first_actuator(Algorithm& agent) {
  torch::Tensor obs = torch::zeros({1, kPaperObservationWidth});
  obs[0][0] = 1;
  return agent.model().greedy(obs)[0][0].item<double>();
}

TEST(Iql, ClonesTheLoggedActionThatPaysMoreByItsWorkedOutWeight) {
  const Batch b = two_actions();
  SacConfig c = tiny();
  c.tau = 0.05;
  Iql sharp(c, iql(3), 3), even(c, iql(0), 3);
  sim::Rng rng(4);
  UpdateStats last;
  for (int i = 0; i < 3000; ++i) {
    last = sharp.update(b, rng);
    even.update(b, rng);
  }
  EXPECT_NEAR(last.q_mean, 0.5, 0.05);  // Q(s, a_data): 1 and 0
  torch::Tensor obs = torch::zeros({1, kPaperObservationWidth});
  obs[0][0] = 1;
  EXPECT_NEAR(sharp.value()->forward(obs).item<double>(), 0.7, 0.03);
  EXPECT_NEAR(greedy_first_actuator(sharp), 0.460, 0.03);
  EXPECT_NEAR(greedy_first_actuator(even), 0.0, 0.03);
}

IqlConfig max_q(double bc_weight) {
  IqlConfig c = iql(3);
  c.extraction = IqlConfig::Extraction::kMaxQ;
  c.bc_weight = bc_weight;
  return c;
}

// The same two actions with the actor drawn by max Q. The critics rise from -0.5 (Q 0) to
// +0.5 (Q 1): without a cloning term the actor climbs them at least to the paying action, past
// where weighted cloning stops (0.46); a heavy cloning term holds it on the data's mean, 0. The
// critics and the value never see the actor: they end bit for bit as weighted cloning's.
TEST(Iql, MaxQExtractionClimbsTheCriticsAndLeavesThemAsWeightedCloningDoes) {
  const Batch b = two_actions();
  SacConfig c = tiny();
  c.tau = 0.05;
  c.initial_alpha = 0.01;  // the entropy's weight small beside Q's range of 1
  Iql cloning(c, iql(3), 3), climbing(c, max_q(0), 3), held(c, max_q(100), 3);
  sim::Rng rng(4);
  for (int i = 0; i < 3000; ++i) {
    cloning.update(b, rng);
    climbing.update(b, rng);
    held.update(b, rng);
  }
  EXPECT_GT(greedy_first_actuator(climbing), 0.49);
  EXPECT_NEAR(greedy_first_actuator(held), 0.0, 0.05);
  EXPECT_NEAR(greedy_first_actuator(cloning), 0.460, 0.03);
  EXPECT_TRUE(fixtures::same_parameters(*cloning.model().critics(), *climbing.model().critics()));
  EXPECT_TRUE(fixtures::same_parameters(*cloning.value(), *held.value()));
}

// The same two actions with only the paying one's rows open to cloning (Batch::clone, as
// `clone_sources` marks a source's rows): cloning alone (temperature 0) and a heavy max-Q
// cloning term both follow +0.5 where, with every row, they settle on the data's mean, 0.
TEST(Iql, CloningOnlyTheMarkedRowsFollowsThoseRowsActions) {
  Batch marked = two_actions();
  marked.clone = (marked.act.narrow(1, 0, 1) > 0).to(torch::kFloat);
  SacConfig c = tiny();
  c.tau = 0.05;
  c.initial_alpha = 0.01;
  Iql even(c, iql(0), 3), held(c, max_q(100), 3);
  sim::Rng rng(4);
  for (int i = 0; i < 3000; ++i) {
    even.update(marked, rng);
    held.update(marked, rng);
  }
  EXPECT_NEAR(greedy_first_actuator(even), 0.5, 0.03);
  EXPECT_NEAR(greedy_first_actuator(held), 0.5, 0.05);
}

// Behaviour cloning is IQL's actor with every advantage weight 1 (temperature 0) and no critic:
// the same seed gives the same actor, bit for bit, whatever IQL's critics learn.
TEST(BehaviourCloning, ClonesAsIqlDoesAtTemperatureZero) {
  const Batch b = two_actions();
  Iql even(tiny(), iql(0), 3);
  BehaviourCloning bc(tiny(), 3);
  sim::Rng r1(4), r2(4);
  for (int i = 0; i < 50; ++i) {
    even.update(b, r1);
    bc.update(b, r2);
  }
  EXPECT_TRUE(fixtures::same_parameters(*even.model().actors()[0], *bc.model().actors()[0]));
  EXPECT_NEAR(greedy_first_actuator(bc), 0.0, 0.2);
}

TEST(Iql, TheOfflineAlgorithmsAreMadeByNameAndOnlyCqlTakesHeads) {
  for (const std::string& name : offline_algorithm_names())
    EXPECT_EQ(make_offline_algorithm(name, tiny(), {}, 1, 1)->name(), name);
  EXPECT_THROW(make_offline_algorithm("iql", tiny(), {}, 1, 2), std::invalid_argument);
  EXPECT_THROW(make_offline_algorithm("awac", tiny(), {}, 1, 1), std::invalid_argument);
  EXPECT_EQ(make_offline_algorithm("cql", tiny(), {}, 1, 2)->model().heads(), 2);
}

fs::path config_file(const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("auvnav_iql_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(std::hash<std::string>{}(text)) + ".yaml");
  std::ofstream(p) << text;
  return p;
}

TEST(IqlConfig, BadSettingsAreRefusedNamingTheKey) {
  const IqlConfig d = IqlConfig::from_json(nlohmann::json::object());
  EXPECT_EQ(IqlConfig::from_json(d.to_json()).to_json(), d.to_json());
  const IqlConfig q = IqlConfig::from_json({{"extraction", "max_q"}, {"bc_weight", 0.3}});
  EXPECT_EQ(q.extraction, IqlConfig::Extraction::kMaxQ);
  EXPECT_EQ(q.bc_weight, 0.3);
  EXPECT_EQ(IqlConfig::from_json(q.to_json()).to_json(), q.to_json());
  for (const auto& [j, want] : std::vector<std::pair<nlohmann::json, std::string>>{
           {{{"expectile", 1.0}}, "0 < expectile < 1"},
           {{{"temperature", -1}}, "temperature >= 0"},
           {{{"max_weigth", 10}}, "iql.max_weigth: unknown key"},
           {{{"expectile", "high"}}, "iql.expectile: expected a number"},
           {{{"extraction", "awr"}}, "iql.extraction: expected weighted_cloning or max_q"},
           {{{"bc_weight", 0.5}}, "iql.bc_weight: only used with extraction: max_q"},
           {{{"extraction", "max_q"}, {"bc_weight", -1}}, "iql.bc_weight = -1: expected"},
           {{{"conservative_weight", 1}}, "iql.conservative_weight: unknown key"}}) {
    const std::string why = message_of([&] { IqlConfig::from_json(j); });
    EXPECT_NE(why.find(want), std::string::npos) << why;
  }
  // The algorithm is named (in the config or on the command line); only its section is read.
  const fs::path words = config_file("algorithm: iql\niql: {extraction: max_q, bc_weight: 0.2}\n");
  const TrainOfflineConfig w = load_train_offline_config(words.string());
  EXPECT_EQ(w.algorithm, "iql");
  EXPECT_EQ(w.settings.iql.extraction, IqlConfig::Extraction::kMaxQ);
  EXPECT_EQ(w.settings.iql.bc_weight, 0.2);
  const fs::path ok = config_file("dataset: {reward_scale: 20}\niql: {temperature: 10}\n");
  const TrainOfflineConfig c = load_train_offline_config(ok.string(), "iql");
  EXPECT_EQ(c.algorithm, "iql");
  EXPECT_EQ(c.dataset.reward_scale, 20.0);
  EXPECT_EQ(c.settings.iql.temperature, 10.0);
  const fs::path bad = config_file("cql: {weight: 5}\niql: {temperature: 10}\n");
  const std::string why = message_of([&] { load_train_offline_config(bad.string(), "iql"); });
  EXPECT_NE(why.find(bad.string()), std::string::npos) << why;
  EXPECT_NE(why.find("cql: a section of cql, which this run (iql) does not train"),
            std::string::npos)
      << why;
  const std::string other = message_of([&] { load_train_offline_config(words.string(), "cql"); });
  EXPECT_NE(other.find("algorithm: iql, but the command trains cql"), std::string::npos) << other;
  fs::remove(words);
  fs::remove(ok);
  fs::remove(bad);
  const fs::path named = config_file("clone_sources: [sac, \"sac:explore=true\"]\n");
  EXPECT_EQ(load_train_offline_config(named.string()).clone_sources,
            (std::vector<std::string>{"sac", "sac:explore=true"}));
  fs::remove(named);
  for (const auto& [text, want] : std::vector<std::pair<std::string, std::string>>{
           {"clone_sources: sac\n", ":1: clone_sources: expected a list"},
           {"clone_sources: []\n", ":1: clone_sources: expected a list"},
           {"clone_sources: [[sac]]\n", ":1: clone_sources: expected source names"}}) {
    const fs::path f = config_file(text);
    const std::string said = message_of([&] { load_train_offline_config(f.string()); });
    EXPECT_NE(said.find(f.string() + want), std::string::npos) << said;
    fs::remove(f);
  }
}

// The value and its optimizer are in the checkpoint: a resumed run ends where a straight one does.
TEST(TrainIql, ResumingGivesTheSameResultAsAnUninterruptedRun) {
  TrainOfflineConfig c = load_train_offline_config("");
  c.algorithm = "iql";
  c.settings.iql = iql(3);
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 1;
  c.sac = tiny();
  c.sac.policy_average = 0.1;
  c.total_updates = c.eval_every = 40;
  c.checkpoint_every = 20;
  const fs::path root =
      fs::temp_directory_path() / ("auvnav_iql_resume_" + std::to_string(::getpid()));
  fixtures::train_straight_and_resumed(c, root);
  for (const char* file : {"value.pt", "critics.pt"})
    EXPECT_TRUE(fs::exists(root / "resumed" / "checkpoints" / "update-40" / file)) << file;
  Actor a = load_actor((root / "straight" / "policy").string());
  Actor b = load_actor((root / "resumed" / "policy").string());
  EXPECT_TRUE(fixtures::same_parameters(*a, *b));
  std::ifstream meta(root / "straight" / "policy" / "actor.json");
  const nlohmann::json j = nlohmann::json::parse(meta);
  EXPECT_EQ(j.at("provenance").at("algorithm"), "iql");
  EXPECT_EQ(j.at("provenance").at("iql").at("temperature"), 3.0);
  // A CQL checkpoint has no value to continue from: refused, naming what is missing.
  TrainOfflineConfig cql = c;
  cql.algorithm = "cql";
  cql.settings.cql.sampled_actions = 2;
  cql.total_updates = cql.eval_every = cql.checkpoint_every = 10;
  train_offline(cql, small_dataset(), (root / "cql").string(), Start::kAfresh, "test");
  // A source the dataset does not hold is refused before training, listing the ones it does.
  TrainOfflineConfig unknown = c;
  unknown.clone_sources = {"sac"};
  const std::string no_sac = message_of([&] {
    train_offline(unknown, small_dataset(), (root / "unknown").string(), Start::kAfresh, "test");
  });
  EXPECT_NE(no_sac.find("clone_sources: 'sac' is not a source of " + small_dataset() +
                        " (its sources: pid_apf)"),
            std::string::npos)
      << no_sac;
  EXPECT_FALSE(fs::exists(root / "unknown" / "train.csv"));
  const std::string why = message_of([&] {
    train_offline(c, small_dataset(), (root / "cql").string(), Start::kFromCheckpoint, "test");
  });
  EXPECT_NE(why.find("algorithm \"iql\", but the checkpoint was trained with \"cql\""),
            std::string::npos)
      << why;
  fs::remove_all(root);
}

// `select` with the shipped models/iql critics on one of the paper's multi-target missions.
struct Flights {
  controllers::Registry registry;
  missions::Mission mission =
      missions::load_mission(AUVNAV_EXAMPLES_DIR "/missions/fig13_multi_target_a.yaml");
  std::shared_ptr<const sim::Remus100> vehicle = std::make_shared<const sim::Remus100>();
  Flights() {
    controllers::register_builtin_controllers(registry);
    register_learning_controllers(registry);
  }
  std::vector<sim::Vec3> track(const std::string& spec) {
    auto c = registry.create_from_spec(spec);
    const missions::EpisodeResult r =
        missions::run_episode(mission, *c, vehicle, maps::WorldMap(mission.world));
    std::vector<sim::Vec3> out;
    for (const auto& s : r.trajectory)
      out.push_back(s.state.position);
    return out;
  }
};

// With a margin no value can pass, the first decision's member flies the whole mission: the
// track is exactly that member's own, though every member sees every step and every change of
// target (pid_apf plans anew at each).
TEST(Select, AMemberThatIsNeverOvertakenFliesExactlyAsItDoesAlone) {
  Flights f;
  const auto stuck =
      f.track("select:model=" AUVNAV_MODELS_DIR "/iql:among=pid_apf+los_pid:margin=1e9");
  const auto pid = f.track("pid_apf"), los = f.track("los_pid");
  EXPECT_TRUE(pid != los);
  EXPECT_TRUE(stuck == pid || stuck == los);
  // Switching at will flies neither.
  const auto free =
      f.track("select:model=" AUVNAV_MODELS_DIR "/iql:among=pid_apf+los_pid:margin=0");
  EXPECT_TRUE(free != pid);
  EXPECT_TRUE(free != los);
}

// A member written as a path is that policy folder's actor, flown as `policy:model=PATH` flies.
TEST(Select, AMemberGivenAsAFolderFliesThatFoldersActor) {
  Flights f;
  const auto stuck = f.track("select:model=" AUVNAV_MODELS_DIR "/iql:among=" AUVNAV_MODELS_DIR
                             "/cql+los_pid:margin=1e9");
  const auto cql = f.track("policy:model=" AUVNAV_MODELS_DIR "/cql"), los = f.track("los_pid");
  EXPECT_TRUE(cql != los);
  EXPECT_TRUE(stuck == cql || stuck == los);
  EXPECT_TRUE(cql != f.track("iql"));  // not the folder of `model`
}

// A folder may name its own members (select.json), sub-folders of its own among them.
TEST(Select, AFolderCanNameItsOwnMembers) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("auvnav_select_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "cql_copy");
  for (const char* f : {"actor.json", "actor.pt", "critics.pt"}) {
    fs::copy_file(fs::path(AUVNAV_MODELS_DIR) / "iql" / f, dir / f);
    fs::copy_file(fs::path(AUVNAV_MODELS_DIR) / "cql" / f, dir / "cql_copy" / f);
  }
  std::ofstream(dir / "select.json") << R"({"among": "cql_copy+los_pid"})";
  Flights f;
  const std::string model = "select:model=" + dir.string();
  EXPECT_TRUE(f.track(model + ":margin=1e9") ==
              f.track(model + ":among=" + (dir / "cql_copy").string() + "+los_pid:margin=1e9"));
  EXPECT_TRUE(f.track(model) == f.track(model + ":among=cql_copy+los_pid"));
  EXPECT_TRUE(f.track(model) != f.track(model + ":among=actor+pid_apf+sac"));
  // Its margin flies unless the spec gives one; an explicit `among` replaces it too.
  std::ofstream(dir / "select.json") << R"({"among": "cql_copy+los_pid", "margin": 1e9})";
  EXPECT_TRUE(f.track(model) == f.track(model + ":margin=1e9"));
  EXPECT_TRUE(f.track(model) != f.track(model + ":margin=1"));
  EXPECT_TRUE(f.track(model + ":among=cql_copy+los_pid") == f.track(model + ":margin=1"));
  std::ofstream(dir / "select.json") << R"({"among": "cql_copy+los_pid", "margin": -1})";
  const std::string negative = message_of([&] { f.registry.create_from_spec(model); });
  EXPECT_NE(negative.find((dir / "select.json").string() + ": margin -1"), std::string::npos)
      << negative;
  std::ofstream(dir / "select.json") << R"({"members": "cql_copy+los_pid"})";
  const std::string why = message_of([&] { f.registry.create_from_spec(model); });
  EXPECT_NE(why.find((dir / "select.json").string()), std::string::npos) << why;
  EXPECT_NE(why.find("expected {\"among\""), std::string::npos) << why;
  // Paths in select.json are relative to the folder, not to the working directory.
  fs::create_directories(dir / "inner");
  for (const char* f : {"actor.json", "actor.pt", "critics.pt"})
    fs::copy_file(fs::path(AUVNAV_MODELS_DIR) / "iql" / f, dir / "inner" / f);
  std::ofstream(dir / "inner" / "select.json") << R"({"among": "../cql_copy+los_pid"})";
  EXPECT_TRUE(f.track("select:model=" + (dir / "inner").string() + ":margin=1e9") ==
              f.track(model + ":among=" + (dir / "cql_copy").string() + "+los_pid:margin=1e9"));
  // An explicit `among` replaces the folder's list without reading it.
  EXPECT_TRUE(f.track(model + ":among=cql_copy+los_pid") ==
              f.track(model + ":among=" + (dir / "cql_copy").string() + "+los_pid"));
  fs::remove_all(dir);
}

// `critics` averages the values of several folders' critics: a folder named twice values as it
// does alone (the mean of equal floats is exact), two different folders as neither does.
TEST(Select, CriticsOfSeveralFoldersAreAveraged) {
  Flights f;
  const std::string iql = AUVNAV_MODELS_DIR "/iql", cql = AUVNAV_MODELS_DIR "/cql";
  const std::string m = "select:model=" + iql + ":among=pid_apf+sac:margin=0";
  const auto alone = f.track(m);
  EXPECT_TRUE(f.track(m + ":critics=" + iql + "+" + iql) == alone);
  const auto both = f.track(m + ":critics=" + iql + "+" + cql);
  EXPECT_TRUE(both != alone);
  EXPECT_TRUE(both != f.track(m + ":critics=" + cql));
  // Critics that decide at another rate than the first folder's are refused, naming both.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("auvnav_critics_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  fs::copy_file(fs::path(iql) / "critics.pt", dir / "critics.pt");
  std::ifstream in(fs::path(iql) / "actor.json");
  nlohmann::json meta = nlohmann::json::parse(in);
  meta["action_repeat"] = 2;
  std::ofstream(dir / "actor.json") << meta.dump();
  const std::string why =
      message_of([&] { f.registry.create_from_spec(m + ":critics=" + iql + "+" + dir.string()); });
  EXPECT_NE(why.find(dir.string() + " decide every 2 steps, those of " + iql + " every 5"),
            std::string::npos)
      << why;
  fs::remove_all(dir);
}

TEST(Select, BadMembersAreRefusedNamingTheParameter) {
  Flights f;
  const std::string m = "select:model=" AUVNAV_MODELS_DIR "/iql:among=";
  for (const auto& [spec, want] : std::vector<std::pair<std::string, std::string>>{
           {m + "sac", "two or more controller names"},
           {m + "sac++pid_apf", "two or more controller names"},
           {m + "sac+pid_apf+", "two or more controller names"},
           {m + "sac+select", "'select' cannot choose among itself"},
           {m + "sac+warp_drive", "warp_drive"},
           {m + "sac+no/such/folder", "no/such/folder\": no policy folder (actor.json) found"},
           {m + "sac+pid_apf:critics=no/such/folder",
            "parameter 'critics': \"no/such/folder\" is no policy folder with critics.pt"},
           {m + "sac+pid_apf:critics=" AUVNAV_MODELS_DIR "/iql+",
            "parameter 'critics': \"\" is no policy folder"}}) {
    const std::string why = message_of([&] { f.registry.create_from_spec(spec); });
    EXPECT_NE(why.find(want), std::string::npos) << spec << ": " << why;
  }
}

}  // namespace
}  // namespace auvnav::learning
