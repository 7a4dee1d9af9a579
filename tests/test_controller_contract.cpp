// One contract for every registered controller: the same small missions, the same invariants.
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unistd.h>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/policies/torchscript.hpp>
#include <auvnav/missions/episode.hpp>

namespace auvnav::missions {
namespace {

std::vector<Mission> contract_missions() {
  Mission base;
  base.world.bounds = {Vec3(-40, -40, -40), Vec3(40, 40, 40)};
  base.start.speed = 1.4;
  base.limits.max_steps = 400;
  base.seed = 11;
  Mission open = base;
  open.name = "open";
  MissionTarget t;
  t.target.position = Vec3(25, 10, 8);
  open.targets = {t};
  Mission cluttered = open;
  cluttered.name = "cluttered-moving-current";
  cluttered.world.shapes.push_back(maps::Sphere{Vec3(12, 5, 4), 2.5});
  cluttered.world.moving.push_back(
      {2.0, std::make_shared<maps::BackAndForth>(Vec3(15, -10, 5), Vec3(15, 20, 5), 1.0, 0.3)});
  cluttered.ocean.current_mean = Vec3(0.2, -0.1, 0);
  cluttered.ocean.disturbance_sigma << 1, 1, 1, 0.2, 0.2;
  return {open, cluttered};
}

// An untrained actor (and critics), so that the learned controllers run the contract without a
// shipped model. One folder per process: ctest runs these tests in parallel processes, and a shared
// folder let one process replace the actor between the two loads of another (CI saw that race).
const std::string& untrained_policy() {
  static const std::string dir = [] {
    const std::string d = (std::filesystem::temp_directory_path() /
                           ("auvnav_contract_policy_" + std::to_string(::getpid())))
                              .string();
    learning::SacConfig c;
    learning::Actor actor(learning::kPaperObservationWidth, learning::kActionWidth, c.hidden,
                          c.layers);
    learning::save_actor(actor, c, {{"purpose", "contract test"}}, d);
    learning::Critics critics(learning::kPaperObservationWidth, learning::kActionWidth, c.hidden,
                              c.layers);
    learning::save_critics(critics.online, d);
    learning::export_torchscript(actor, learning::kPaperLayout, 1, {{"purpose", "contract test"}},
                                 d + "/policy.ts.pt");
    return d;
  }();
  return dir;
}

void register_all(controllers::Registry& r) {
  controllers::register_builtin_controllers(r);
  learning::register_learning_controllers(r);
}

bool single_actor(const std::string& name) {
  for (const learning::ShippedPolicy& p : learning::shipped_policies())
    if (name == p.name) return !p.switching;
  return false;
}

class ControllerContract : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { register_all(registry_); }
  std::unique_ptr<controllers::Controller> make() {
    controllers::ControllerSpec spec = controllers::parse_controller_spec(GetParam());
    const std::string& name = spec.name;
    // Single actors fly an untrained folder (quick); the switching shipped policies their own.
    if (name == "policy" || name == "select" || single_actor(name))
      spec.parameters.set("model", untrained_policy());
    if (name == "torchscript") spec.parameters.set("model", untrained_policy() + "/policy.ts.pt");
    return registry_.create(name, spec.parameters);
  }
  controllers::Registry registry_;
};

bool same(const std::vector<StepRecord>& a, const std::vector<StepRecord>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].state.position != b[i].state.position || a[i].state.velocity != b[i].state.velocity ||
        a[i].requested.thrust != b[i].requested.thrust ||
        a[i].requested.rudder != b[i].requested.rudder ||
        a[i].requested.stern_plane != b[i].requested.stern_plane) {
      return false;
    }
  }
  return true;
}

TEST_P(ControllerContract, CommandsAreFiniteAndTheActuatorsStayInTheirLimits) {
  auto vehicle = std::make_shared<const sim::Remus100>();
  const sim::ActuatorLimits& lim = vehicle->limits();
  for (const Mission& m : contract_missions()) {
    auto c = make();
    const EpisodeResult r = run_episode(m, *c, vehicle, maps::WorldMap(m.world));
    ASSERT_FALSE(r.trajectory.empty());
    EXPECT_NE(r.summary.status, EpisodeStatus::controller_error) << r.summary.detail;
    for (const StepRecord& s : r.trajectory) {
      ASSERT_TRUE(std::isfinite(s.requested.thrust) && std::isfinite(s.requested.stern_plane) &&
                  std::isfinite(s.requested.rudder))
          << m.name << " t = " << s.state.time;
      const sim::ActuatorCommand& a = s.state.actuators;
      ASSERT_GE(a.thrust, lim.thrust_min);
      ASSERT_LE(a.thrust, lim.thrust_max);
      ASSERT_LE(std::abs(a.rudder), lim.fin_max + 1e-12);
      ASSERT_LE(std::abs(a.stern_plane), lim.fin_max + 1e-12);
    }
  }
}

