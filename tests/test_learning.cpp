// The MDP (observation layout, reward terms, actions through the shared episode loop), SAC
// updates and files, and resume giving the same result as an uninterrupted run.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <unistd.h>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/agents/actor_critic.hpp>
#include <auvnav/learning/agents/sac.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/missions/scenario.hpp>

#include "error_of.hpp"
#include "nn/actor_pass.hpp"
#include "nn/flat_adam.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;
using sim::kPi;
using sim::Vec3;

struct Scene {
  sim::VehicleState s;
  controllers::Target target;
  std::vector<maps::NearbyObstacle> nearest;
  controllers::Perception p;
  Scene() {
    s.position = Vec3::Zero();
    s.yaw = kPi / 2;  // heading east
    s.velocity[0] = 1.5;
    s.actuators = {4.5, 0.0, sim::deg_to_rad(15)};
    target.position = Vec3(0, 30, 0);  // straight ahead, 30 m
    maps::NearbyObstacle o;
    o.center = Vec3(-5, 0, 0);  // due north = 90 degrees to port of an east heading
    o.radius = 2;
    o.distance = 3;
    o.bearing = 0.0;
    o.velocity = Vec3(0, 1.2, 0);  // moving east, along our heading
    nearest = {o};
    p.vehicle = &s;
    p.target = &target;
    p.nearest = &nearest;
  }
};

TEST(Observation, EncodesThePaperStateRelativeToTheVehicle) {
  Scene sc;
  const Observation o = encode_observation(sc.p);
  EXPECT_EQ(static_cast<int>(o.size()), kPaperLayout.width);
  EXPECT_FLOAT_EQ(o[0], 0.75f);                 // u / 2
  EXPECT_NEAR(o[7], std::sin(-kPi / 2), 1e-6);  // obstacle bearing: 90 degrees to port
  EXPECT_NEAR(o[8], 0.0, 1e-6);
  EXPECT_FLOAT_EQ(o[10], 3.0f / 20.0f);  // distance
  EXPECT_FLOAT_EQ(o[11], 0.5f);          // radius / 4
  EXPECT_NEAR(o[12], 1.0, 1e-6);         // its velocity is along our heading
  EXPECT_NEAR(o[13], 0.0, 1e-6);
  // The second obstacle is absent: far and small.
  EXPECT_FLOAT_EQ(o[15], 0.f);
  EXPECT_FLOAT_EQ(o[16], 1.f);
  EXPECT_FLOAT_EQ(o[18], 1.f);
  // Target straight ahead at 30 m.
  EXPECT_NEAR(o[23], 0.0, 1e-6);
  EXPECT_NEAR(o[24], 1.0, 1e-6);
  EXPECT_NEAR(o[26], 0.5, 1e-6);
  EXPECT_NEAR(o[27], 0.0, 1e-6);  // thrust 4.5 N is the middle
  EXPECT_NEAR(o[29], 0.5, 1e-6);  // rudder 15 of 30 degrees
}

