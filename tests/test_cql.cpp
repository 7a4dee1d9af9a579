// CQL on logged data, and the TorchScript export of an actor.
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>
#include <torch/script.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/collect.hpp>
#include <auvnav/learning/torchscript.hpp>
#include <auvnav/learning/train_cql.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

SacConfig tiny() {
  SacConfig c;
  c.hidden = 32;
  c.layers = 2;
  c.batch = 64;
  c.critic_lr = c.actor_lr = 1e-3;
  return c;
}

const std::string& small_dataset() {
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
    const std::string p =
        (fs::temp_directory_path() / ("auvnav_cql_" + std::to_string(::getpid()) + ".h5")).string();
    write_dataset(p, d);
    return p;
  }();
  return path;
}

TEST(Cql, ThePenaltyPushesQOfUnseenActionsBelowQOfLoggedOnes) {
  const Dataset d = read_dataset(small_dataset());
  ReplayBuffer replay(d.size());
  for (std::size_t i = 0; i < d.size(); ++i)
    replay.add(&d.observations[i * kObservationWidth], &d.actions[i * kActionWidth], d.rewards[i],
               &d.next_observations[i * kObservationWidth], d.terminals[i] != 0);
  CqlConfig cql;
  cql.enabled = true;
  cql.sampled_actions = 4;
  SacAgent agent(tiny(), 5, cql);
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

TEST(TrainCql, ResumingGivesTheSameResultAsAnUninterruptedRun) {
  TrainCqlConfig c = load_train_cql_config("");
  c.validation_suite = AUVNAV_EXAMPLES_DIR "/suites/validation.yaml";
  c.validation_episodes = 2;
  c.sac = tiny();
  c.cql.sampled_actions = 3;
  c.cql.bc_steps = 45;  // the resume at 30 falls inside the cloning warm start
  c.total_updates = 60;
  c.eval_every = 60;
  c.checkpoint_every = 30;
  const fs::path root =
      fs::temp_directory_path() / ("auvnav_cql_resume_" + std::to_string(::getpid()));
  fs::remove_all(root);
  train_cql(c, small_dataset(), (root / "straight").string(), false, "test");
  TrainCqlConfig half = c;
  half.total_updates = 30;
  train_cql(half, small_dataset(), (root / "resumed").string(), false, "test");
  const TrainResult r = train_cql(c, small_dataset(), (root / "resumed").string(), true, "test");
  EXPECT_EQ(r.updates, 60);
  Actor a = load_actor((root / "straight" / "policy").string());
  Actor b = load_actor((root / "resumed" / "policy").string());
  const auto pa = a->parameters(), pb = b->parameters();
  for (std::size_t i = 0; i < pa.size(); ++i)
    EXPECT_TRUE(torch::equal(pa[i], pb[i])) << i;
  fs::remove_all(root);
}

TEST(TrainCql, RefusesADatasetWithMissingKeysBeforeTraining) {
  const std::string bad = (fs::temp_directory_path() / "auvnav_cql_not_h5.h5").string();
  std::ofstream(bad) << "x";
  const fs::path out = fs::temp_directory_path() / "auvnav_cql_bad_out";
  EXPECT_THROW(train_cql(load_train_cql_config(""), bad, out.string(), false, "test"),
               std::runtime_error);
  EXPECT_FALSE(fs::exists(out / "train.csv"));
  fs::remove(bad);
}

TEST(TorchScript, TheExportedPolicyComputesWhatTheActorComputes) {
  torch::manual_seed(3);
  Actor actor(kObservationWidth, kActionWidth, 32, 3);
  const std::string path =
      (fs::temp_directory_path() / ("auvnav_ts_" + std::to_string(::getpid()) + ".pt")).string();
  export_torchscript(actor, 5, {{"purpose", "test"}}, path);
  torch::jit::Module m = torch::jit::load(path);
  EXPECT_EQ(m.attr("observation_layout").toStringRef(), "auvnav-paper");
  EXPECT_EQ(m.attr("action_repeat").toInt(), 5);
  torch::NoGradGuard guard;
  const torch::Tensor obs = torch::randn({7, kObservationWidth});
  const torch::Tensor want = actor->greedy(obs);
  const torch::Tensor got = m.forward({obs}).toTensor();
  EXPECT_TRUE(torch::allclose(want, got, 1e-6, 1e-6));
  fs::remove(path);
}

}  // namespace
}  // namespace auvnav::learning