TEST_P(ControllerContract, ResetRestoresTheInitialBehaviour) {
  auto vehicle = std::make_shared<const sim::Remus100>();
  const std::vector<Mission> missions = contract_missions();
  auto c = make();
  const EpisodeResult first =
      run_episode(missions[1], *c, vehicle, maps::WorldMap(missions[1].world));
  run_episode(missions[0], *c, vehicle, maps::WorldMap(missions[0].world));  // dirty it
  const EpisodeResult again =
      run_episode(missions[1], *c, vehicle, maps::WorldMap(missions[1].world));
  EXPECT_TRUE(same(first.trajectory, again.trajectory));
  // What it says about an episode is about that episode alone.
  EXPECT_EQ(first.summary.controller_note, again.summary.controller_note);
}

TEST_P(ControllerContract, SameSeedSameTrajectoryDifferentSeedDifferentOne) {
  auto vehicle = std::make_shared<const sim::Remus100>();
  Mission m = contract_missions()[1];
  auto a = make(), b = make();
  const EpisodeResult ra = run_episode(m, *a, vehicle, maps::WorldMap(m.world));
  const EpisodeResult rb = run_episode(m, *b, vehicle, maps::WorldMap(m.world));
  EXPECT_TRUE(same(ra.trajectory, rb.trajectory));
  m.seed = 12;  // other disturbance draws
  auto c = make();
  EXPECT_FALSE(
      same(ra.trajectory, run_episode(m, *c, vehicle, maps::WorldMap(m.world)).trajectory));
}

// Every registered controller, and those whose options change how they decide (an exploring
// policy draws random numbers: they too must come from the mission's seed).
std::vector<std::string> registered() {
  controllers::Registry r;
  register_all(r);
  std::vector<std::string> specs = r.names();
  specs.push_back("policy:explore=true");
  specs.push_back("cql_single:proposals=4");  // the critics choose among the actor's proposals
  specs.push_back("pid_apf:action_noise=0.3:noise_hold=5");  // exploration noise, any controller
  specs.push_back("ompl_los:local=cql");  // a learned policy steering on the global plan
  return specs;
}

// ompl_los's `local` controller: its parameters as local.KEY; misuse refused by name, and the
// capabilities are the planner's with the local controller's perception.
TEST(OmplLosLocal, MisuseIsRefusedByNameAndCapabilitiesMerge) {
  controllers::Registry r;
  register_all(r);
  const auto refusal = [&](const std::string& spec) -> std::string {
    try {
      r.create_from_spec(spec);
    } catch (const controllers::ConfigError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_NE(refusal("ompl_los:local.gap_range=20").find("local=NAME"), std::string::npos);
  EXPECT_NE(refusal("ompl_los:local=ompl_los").find("another controller"), std::string::npos);
  EXPECT_NE(refusal("ompl_los:local=no_such").find("no_such"), std::string::npos);
  EXPECT_NE(refusal("ompl_los:local=pid_apf:local.no_such=1").find("no_such"), std::string::npos);
  const controllers::Capabilities c =
      r.create_from_spec("ompl_los:local=pid_apf:local.obstacles=12")->capabilities();
  EXPECT_TRUE(c.global_plan);
  EXPECT_TRUE(c.map_access);
  EXPECT_EQ(c.nearest_obstacles, 12);  // the larger of ompl_los's 8 and the local one's
}

std::string test_name(const std::string& spec) {
  std::string out = spec;
  for (char& ch : out)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return out;
}

INSTANTIATE_TEST_SUITE_P(Registered, ControllerContract, ::testing::ValuesIn(registered()),
                         [](const auto& param_info) { return test_name(param_info.param); });

}  // namespace
}  // namespace auvnav::missions