TEST(Observation, AnotherLayoutIsRefusedByName) {
  EXPECT_NO_THROW(require_layout("auvnav-paper", 1, 30, "x"));
  try {
    require_layout("auvnav-paper", 2, 31, "model/actor.json");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "model/actor.json: observation layout auvnav-paper v2 (31 numbers)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Reward, TermsFollowEquations30To38) {
  Scene sc;
  RewardSettings rs;
  RewardFunction reward(rs);
  const RewardTerms t = reward(sc.p, false, false);
  EXPECT_NEAR(t.goal, -0.005 * 30.0, 1e-12);
  EXPECT_NEAR(t.los, 0.0, 1e-12);  // heading and pitch on the line of sight
  const double x = 1.0 / 3.1 - 1.0 / 8.0;
  EXPECT_NEAR(t.obstacle, -0.5 * 2 * x * x - 2 * x * 30.0 / 3.0, 1e-12);
  EXPECT_EQ(t.pitch_rate, 0.0);
  EXPECT_EQ(t.thrust, 0.0);  // no history yet
  EXPECT_NEAR(t.total, 0.01 * (t.goal + t.obstacle), 1e-12);
  // Reached: the bonus replaces the distance term.
  EXPECT_NEAR(reward(sc.p, true, false).goal, 1000.0, 1e-12);
  // A large heading error with no yaw rate is pushed to turn (eq. 36).
  sc.target.position = Vec3(0, -30, 0);  // behind
  EXPECT_NEAR(reward(sc.p, false, false).yaw_rate, -0.05 / 0.1, 1e-9);
  // Collision adds its penalty.
  EXPECT_NEAR(reward(sc.p, false, true).collision, -3000.0, 1e-12);
}

TEST(Reward, SmoothnessMeasuresTheCommandAgainstItsMovingAverage) {
  Scene sc;
  RewardFunction reward;
  reward(sc.p, false, false);
  sc.s.actuators.rudder = sim::deg_to_rad(17);  // 2 degrees off the previous command
  EXPECT_NEAR(reward(sc.p, false, false).rudder, -0.01 * 2.0, 1e-9);
}

TEST(Actions, AreThePapersIncrementsAndRoundTrip) {
  const sim::ActuatorCommand held{4.0, 0.1, -0.1};
  const sim::ActuatorCommand next = apply_action(held, {1.0f, -0.5f, 2.0f});
  EXPECT_DOUBLE_EQ(next.thrust, 5.0);
  EXPECT_NEAR(next.stern_plane, 0.1 - sim::deg_to_rad(0.5), 1e-12);
  EXPECT_NEAR(next.rudder, -0.1 + sim::deg_to_rad(1.0), 1e-12);  // clipped to one step
  const Action back = action_between(held, next);
  EXPECT_NEAR(back[0], 1.0f, 1e-6);
  EXPECT_NEAR(back[1], -0.5f, 1e-6);
  EXPECT_NEAR(back[2], 1.0f, 1e-6);
}

missions::Mission small_mission() {
  missions::Mission m;
  m.world.bounds = {Vec3(-40, -40, -40), Vec3(40, 40, 40)};
  m.world.shapes.push_back(maps::Sphere{Vec3(10, 3, 0), 2.0});
  m.start.speed = 1.4;
  missions::MissionTarget t;
  t.target.position = Vec3(25, 0, 5);
  m.targets = {t};
  m.limits.max_steps = 300;
  m.ocean.disturbance_sigma << 1, 1, 1, 0.1, 0.1;
  m.seed = 4;
  return m;
}

TEST(Environment, StepsTheSameEpisodeLoopAsEveryController) {
  const missions::Mission m = small_mission();
  auto vehicle = std::make_shared<const sim::Remus100>();
  Environment env(vehicle);
  env.reset(m);
  const maps::WorldMap world(m.world);
  missions::Episode direct(m, vehicle, world, 2);
  for (int k = 0; k < 200 && !direct.done(); ++k) {
    const Action a{0.3f, -0.2f, static_cast<float>(std::sin(0.05 * k))};
    const EnvStep st = env.step(a);
    direct.perceive(missions::Episode::MapView::kNearestOnly);
    direct.step(apply_action(direct.vehicle().actuators, a));
    ASSERT_EQ(env.episode().vehicle().position, direct.vehicle().position) << k;
    ASSERT_EQ(st.terminated || st.truncated, direct.done());
  }
}

// At the rudder's stop (30 degrees, sim::ActuatorLimits::fin_max) a further increment applies
// nothing, one back applies in full: what a dataset records, and what a switch values.
TEST(Environment, AppliedActionsStopAtTheActuatorLimits) {
  Environment env(std::make_shared<const sim::Remus100>());
  env.reset(small_mission());
  for (int k = 0; k < 35; ++k)
    ASSERT_FALSE(env.step({0.f, 0.f, 1.f}).terminated) << k;
  EXPECT_NEAR(env.episode().vehicle().actuators.rudder, sim::deg_to_rad(30), 1e-9);
  const Action further = env.applied_action({0.f, 0.5f, 1.f});
  EXPECT_FLOAT_EQ(further[2], 0.f);
  EXPECT_NEAR(further[1], 0.5f, 1e-6);  // the stern plane, near zero, is free to move
  EXPECT_NEAR(env.applied_action({0.f, 0.f, -0.75f})[2], -0.75f, 1e-6);
}

SacConfig tiny() {
  SacConfig c;
  c.hidden = 16;
  c.layers = 2;
  c.batch = 32;
  return c;
}

// Uniform observations, a random thrust increment as action and reward, an episode end every 50.
void add_random_transitions(ReplayBuffer& replay, int count, sim::Rng& rng) {
  Observation o(kPaperObservationWidth), n(kPaperObservationWidth);
  for (int i = 0; i < count; ++i) {
    for (float& x : o)
      x = static_cast<float>(rng.uniform(-1, 1));
    for (float& x : n)
      x = static_cast<float>(rng.uniform(-1, 1));
    const Action a{static_cast<float>(rng.uniform(-1, 1)), 0.f, 0.f};
    replay.add(o.data(), a.data(), a[0], n.data(), i % 50 == 0);
  }
}

// Drawing from nothing is an error that says so (it divided by zero).
TEST(Replay, AnEmptyBufferOrRowListIsRefused) {
  ReplayBuffer replay(10);
  sim::Rng rng(1);
  EXPECT_THROW(replay.sample(4, rng), std::logic_error);
  EXPECT_THROW(replay.sample_among({}, 4, rng), std::invalid_argument);
  add_random_transitions(replay, 3, rng);
  EXPECT_EQ(replay.sample(4, rng).obs.size(0), 4);
  EXPECT_EQ(replay.sample_among({0, 2}, 4, rng).obs.size(0), 4);
}

// A dataset's reward constants read back as they were written (offline training's evaluation
// prices its returns with them, as the data was priced; it used the defaults).
TEST(Reward, SettingsReadBackFromTheirJson) {
  RewardSettings w;
  w.scale = 0.5, w.k3 = 7, w.tau1 = 9, w.collision_penalty = -10, w.k_progress = 0;
  const RewardSettings back = reward_settings_from_json(to_json(w));
  EXPECT_EQ(to_json(back), to_json(w));
  EXPECT_EQ(back.tau1, 9);
  EXPECT_EQ(to_json(reward_settings_from_json(nlohmann::json())), to_json(RewardSettings{}));
  EXPECT_EQ(reward_settings_from_json({{"k3", 2.5}}).k3, 2.5);
}

// A replay file cut short or holding a NaN is refused, and the buffer loading it keeps what it
// held (it took the new size before reading: a half-read buffer; a NaN trained a NaN policy).
TEST(Replay, ADamagedFileIsRefusedAndTheBufferKeepsWhatItHeld) {
  sim::Rng rng(4);
  ReplayBuffer saved(64), loading(64);
  add_random_transitions(saved, 20, rng);
  add_random_transitions(loading, 5, rng);
  const std::string file =
      (fs::temp_directory_path() / ("auvnav_replay_" + std::to_string(::getpid()) + ".bin"))
          .string();
  saved.save(file);
  const auto size = fs::file_size(file);
  std::string bytes;
  {
    std::ifstream in(file, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(file, std::ios::binary) << bytes.substr(0, size - 100);
  EXPECT_NE(test_support::error_of([&] { loading.load(file); }).find("cut short"),
            std::string::npos);
  EXPECT_EQ(loading.size(), 5u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::string poisoned = bytes;
  // Past the header (magic 8, layout name 32, version and width 4 each, capacity, size and
  // position 8 each): a row-0 value.
  std::memcpy(poisoned.data() + 72 + 7 * sizeof(float), &nan, sizeof(float));
  std::ofstream(file, std::ios::binary) << poisoned;
  EXPECT_NE(test_support::error_of([&] {
              loading.load(file);
            }).find("row 0 of observations is not finite"),
            std::string::npos)
      << test_support::error_of([&] { loading.load(file); });
  EXPECT_EQ(loading.size(), 5u);
  std::ofstream(file, std::ios::binary) << bytes;
  loading.load(file);
  EXPECT_EQ(loading.size(), 20u);
  fs::remove(file);
}

TEST(Sac, UpdatesChangeTheNetworksAndFilesRoundTrip) {
  Sac agent(tiny(), 1);
  ReplayBuffer replay(1000);
  sim::Rng rng(2);
  add_random_transitions(replay, 200, rng);
  const torch::Tensor probe = torch::ones({1, kPaperObservationWidth});
  const torch::Tensor before = agent.model().greedy(probe).clone();
  UpdateStats st;
  for (int i = 0; i < 20; ++i)
    st = agent.update(replay.sample(32, rng), rng);
  EXPECT_TRUE(std::isfinite(st.critic_loss) && std::isfinite(st.actor_loss));
  EXPECT_FALSE(torch::equal(before, agent.model().greedy(probe)));
  const fs::path dir = fs::temp_directory_path() / "auvnav_test_sac";
  fs::remove_all(dir);
  save_actor(agent.model().actors()[0], tiny(), {{"test", true}}, dir.string());
  Actor loaded = load_actor(dir.string());
  EXPECT_TRUE(torch::equal(agent.model().greedy(probe), loaded->greedy(probe)));
  agent.save((dir / "agent").string());
  Sac other(tiny(), 99);
  other.load((dir / "agent").string());
  EXPECT_TRUE(torch::equal(agent.model().greedy(probe), other.model().greedy(probe)));
  // The loaded agent's optimizers still move its networks: both continue alike.
  sim::Rng ra(6), rb(6);
  const Batch batch = replay.sample(32, rng);
  agent.update(batch, ra);
  other.update(batch, rb);
  EXPECT_FALSE(torch::equal(loaded->greedy(probe), other.model().greedy(probe)));
  EXPECT_TRUE(torch::equal(agent.model().greedy(probe), other.model().greedy(probe)));
  replay.save((dir / "replay.bin").string());
  ReplayBuffer again(1000);
  again.load((dir / "replay.bin").string());
  sim::Rng r1(5), r2(5);
  EXPECT_TRUE(torch::equal(replay.sample(8, r1).obs, again.sample(8, r2).obs));
}

// Policy folders carry their format: one written before formats were numbered (format 1, no
// critics count or action repeat) is read with that format's defaults; a newer one is refused.
TEST(PolicyFolder, AnOlderFormatIsConvertedAndANewerOneRefusedByName) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav_policy_format_" + std::to_string(::getpid()));
  Actor actor(kPaperObservationWidth, kActionWidth, 16, 2);
  SacConfig c = tiny();
  c.action_repeat = 3;
  save_actor(actor, c, {{"test", true}}, dir.string());
  const fs::path meta_file = dir / "actor.json";
  nlohmann::json meta = nlohmann::json::parse(std::ifstream(meta_file));
  EXPECT_EQ(meta.at("policy_format"), kPolicyFormat);
  EXPECT_EQ(load_action_repeat(dir.string()), 3);
  for (const char* key : {"policy_format", "critics", "action_repeat"})
    meta.erase(key);
  std::ofstream(meta_file) << meta.dump();
  EXPECT_EQ(load_action_repeat(dir.string()), 1);
  EXPECT_EQ(load_policy_meta(dir.string()).at("critics"), 2);
  load_actor(dir.string());
  meta["policy_format"] = kPolicyFormat + 1;
  std::ofstream(meta_file) << meta.dump();
  try {
    load_actor(dir.string());
    FAIL() << "a newer format was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(meta_file.string() + ": policy_format 3"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

// A policy folder whose actor.json does not describe its weights is refused naming the file and
// the field: counts that are no whole number (2.5 was flown as 2), heads out of range, another
// action width, or weights of more layers than it says (their first layers were loaded).
TEST(PolicyFolder, SizesThatDoNotDescribeTheWeightsAreRefusedByField) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav_policy_sizes_" + std::to_string(::getpid()));
  Actor actor(kPaperObservationWidth, kActionWidth, 16, 3);
  SacConfig c = tiny();
  c.hidden = 16, c.layers = 3;
  save_actor(actor, c, {{"test", true}}, dir.string());
  const fs::path meta_file = dir / "actor.json";
  const nlohmann::json good = nlohmann::json::parse(std::ifstream(meta_file));
  const auto refusal = [&](const char* key, const nlohmann::json& value) {
    nlohmann::json meta = good;
    meta[key] = value;
    std::ofstream(meta_file) << meta.dump();
    return test_support::error_of([&] { load_actor(dir.string()); });
  };
  EXPECT_NE(refusal("action_repeat", 2.5)
                .find("actor.json: action_repeat 2.5, expected a whole "
                      "number 1 to 1000"),
            std::string::npos);
  EXPECT_NE(refusal("action_width", 2).find("action_width 2, expected"), std::string::npos);
  EXPECT_NE(refusal("observation_width", 30.5).find("observation_width 30.5"), std::string::npos);
  EXPECT_NE(refusal("heads", -1).find("heads -1, expected a whole number 2 to 64"),
            std::string::npos);
  EXPECT_NE(refusal("layers", 2)
                .find("actor.pt: 8 tensors, where actor.json's hidden and layers "
                      "make 6"),
            std::string::npos)
      << refusal("layers", 2);
  EXPECT_EQ(refusal("layers", 3), "(no error)");
  fs::remove_all(dir);
}

// A weight changed after the folder was written is refused: a flipped bit by the checksum that
// actor.json records, a weight that is not finite (it would fly as no increment at all) by value.
TEST(PolicyFolder, ChangedOrNonFiniteWeightsAreRefused) {
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav_policy_damaged_" + std::to_string(::getpid()));
  const SacConfig c = tiny();
  Actor actor(kPaperObservationWidth, kActionWidth, c.hidden, c.layers);
  save_actor(actor, c, {{"test", true}}, dir.string());
  const nlohmann::json meta = nlohmann::json::parse(std::ifstream(dir / "actor.json"));
  EXPECT_EQ(meta.at("checksums").at("actor.pt").get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(test_support::error_of([&] { load_actor(dir.string()); }), "(no error)");
  std::string bytes;
  {
    std::ifstream in(dir / "actor.pt", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x01;
  std::ofstream(dir / "actor.pt", std::ios::binary) << flipped;
  const std::string changed = test_support::error_of([&] { load_actor(dir.string()); });
  EXPECT_NE(changed.find("actor.pt: checksum fnv1a64:"), std::string::npos) << changed;
  EXPECT_NE(changed.find("changed or damaged after it was written"), std::string::npos);
  {
    torch::NoGradGuard guard;
    actor->parameters()[2].view(-1)[3].fill_(std::numeric_limits<float>::quiet_NaN());
  }
  save_actor(actor, c, {{"test", true}}, dir.string());
  const std::string nan = test_support::error_of([&] { load_actor(dir.string()); });
  EXPECT_NE(nan.find("actor.pt: parameter 2 holds values that are not finite"), std::string::npos)
      << nan;
  fs::remove_all(dir);
}

// `policy` flies the folder it is given: there is no default model to fly by surprise.
TEST(PolicyController, PolicyNeedsAModel) {
  controllers::Registry registry;
  register_learning_controllers(registry);
  const std::string why = test_support::error_of([&] { registry.create("policy", {}); });
  EXPECT_NE(why.find("parameter 'model': expected a policy folder"), std::string::npos) << why;
}

// Rows added unclonable are marked 0 in every batch that draws them; a buffer without such rows
// gives batches without marks. The marks change nothing about which rows are drawn.
TEST(ReplayBuffer, MarksTheRowsThatMayNotBeCloned) {
  ReplayBuffer plain(64), marked(64);
  const Observation o(kPaperObservationWidth);
  for (int i = 0; i < 64; ++i) {
    const Action a{static_cast<float>(i), 0.f, 0.f};
    plain.add(o.data(), a.data(), 0.f, o.data(), false);
    marked.add(o.data(), a.data(), 0.f, o.data(), false, i % 3 != 0);
  }
  sim::Rng r1(8), r2(8);
  const Batch p = plain.sample(200, r1), m = marked.sample(200, r2);
  EXPECT_FALSE(p.clone.defined());
  ASSERT_TRUE(m.clone.defined());
  EXPECT_TRUE(torch::equal(p.act, m.act));
  const torch::Tensor row = m.act.select(1, 0).to(torch::kLong);
  EXPECT_TRUE(torch::equal(m.clone.view({-1}), (row.remainder(3) != 0).to(torch::kFloat)));
  EXPECT_GT(m.clone.sum().item<double>(), 0.0);
  EXPECT_LT(m.clone.sum().item<double>(), 200.0);
}

// The shipped policy as a moving average of the actor: after each update it moves the given
// fraction of the way to the actor (checked against the average kept here), and it is saved and
// loaded with the agent.
TEST(Sac, ThePolicyAverageFollowsTheActor) {
  SacConfig c = tiny();
  c.policy_average = 0.25;
  Sac agent(c, 1);
  EXPECT_NE(agent.model().policy().get(), agent.model().actors()[0].get());
  ReplayBuffer replay(100);
  sim::Rng rng(3);
  add_random_transitions(replay, 64, rng);
  std::vector<torch::Tensor> expected;
  for (const torch::Tensor& p : agent.model().actors()[0]->parameters())
    expected.push_back(p.detach().clone());
  for (int step = 0; step < 5; ++step) {
    agent.update(replay.sample(32, rng), rng);
    const auto actor = agent.model().actors()[0]->parameters();
    for (std::size_t i = 0; i < expected.size(); ++i)
      expected[i] = 0.75 * expected[i] + 0.25 * actor[i].detach();
  }
  const auto averaged = agent.model().policy()->parameters();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_TRUE(torch::allclose(averaged[i], expected[i], 1e-5, 1e-6)) << i;
    EXPECT_FALSE(torch::equal(averaged[i], agent.model().actors()[0]->parameters()[i])) << i;
  }
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav_test_average_" + std::to_string(::getpid()));
  agent.save(dir.string());
  Sac other(c, 9);
  other.load(dir.string());
  const auto loaded = other.model().policy()->parameters();
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_TRUE(torch::equal(loaded[i], averaged[i])) << i;
  Sac plain(tiny(), 1);
  EXPECT_EQ(plain.model().policy().get(), plain.model().actors()[0].get());
  Sac needs_average(c, 1);
  plain.save((dir / "plain").string());
  try {
    needs_average.load((dir / "plain").string());
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no actor_average.pt"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// The hand-written actor passes against ActorImpl's own forward and LibTorch's autograd, with
// log stds on both sides of the clamp and logged actions on the box's faces.
TEST(ActorPass, MatchesAutogradOnTheModule) {
  torch::manual_seed(11);
  Actor actor(kPaperObservationWidth, kActionWidth, 16, 2);
  {
    torch::NoGradGuard guard;
    actor->head->bias.narrow(0, kActionWidth, 1).fill_(2.5);  // above the clamp for most rows
  }
  const long n = 8;
  const torch::Tensor obs = torch::randn({n, kPaperObservationWidth});
  const torch::Tensor noise = torch::randn({n, kActionWidth});
  torch::Tensor data = torch::rand({n, kActionWidth}) * 2 - 1;
  data[0][1] = 1.0f;
  data[1][2] = -1.0f;
  const torch::Tensor grad_action = torch::randn({n, kActionWidth});
  const double grad_logp = 0.3, grad_data = -0.7;

  const auto [action, logp] = actor->sample(obs, noise);
  const torch::Tensor data_logp = actor->log_prob(obs, data);
  ((action * grad_action).sum() + grad_logp * logp.sum() + grad_data * data_logp.sum()).backward();
  std::vector<torch::Tensor> reference;
  for (const auto& p : actor->parameters()) {
    reference.push_back(p.grad().clone());
    p.mutable_grad().zero_();
  }
  ActorTape tape;
  const ActorSample s = actor_forward(*actor, obs, noise, data, &tape);
  EXPECT_TRUE(torch::allclose(s.action, action.detach(), 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(s.log_prob, logp.detach(), 1e-5, 1e-5));
  EXPECT_TRUE(torch::allclose(s.data_log_prob, data_logp.detach(), 1e-5, 1e-4));
  actor_backward(*actor, tape, grad_action, grad_logp, grad_data);
  const auto params = actor->parameters();
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_GT(reference[i].abs().max().item<double>(), 0.0) << i;
    EXPECT_TRUE(torch::allclose(params[i].grad(), reference[i], 1e-4, 1e-5))
        << i << ": " << (params[i].grad() - reference[i]).abs().max().item<double>();
  }
}

// Several draws per state (CQL's proposals) equal the module's sample at repeated states.
TEST(ActorPass, SeveralDrawsPerStateEqualSamplesAtRepeatedStates) {
  torch::manual_seed(12);
  Actor actor(kPaperObservationWidth, kActionWidth, 16, 2);
  const torch::Tensor obs = torch::randn({5, kPaperObservationWidth});
  const torch::Tensor noise = torch::randn({5 * 4, kActionWidth});
  torch::NoGradGuard guard;
  const auto [action, logp] = actor->sample(obs.repeat_interleave(4, 0), noise);
  const ActorSample s = actor_forward(*actor, obs, noise, {}, nullptr);
  EXPECT_TRUE(torch::allclose(s.action, action, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(s.log_prob, logp, 1e-5, 1e-5));
  ActorTape tape;
  EXPECT_THROW(actor_forward(*actor, obs, noise, {}, &tape), std::invalid_argument);
  EXPECT_THROW(actor_forward(*actor, obs, torch::randn({7, kActionWidth}), {}, nullptr),
               std::invalid_argument);
}

// The flat Adam against LibTorch's Adam on the same parameters and gradients.
TEST(FlatAdam, FollowsTorchAdamOnTheModulesOwnParameters) {
  torch::manual_seed(3);
  torch::nn::Linear a(5, 4), b(5, 4);
  {
    torch::NoGradGuard guard;
    for (std::size_t i = 0; i < a->parameters().size(); ++i)
      b->parameters()[i].copy_(a->parameters()[i]);
  }
  torch::optim::Adam reference(a->parameters(), torch::optim::AdamOptions(1e-2));
  FlatParameters flat(b->parameters());
  FlatAdam adam(flat, 1e-2);
  EXPECT_EQ(flat.size(), 5 * 4 + 4);
  const torch::Tensor x = torch::randn({16, 5}), start = b->weight.clone();
  for (int step = 0; step < 50; ++step) {  // moves each weight by up to 0.5: float rounding adds up
    reference.zero_grad();
    a->forward(x).pow(3).sum().backward();
    reference.step();
    flat.zero_grad();
    b->forward(x).pow(3).sum().backward();  // autograd writes into the flat gradients
    adam.step();
  }
  EXPECT_EQ(adam.steps(), 50);
  for (std::size_t i = 0; i < a->parameters().size(); ++i)
    EXPECT_TRUE(torch::allclose(a->parameters()[i], b->parameters()[i], 1e-5, 2e-5))
        << i << ": " << (a->parameters()[i] - b->parameters()[i]).abs().max().item<double>();
  EXPECT_FALSE(torch::allclose(start, b->weight));
}

TEST(FlatAdam, PolyakUpdateMixesTheBuffers) {
  torch::Tensor t = torch::full({3}, 1.0f), o = torch::full({3}, 3.0f);
  FlatParameters target({t}), online({o});
  polyak_update(target, online, 0.25);
  EXPECT_TRUE(torch::allclose(t, torch::full({3}, 1.5f)));  // 0.75 * 1 + 0.25 * 3
}

TEST(TrainSac, ResumingGivesTheSameResultAsAnUninterruptedRun) {
  TrainSacConfig c;
  c.suite = c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 2;
  c.total_env_steps = 1600;
  c.parallel_envs = 8;
  c.start_steps = 400;
  c.updates_per_step = 0.25;
  c.eval_every = 400;
  c.checkpoint_every = 100000;
  c.replay_capacity = 5000;
  c.sac = tiny();
  c.sac.action_repeat = 3;  // the checkpoint at 800 steps falls inside a held decision
  c.curriculum = {{AUVNAV_EXAMPLES_DIR "/suites/train_open.yaml", 6}};
  const fs::path root = fs::temp_directory_path() / "auvnav_test_resume";
  fs::remove_all(root);
  train_sac(c, (root / "straight").string(), Start::kAfresh, "test");
  TrainSacConfig half = c;
  half.total_env_steps = 800;
  train_sac(half, (root / "resumed").string(), Start::kAfresh, "test");
  {  // what a kill after 1200 steps leaves behind the checkpoint at 800, the last row cut short
    std::ofstream eval(root / "resumed" / "eval.csv", std::ios::app);
    eval << "1200,99,99,0,0,0,0,0,0\n12";
  }
  const TrainResult r = train_sac(c, (root / "resumed").string(), Start::kFromCheckpoint, "test");
  EXPECT_EQ(r.env_steps, 1600);
  // The resumed run's evaluations are the uninterrupted run's, each once (wall_s aside).
  auto rows = [](const fs::path& file) {
    std::ifstream in(file);
    std::vector<std::string> out;
    for (std::string line; std::getline(in, line);)
      out.push_back(line.substr(0, line.rfind(',')));
    return out;
  };
  const std::vector<std::string> straight = rows(root / "straight" / "eval.csv");
  EXPECT_EQ(straight.size(), 5u);  // the header and 400, 800, 1200, 1600 steps
  EXPECT_EQ(rows(root / "resumed" / "eval.csv"), straight);
  Actor a = load_actor((root / "straight" / "policy").string());
  Actor b = load_actor((root / "resumed" / "policy").string());
  const auto pa = a->parameters(), pb = b->parameters();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i)
    EXPECT_TRUE(torch::equal(pa[i], pb[i])) << i;
}

// A scene for auvnav-sonar whose every number is known: heading east at 1.5 m/s through the
// water, 1.6 m/s over ground along the heading (so the course is the heading: no crab angle),
// the target 30 m ahead, the next one 20 m south and 15 m up (90 degrees to starboard, 25 m),
// a few sonar returns, and three moving spheres: one 4 m off, one 13 m off, one beyond 40 m.
struct SonarScene {
  sim::VehicleState s;
  controllers::Target target, next;
  std::vector<maps::NearbyObstacle> nearest;
  maps::SonarScan scan;
  std::optional<maps::WorldMap> world;
  controllers::Perception p;
  SonarScene() {
    s.position = Vec3(5, -3, 2);
    s.yaw = kPi / 2;
    s.velocity << 1.5, 0.0, 0.0, 0.1, -0.2;
    s.actuators = {6.0, sim::deg_to_rad(-15), sim::deg_to_rad(15)};
    target.position = s.position + Vec3(0, 30, 0);
    next.position = s.position + Vec3(-20, 0, -15);
    maps::NearbyObstacle o;
    o.center = Vec3(-5, 0, 0);
    o.radius = 2, o.distance = 3, o.bearing = 0.0;
    o.velocity = Vec3(0, 1.2, 0);
    nearest = {o};
    scan.ranges.assign(128, 40.0);
    scan.returned.assign(128, 0);
    scan.ranges[0] = 10.0, scan.returned[0] = 1;    // top port beam, 10 m
    scan.ranges[37] = 40.0, scan.returned[37] = 1;  // a return at the very edge of the range
    scan.ranges[127] = 2.0, scan.returned[127] = 1;
    maps::WorldSpec spec;
    spec.bounds = {Vec3(-50, -50, -50), Vec3(50, 50, 50)};
    spec.resolution = 1.0;
    // At t = 2 s: 1 m radius at (2, 1, 2) going east at 1.2 m/s; 2 m radius at (13, 9, -2)
    // going north at 0.6 m/s; 2 m radius at (-40, -3, 2), 43 m off the hull of the first.
    spec.moving.push_back(
        {1.0, std::make_shared<maps::BackAndForth>(Vec3(2, -1.4, 2), Vec3(2, 40, 2), 1.2)});
    spec.moving.push_back(
        {2.0, std::make_shared<maps::BackAndForth>(Vec3(11.8, 9, -2), Vec3(45, 9, -2), 0.6)});
    spec.moving.push_back(
        {2.0, std::make_shared<maps::BackAndForth>(Vec3(-40, -3, 2), Vec3(-40, 40, 2), 0.01)});
    world.emplace(spec);
    world->set_time(2.0);
    p.vehicle = &s;
    p.ground_velocity = Vec3(0, 1.6, 0.2);
    p.target = &target;
    p.next_target = &next;
    p.nearest = &nearest;
    p.map = &*world;
    p.sonar = &scan;
  }
};

void expect_block(const Observation& o, int first, const std::vector<double>& want,
                  const char* what) {
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(o[static_cast<std::size_t>(first) + i], want[i], 1e-6) << what << " [" << i << "]";
}

TEST(Observation, TheSonarLayoutEncodesEveryBlockAsDocumented) {
  SonarScene sc;
  const Observation o = encode_observation(kSonarLayout, sc.p);
  ASSERT_EQ(o.size(), 170u);
  EXPECT_EQ(kSonarLayout.width, 170);
  EXPECT_EQ(kSonarLayout.command_offset, 18);
  expect_block(o, 0, {0.75, 0, 0, 0.2, -0.4, 0, 1}, "vehicle");
  expect_block(o, 7, {0.8, 0, 0.1}, "ground velocity in the heading frame / 2");
  expect_block(o, 10, {0, 1, 0, 0.5}, "target 30 m ahead");
  expect_block(o, 14, {1, 0, 0.6, 25.0 / 60.0}, "next target to starboard, climbing");
  expect_block(o, 18, {1, -0.5, 0.5}, "previous command");
  EXPECT_FLOAT_EQ(o[21 + 0], 0.25f);  // 10 of 40 m
  EXPECT_FLOAT_EQ(o[21 + 37], 1.f);   // a return at 40 m
  EXPECT_FLOAT_EQ(o[21 + 127], 0.05f);
  for (int b : {1, 5, 36, 38, 126})
    EXPECT_EQ(o[static_cast<std::size_t>(21 + b)], 1.f) << "beam " << b << " without return";
  // Nearest first: the small sphere at (-3, 4, 0) from the vehicle is 4 ahead, 3 to starboard.
  expect_block(o, 149, {4 / 40.0, 3 / 40.0, 0, 1, 0, 0, 0.25}, "moving 0");
  // The other at (8, 12, -4): 12 ahead, 8 to port, 4 up; going north = to port.
  expect_block(o, 156, {12 / 40.0, -8 / 40.0, -4 / 40.0, 0, -0.5, 0, 0.5}, "moving 1");
  expect_block(o, 163, {1, 0, 0, 0, 0, 0, 0}, "the third is beyond 40 m: absent");
}

TEST(Observation, TheSonarLayoutReadsAbsentThingsAsDocumented) {
  SonarScene sc;
  sc.p.next_target = nullptr;  // the last target: the next is itself
  sc.p.sonar = nullptr;        // no scan yet: nothing returned
  sc.p.map = nullptr;          // no moving obstacles known
  const Observation o = encode_observation(kSonarLayout, sc.p);
  ASSERT_EQ(o.size(), 170u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(o[14 + i], o[10 + i]) << i;
  expect_block(o, 10, {0, 1, 0, 0.5}, "target");
  for (std::size_t b = 0; b < 128; ++b)
    ASSERT_EQ(o[21 + b], 1.f) << b;
  for (int k = 0; k < 3; ++k)
    expect_block(o, 149 + 7 * k, {1, 0, 0, 0, 0, 0, 0}, "absent moving");
  // A scan of another beam count (a sonar the layout cannot read) reads as no return.
  maps::SonarScan small;
  small.ranges.assign(8, 1.0);
  small.returned.assign(8, 1);
  sc.p.sonar = &small;
  const Observation other = encode_observation(kSonarLayout, sc.p);
  for (std::size_t b = 0; b < 128; ++b)
    ASSERT_EQ(other[21 + b], 1.f) << b;
}

TEST(Observation, ThePaperLayoutIsUnchangedByWhatOnlyTheSonarLayoutReads) {
  SonarScene sc;
  const Observation full = encode_observation(kPaperLayout, sc.p);
  EXPECT_EQ(full, encode_observation(sc.p));
  ASSERT_EQ(full.size(), 30u);
  controllers::Perception bare;  // what the paper layout was written for
  bare.vehicle = &sc.s;
  bare.target = &sc.target;
  bare.nearest = &sc.nearest;
  EXPECT_EQ(full, encode_observation(bare));
  expect_block(full, 0, {0.75, 0, 0, 0.2, -0.4, 0, 1}, "vehicle");
  expect_block(full, 23, {0, 1, 0, 0.5}, "target");
  expect_block(full, 27, {1, -0.5, 0.5}, "previous command");
  // The vehicle and command blocks are the same numbers in both layouts.
  const Observation sonar = encode_observation(kSonarLayout, sc.p);
  for (std::size_t i = 0; i < 7; ++i)
    EXPECT_EQ(full[i], sonar[i]) << i;
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(full[27 + i], sonar[18 + i]) << i;
}

TEST(Observation, LayoutsAreFoundByNameAndOthersRefusedNamingBoth) {
  EXPECT_EQ(&observation_layout("auvnav-paper", "x"), &kPaperLayout);
  EXPECT_EQ(&observation_layout("auvnav-sonar", "x"), &kSonarLayout);
  ASSERT_EQ(observation_layouts().size(), 2u);
  EXPECT_EQ(observation_layouts()[0], &kPaperLayout);
  EXPECT_THROW(observation_layout("nope", "config.yaml observation"), std::invalid_argument);
  const std::string unknown =
      test_support::error_of([] { observation_layout("nope", "config.yaml observation"); });
  for (const char* words : {"config.yaml observation", "'nope'", "auvnav-paper v1 (30 numbers)",
                            "auvnav-sonar v1 (170 numbers)"})
    EXPECT_NE(unknown.find(words), std::string::npos) << words << " in: " << unknown;
  EXPECT_EQ(&require_layout("auvnav-sonar", 1, 170, "x"), &kSonarLayout);
  EXPECT_THROW(require_layout("auvnav-sonar", 1, 30, "x"), std::runtime_error);
  EXPECT_NO_THROW(require_layout(kSonarLayout, "auvnav-sonar", 1, 170, "x"));
  const std::string wrong = test_support::error_of(
      [] { require_layout(kSonarLayout, "auvnav-paper", 1, 30, "replay.bin"); });
  for (const char* words :
       {"replay.bin", "auvnav-paper v1 (30 numbers)", "auvnav-sonar v1 (170 numbers)"})
    EXPECT_NE(wrong.find(words), std::string::npos) << words << " in: " << wrong;
  const std::string width = test_support::error_of(
      [] { require_layout(kSonarLayout, "auvnav-sonar", 1, 169, "replay.bin"); });
  EXPECT_NE(width.find("auvnav-sonar v1 (169 numbers)"), std::string::npos) << width;
}

maps::SonarSpec small_sonar() {
  maps::SonarSpec s;
  s.horizontal_beams = 4;
  s.vertical_beams = 2;
  return s;
}

void expect_default_fan(const maps::SonarSpec& s) {
  const maps::SonarSpec fan;
  EXPECT_EQ(s.horizontal_beams, 16);
  EXPECT_EQ(s.vertical_beams, 8);
  EXPECT_EQ(s.horizontal_fov_deg, 120);
  EXPECT_EQ(s.vertical_fov_deg, 30);
  EXPECT_EQ(s.max_range, 40);
  EXPECT_EQ(s.range_noise, fan.range_noise);
  EXPECT_EQ(s.update_rate, fan.update_rate);
}

TEST(FitSonar, TheSonarLayoutFitsItsFanAndRefusesAnother) {
  // A layout that needs no sonar keeps the mission's, whatever it is.
  EXPECT_FALSE(fit_sonar(kPaperLayout, std::nullopt, "m").has_value());
  const std::optional<maps::SonarSpec> kept = fit_sonar(kPaperLayout, small_sonar(), "m");
  ASSERT_TRUE(kept.has_value());
  EXPECT_EQ(kept->beam_count(), 8);
  // The sonar layout gives a mission without a sonar its fan and keeps the fan where it is.
  const std::optional<maps::SonarSpec> fitted = fit_sonar(kSonarLayout, std::nullopt, "m");
  ASSERT_TRUE(fitted.has_value());
  expect_default_fan(*fitted);
  maps::SonarSpec quieter;
  quieter.range_noise = 0.2;  // noise and rate are the mission's own: the layout reads the beams
  const std::optional<maps::SonarSpec> own = fit_sonar(kSonarLayout, quieter, "m");
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->range_noise, 0.2);
  EXPECT_THROW(fit_sonar(kSonarLayout, small_sonar(), "mission 'narrow'"), std::invalid_argument);
  const std::string refused =
      test_support::error_of([] { fit_sonar(kSonarLayout, small_sonar(), "mission 'narrow'"); });
  for (const char* words : {"mission 'narrow'", "4 x 2 beams", "auvnav-sonar"})
    EXPECT_NE(refused.find(words), std::string::npos) << words << " in: " << refused;
  maps::SonarSpec farther;
  farther.max_range = 60;  // the same beams, another range: the numbers would mean other things
  EXPECT_THROW(fit_sonar(kSonarLayout, farther, "m"), std::invalid_argument);
}

missions::Mission dynamic_task(int k) {
  return missions::generate_mission(
      missions::load_suite(AUVNAV_EXAMPLES_DIR "/suites/dynamic100.yaml"), k);
}

// A mission without a sonar is flown with the layout's fan; the moving slots hold the spheres
// within 40 m; and the same actions give the same observations, bit for bit.
TEST(Environment, TheSonarLayoutFliesTheFanAndIsDeterministic) {
  const missions::Mission m = dynamic_task(3);
  ASSERT_FALSE(m.sonar.has_value());
  auto vehicle = std::make_shared<const sim::Remus100>();
  Environment a(vehicle, {}, kSonarLayout), b(vehicle, {}, kSonarLayout);
  EXPECT_EQ(&a.layout(), &kSonarLayout);
  const Observation first = a.reset(m);
  ASSERT_EQ(first.size(), 170u);
  EXPECT_EQ(b.reset(m), first);
  ASSERT_NE(a.episode().sonar_spec(), nullptr);
  expect_default_fan(*a.episode().sonar_spec());
  ASSERT_TRUE(a.mission().sonar.has_value());
  ASSERT_NE(a.episode().sonar_scan(), nullptr);
  EXPECT_EQ(a.episode().sonar_scan()->ranges.size(), 128u);
  // The moving slots at reset: one per sphere within 40 m of the start (surface), up to three.
  int within = 0;
  for (const maps::MovingSphere& s : m.world.moving)
    within += (s.motion->position(0.0) - m.start.position).norm() - s.radius <= 40.0;
  const std::vector<float> absent{1, 0, 0, 0, 0, 0, 0};
  int present = 0;
  for (std::size_t k = 0; k < 3; ++k)
    present +=
        std::vector<float>(first.begin() + 149 + 7 * k, first.begin() + 156 + 7 * k) != absent;
  EXPECT_EQ(present, std::min(within, 3));
  EXPECT_GT(present, 0);
  int returns = 0, steps = 0;
  for (int k = 0; k < 150; ++k, ++steps) {
    const Action act{0.5f, static_cast<float>(std::cos(0.07 * k)),
                     static_cast<float>(std::sin(0.05 * k))};
    const EnvStep sa = a.step(act), sb = b.step(act);
    ASSERT_EQ(sa.observation.size(), 170u);
    ASSERT_EQ(sa.observation, sb.observation) << "step " << k;
    ASSERT_EQ(sa.reward, sb.reward) << "step " << k;
    for (std::size_t i = 21; i < 149; ++i) {
      ASSERT_GE(sa.observation[i], 0.f);
      ASSERT_LE(sa.observation[i], 1.f);
      returns += sa.observation[i] < 1.f;
    }
    if (sa.terminated || sa.truncated) break;
  }
  EXPECT_EQ(steps, 150) << to_string(a.episode().summary().status);
  EXPECT_GT(returns, 0) << "the sonar never saw the spheres on the line";
  // A mission whose sonar the layout cannot read is refused naming it.
  missions::Mission narrow = m;
  narrow.sonar = small_sonar();
  const std::string refused = test_support::error_of([&] { a.reset(narrow); });
  EXPECT_NE(refused.find("mission '" + m.name + "'"), std::string::npos) << refused;
  EXPECT_NE(refused.find("4 x 2 beams"), std::string::npos) << refused;
}

// A policy folder of the sonar layout: its controller asks for the fan, which a mission without
// a sonar is then flown with; a vehicle carrying another sonar ends the episode at reset.
TEST(PolicyController, ASonarPolicyFliesTheFanAndRefusesAnotherSonar) {
  SacConfig c = tiny();
  c.observation = &kSonarLayout;
  ActorCritic model(c, 3);
  const fs::path dir =
      fs::temp_directory_path() / ("auvnav_sonar_policy_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  save_actor(model.policy(), c, {{"test", true}}, dir.string());
  EXPECT_EQ(&policy_layout(dir.string()), &kSonarLayout);
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  register_learning_controllers(registry);
  controllers::Parameters params;
  params.set("model", dir.string());
  auto controller = registry.create("policy", params);
  const controllers::Capabilities caps = controller->capabilities();
  EXPECT_TRUE(caps.observation);
  EXPECT_TRUE(caps.map_access);
  ASSERT_TRUE(caps.sonar.has_value());
  EXPECT_EQ(caps.sonar->beam_count(), 128);

  auto vehicle = std::make_shared<const sim::Remus100>();
  missions::Mission m = small_mission();
  m.limits.max_steps = 40;
  ASSERT_FALSE(m.sonar.has_value());
  const missions::EpisodeResult flown =
      missions::run_episode(m, *controller, vehicle, maps::WorldMap(m.world));
  EXPECT_NE(flown.summary.status, missions::EpisodeStatus::controller_error)
      << flown.summary.detail;
  EXPECT_EQ(flown.summary.steps, 40);
  EXPECT_EQ(flown.sonar_beams, 128);
  EXPECT_EQ(flown.sonar_ranges.size(), 128u * flown.trajectory.size());

  missions::Mission narrow = m;
  narrow.sonar = small_sonar();
  const missions::EpisodeResult refused =
      missions::run_episode(narrow, *controller, vehicle, maps::WorldMap(narrow.world));
  EXPECT_EQ(refused.summary.status, missions::EpisodeStatus::controller_error);
  EXPECT_EQ(refused.summary.steps, 0);
  EXPECT_EQ(refused.sonar_beams, 8);
  for (const char* words : {"reset()", "the vehicle's sonar", "4 x 2 beams"})
    EXPECT_NE(refused.summary.detail.find(words), std::string::npos)
        << words << " in: " << refused.summary.detail;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace auvnav::learning
