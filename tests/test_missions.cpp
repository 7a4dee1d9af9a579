// Mission files (schema, errors with line and column), controller parameters and the registry,
// scenario suites, and the episode loop's statuses.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <unistd.h>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

#include "error_of.hpp"
#include "mission_problems.hpp"

namespace auvnav::missions {
namespace {

const char* kGood = R"(
name: small
seed: 3
start: {position: [0, 0, 5], heading_deg: 90, speed: 1.4}
targets:
  - {position: [0, 30, 5], capture_radius: 2.5, timeout: 60}
  - {position: [20, 30, 10]}
world:
  bounds: {min: [-20, -20, -20], max: [40, 40, 40]}
  resolution: 0.5
  obstacles:
    - sphere: {center: [0, 15, 5], radius: 3}
    - box: {center: [20, 10, 5], half_extents: [1, 2, 3], yaw_deg: 30}
    - cylinder: {center: [-10, 0, 0], axis: [0, 0, 1], radius: 1, half_length: 10}
  moving:
    - {radius: 2, start: [10, 20, 5], direction: [1, 0, 0], speed: 0.5, phase: 0.25}
    - {radius: 1.5, from: [30, 0, 0], to: [30, 20, 0], speed: 1.0}
ocean: {current: [0.1, 0, 0], disturbance_sigma: [1, 1, 1, 0.1, 0.1]}
controller: {name: pid_apf, parameters: {influence: 9, speed: 1.5}}
limits: {max_steps: 1500}
)";

TEST(MissionFile, ReadsEveryField) {
  const Mission m = parse_mission(kGood, "good.yaml");
  EXPECT_EQ(m.name, "small");
  EXPECT_EQ(m.seed, 3u);
  EXPECT_NEAR(m.start.heading, sim::kPi / 2, 1e-12);
  ASSERT_EQ(m.targets.size(), 2u);
  EXPECT_DOUBLE_EQ(m.targets[0].target.capture_radius, 2.5);
  EXPECT_DOUBLE_EQ(*m.targets[0].timeout, 60.0);
  EXPECT_DOUBLE_EQ(m.targets[1].target.capture_radius, 2.0);  // the default
  EXPECT_EQ(m.world.shapes.size(), 3u);
  EXPECT_EQ(m.world.moving.size(), 2u);
  EXPECT_DOUBLE_EQ(m.world.resolution, 0.5);
  EXPECT_DOUBLE_EQ(m.ocean.current_mean.x(), 0.1);
  EXPECT_EQ(m.controller.name, "pid_apf");
  EXPECT_EQ(m.limits.max_steps, 1500);
}

using test_support::mentions;
using test_support::problems_of;

TEST(MissionFile, ReportsEveryProblemWithFileLineAndColumn) {
  const auto p = problems_of(R"(name: bad
start: {position: [0, 0], heading_deg: 90}
targets:
  - {position: [0, 30, 5], capture_radius: -1}
  - {posiiton: [1, 2, 3]}
world:
  resolution: fine
controller: {name: pid_apf}
limits: {max_steps: 10}
colour: blue
)");
  EXPECT_TRUE(mentions(p, "bad.yaml:2:")) << ::testing::PrintToString(p);
  EXPECT_TRUE(mentions(p, "start.position: expected a list of 3 numbers"));
  EXPECT_TRUE(mentions(p, "bad.yaml:4:") &&
              mentions(p, "targets[0].capture_radius: -1 is out of range"));
  EXPECT_TRUE(mentions(p, "targets[1].posiiton: unknown key"));
  EXPECT_TRUE(mentions(p, "targets[1].position: missing"));
  EXPECT_TRUE(mentions(p, "world.resolution: 'fine' is not a finite number"));
  EXPECT_TRUE(mentions(p, "bad.yaml:10:1: colour: unknown key"));
  EXPECT_GE(p.size(), 6u);
}

// Taken silently wrong by YAML and a cast before: a key given twice kept its first value, a
// step limit of 2.5 flew as 2.
TEST(MissionFile, ADoubledKeyAndAFractionalCountAreRefused) {
  const auto p = problems_of(R"(name: twice
start: {position: [0, 0, 0], heading_deg: 90}
targets:
  - {position: [0, 30, 5], capture_radius: 2, capture_radius: 3}
limits: {max_steps: 2.5}
name: again
)");
  EXPECT_TRUE(mentions(p, "bad.yaml:4:") && mentions(p, "targets[0].capture_radius: given twice"))
      << ::testing::PrintToString(p);
  EXPECT_TRUE(mentions(p, "bad.yaml:6:1: name: given twice"));
  EXPECT_TRUE(mentions(p, "bad.yaml:5:") &&
              mentions(p, "limits.max_steps: '2.5' is not a whole number"));
}

TEST(MissionFile, ANameThatWouldLeaveTheOutputFolderIsRefused) {
  for (const char* name : {"../../outside", "a/b", "..", "back\\slash"}) {
    const auto p =
        problems_of(std::string("name: '") + name + "'\ntargets: [{position: [0, 30, 5]}]\n");
    EXPECT_TRUE(mentions(p, "bad.yaml:1:") && mentions(p, "name: '") &&
                mentions(p, "cannot name output files"))
        << name << ": " << ::testing::PrintToString(p);
  }
}

TEST(MissionFile, NotYamlAndMissingTargetsAreRefused) {
  EXPECT_TRUE(mentions(problems_of("targets: [1, 2\n"), "not valid YAML"));
  EXPECT_TRUE(mentions(problems_of("name: x\n"), "targets: missing"));
  EXPECT_THROW(load_mission("/nonexistent/mission.yaml"), MissionError);
}

TEST(MissionFile, TargetInsideAnObstacleAndStartInContactAreRefused) {
  Mission m = parse_mission(kGood, "good.yaml");
  m.targets[0].target.position = Vec3(0, 15, 5);  // the sphere's centre
  m.start.position = Vec3(-10, 0.5, 0);           // inside the cylinder
  const maps::WorldMap world(m.world);
  try {
    check_mission_geometry(m, world, sim::Remus100Parameters{});
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_TRUE(
        mentions(e.problems(), "good.yaml:6:5: targets[0].position lies inside a static obstacle"))
        << ::testing::PrintToString(e.problems());
    EXPECT_TRUE(
        mentions(e.problems(), "start: the hull at the start position touches an obstacle"));
  }
}

TEST(Registry, UnknownControllersAndParametersAreNamed) {
  controllers::Registry r;
  controllers::register_builtin_controllers(r);
  EXPECT_TRUE(r.contains("pid_apf"));
  EXPECT_TRUE(r.contains("los_pid"));
  try {
    r.create("pid_afp", {});
    FAIL();
  } catch (const controllers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "unknown controller 'pid_afp' (known: los_pid, ompl_los, pid_apf"),
              std::string::npos)
        << e.what();
  }
  controllers::Parameters typo;
  typo.set("influnce", 5.0);
  try {
    r.create("pid_apf", typo);
    FAIL();
  } catch (const controllers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller pid_apf: unknown parameter 'influnce'"),
              std::string::npos)
        << e.what();
  }
  controllers::Parameters wrong;
  wrong.set("influence", std::string("far"));
  EXPECT_THROW(r.create("pid_apf", wrong), controllers::ConfigError);
  controllers::Parameters out_of_range;
  out_of_range.set("replan_every", 0.0);
  EXPECT_THROW(r.create("pid_apf", out_of_range), controllers::ConfigError);
  EXPECT_THROW(r.add("pid_apf", "again", nullptr), std::invalid_argument);
}

TEST(Registry, ControllerSpecsCarryTypedParameters) {
  const controllers::ControllerSpec s =
      controllers::parse_controller_spec("pid_apf:influence=8:name=x1:debug=false");
  EXPECT_EQ(s.name, "pid_apf");
  EXPECT_EQ(s.parameters.number("influence", 0), 8.0);
  EXPECT_EQ(s.parameters.text("name", ""), "x1");
  EXPECT_FALSE(s.parameters.flag("debug", true));
  EXPECT_TRUE(controllers::parse_controller_spec("los_pid").parameters.values().empty());
  // Formatted back in key order, every value as it was written: what results record.
  EXPECT_EQ(controllers::format_controller_spec(s), "pid_apf:debug=false:influence=8:name=x1");
  EXPECT_EQ(controllers::format_controller_spec(
                controllers::parse_controller_spec("select:model=models/cql_heads:margin=0.3")),
            "select:margin=0.3:model=models/cql_heads");
  EXPECT_EQ(controllers::format_controller_spec({"los_pid", {}}), "los_pid");
  const auto message = [](const std::string& spec) {
    try {
      controllers::parse_controller_spec(spec);
    } catch (const controllers::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("pid_apf:influence"),
            "controller 'pid_apf:influence': 'influence' is not key=value (expected "
            "name:key=value:key=value)");
  EXPECT_EQ(message("pid_apf:a=1:a=2"), "controller 'pid_apf:a=1:a=2': 'a' twice");
  EXPECT_EQ(message(":a=1"), "controller ':a=1': no controller name");
  EXPECT_NE(message("pid_apf:=3").find("is not key=value"), std::string::npos);
  controllers::Registry r;
  controllers::register_builtin_controllers(r);
  try {
    r.create_from_spec("pid_apf:influnce=5");
    FAIL();
  } catch (const controllers::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller pid_apf: unknown parameter 'influnce'"),
              std::string::npos)
        << e.what();
  }
}

TEST(Registry, PluginsThatCannotLoadAreRefusedByName) {
  controllers::Registry r;
  try {
    r.load_plugin("/nonexistent/libplugin.so");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("plugin /nonexistent/libplugin.so: cannot be loaded"),
              std::string::npos);
  }
  // A shared library that is not a plugin.
  EXPECT_THROW(r.load_plugin("libm.so.6"), std::runtime_error);
  try {
    r.load_plugin(AUVNAV_BAD_VERSION_PLUGIN);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("built against controller interface version 999"),
              std::string::npos)
        << e.what();
  }
}

// What a plugin's factory or registration may do wrong: return no controller, or throw something
// that is not a std::exception. Each is refused, naming the controller or the plugin.
TEST(Registry, AFactoryReturningNothingOrThrowingAnythingIsRefusedByName) {
  controllers::Registry r;
  r.add("hollow", "returns nothing",
        [](const controllers::Parameters&) { return std::unique_ptr<controllers::Controller>(); });
  r.add(
      "odd", "throws an int",
      [](const controllers::Parameters&) -> std::unique_ptr<controllers::Controller> { throw 7; });
  for (const auto& [name, want] : std::vector<std::pair<std::string, std::string>>{
           {"hollow", "controller hollow: its factory returned no controller"},
           {"odd", "controller odd: its factory threw something that is not a std::exception"}}) {
    try {
      r.create(name, {});
      FAIL() << name;
    } catch (const controllers::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
    }
  }
  // A library cut short is refused before dlopen, which died of SIGBUS mapping it.
  const std::string cut = (std::filesystem::temp_directory_path() /
                           ("auvnav_cut_" + std::to_string(::getpid()) + ".so"))
                              .string();
  {
    std::ifstream whole(AUVNAV_THROWING_PLUGIN, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(whole)), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, 3000);
  }
  try {
    r.load_plugin(cut);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("the library file is cut short (3000 bytes)"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(cut);
  try {
    r.load_plugin(AUVNAV_THROWING_PLUGIN);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(": its registration threw something that is not a "
                                         "std::exception"),
              std::string::npos)
        << e.what();
  }
}

struct Flown {
  EpisodeResult result;
  Mission mission;
};

Flown fly(Mission m, const std::string& controller) {
  controllers::Registry r;
  controllers::register_builtin_controllers(r);
  auto c = r.create(controller, {});
  auto vehicle = std::make_shared<const sim::Remus100>();
  const maps::WorldMap world(m.world);
  Flown f{run_episode(m, *c, vehicle, world), m};
  return f;
}

Mission open_water() {
  Mission m;
  m.name = "open";
  m.world.bounds = {Vec3(-60, -60, -60), Vec3(60, 60, 60)};
  m.start.speed = 1.4;
  MissionTarget a, b;
  a.target.position = Vec3(30, 0, 5);
  b.target.position = Vec3(30, 30, 0);
  m.targets = {a, b};
  m.limits.max_steps = 1500;
  return m;
}

TEST(Episode, ReachesTargetsInOrderAndSucceeds) {
  const Flown f = fly(open_water(), "los_pid");
  EXPECT_EQ(f.result.summary.status, EpisodeStatus::success) << f.result.summary.detail;
  EXPECT_EQ(f.result.summary.targets_reached, 2);
  EXPECT_EQ(f.result.trajectory.front().target, 0);
  EXPECT_EQ(f.result.trajectory.back().target, 1);
  EXPECT_GT(f.result.summary.path_length, f.result.summary.straight_line * 0.99);
  EXPECT_NEAR(f.result.summary.sim_time, 0.1 * f.result.summary.steps, 1e-9);
}

TEST(Episode, LosPidFliesIntoAnObstacleOnItsLine) {
  Mission m = open_water();
  m.world.shapes.push_back(maps::Sphere{Vec3(15, 0, 2.5), 3.0});
  const Flown f = fly(m, "los_pid");
  EXPECT_EQ(f.result.summary.status, EpisodeStatus::collision);
  EXPECT_LE(f.result.summary.min_clearance, 0.0);
  const Flown g = fly(m, "pid_apf");
  EXPECT_EQ(g.result.summary.status, EpisodeStatus::success) << g.result.summary.detail;
  EXPECT_GT(g.result.summary.min_clearance, 0.5);
}

TEST(Episode, StepLimitAndLegTimeoutEndWithTimeout) {
  Mission m = open_water();
  m.limits.max_steps = 50;
  EXPECT_EQ(fly(m, "los_pid").result.summary.status, EpisodeStatus::timeout);
  Mission leg = open_water();
  leg.targets[0].timeout = 5.0;
  const Flown f = fly(leg, "los_pid");
  EXPECT_EQ(f.result.summary.status, EpisodeStatus::timeout);
  EXPECT_NEAR(f.result.summary.sim_time, 5.1, 1e-9);
}

TEST(Episode, ADivergingSimulationEndsTheEpisodeNotTheProgram) {
  Mission m = open_water();
  m.ocean.disturbance_sigma << 0, 0, 0, 0, 5000;
  EXPECT_EQ(fly(m, "los_pid").result.summary.status, EpisodeStatus::diverged);
}

class Throwing final : public controllers::Controller {
 public:
  void reset(const controllers::MissionContext&) override {}
  sim::ActuatorCommand act(const controllers::Perception& p) override {
    if (p.step == 3) throw std::runtime_error("boom");
    return {4, 0, 0};
  }
};

TEST(Episode, AThrowingControllerEndsWithControllerError) {
  Throwing c;
  const Mission m = open_water();
  const EpisodeResult r =
      run_episode(m, c, std::make_shared<const sim::Remus100>(), maps::WorldMap(m.world));
  EXPECT_EQ(r.summary.status, EpisodeStatus::controller_error);
  EXPECT_NE(r.summary.detail.find("boom"), std::string::npos);
  EXPECT_EQ(r.summary.steps, 3);
}

// A controller throwing what is not a std::exception (a plugin's int, say) ends the same way.
class ThrowingAnything : public controllers::Controller {
 public:
  void reset(const controllers::MissionContext&) override {}
  sim::ActuatorCommand act(const controllers::Perception& p) override {
    if (p.step == 2) throw 42;
    return {4, 0, 0};
  }
  std::string episode_note() const override { throw 43; }
};

TEST(Episode, AControllerThrowingAnythingEndsWithControllerError) {
  ThrowingAnything c;
  const Mission m = open_water();
  const EpisodeResult r =
      run_episode(m, c, std::make_shared<const sim::Remus100>(), maps::WorldMap(m.world));
  EXPECT_EQ(r.summary.status, EpisodeStatus::controller_error);
  EXPECT_EQ(r.summary.detail, "act() threw something that is not a std::exception");
  EXPECT_EQ(r.summary.steps, 2);
  EXPECT_EQ(r.summary.controller_note,
            "episode_note() threw something that is not a std::exception");
}

const char* kSuite = R"(
suite: tiny
episodes: 20
seed: 5
template:
  world: {bounds: {min: [-35, -35, -35], max: [35, 35, 35]}, resolution: 0.25}
  limits: {max_steps: 800}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180]}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20}
  static_spheres: {count: 3, on_path: 2, radius: [2, 4]}
  moving_spheres: {count: 3, across_path: 2, radius: [2, 4], speed: [0.3, 1.2]}
)";

TEST(Suite, MissionsAreReproducibleIndependentAndPlacedAsAsked) {
  const ScenarioFamily f = parse_suite(kSuite, "tiny.yaml");
  EXPECT_EQ(f.episodes, 20);
  const Mission a = generate_mission(f, 7), b = generate_mission(f, 7), c = generate_mission(f, 8);
  EXPECT_EQ(a.targets[0].target.position, b.targets[0].target.position);
  EXPECT_NE(a.targets[0].target.position, c.targets[0].target.position);
  EXPECT_EQ(a.world.shapes.size(), 3u);
  EXPECT_EQ(a.world.moving.size(), 3u);
  EXPECT_GE((a.targets[0].target.position - a.start.position).norm(), 20.0);
  // Two spheres on the line: most missions have their straight line blocked.
  EXPECT_GE(count_blocked_lines(f), 17);
  for (int i = 0; i < f.episodes; ++i) {
    const Mission m = generate_mission(f, i);
    const maps::WorldMap world(m.world);
    EXPECT_NO_THROW(check_mission_geometry(m, world, sim::Remus100Parameters{})) << i;
  }
}

// How far the nearest moving sphere begins (t = 0) beyond keep_clear + 1 m of the start.
double start_margin(const Mission& m, double keep_clear) {
  double worst = 1e9;
  for (const maps::MovingSphere& s : m.world.moving)
    worst = std::min(
        worst, (s.motion->position(0.0) - m.start.position).norm() - s.radius - keep_clear - 1);
  return worst;
}

// Without start_clear, a moving sphere's phase may begin it near the start (some of the paper's
// benchmark tasks began in contact); with it, every one begins as far off as static spheres
// are placed, and the tasks that were clear anyway stay the same.
TEST(Suite, StartClearKeepsMovingSpheresOffTheStartAtTimeZero) {
  const ScenarioFamily old = load_suite(AUVNAV_EXAMPLES_DIR "/suites/validation_dynamic.yaml");
  ASSERT_FALSE(old.moving_start_clear);
  ScenarioFamily clear = old;
  clear.moving_start_clear = true;
  int crowded = 0;
  for (int i = 0; i < 300; ++i) {
    const Mission before = generate_mission(old, i), after = generate_mission(clear, i);
    ASSERT_EQ(after.world.moving.size(), 3u) << i;
    EXPECT_GE(start_margin(after, clear.keep_clear), 0.0) << i;
    if (start_margin(before, old.keep_clear) < 0) {
      ++crowded;
    } else {
      for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(before.world.moving[k].motion->position(0.0),
                  after.world.moving[k].motion->position(0.0))
            << i;
    }
  }
  EXPECT_GT(crowded, 3);  // about 4 % of tasks
  // Near the start is allowed without start_clear, on the hull never: every task can begin (task
  // 297 of train_worlds began with a sphere on the hull, and no source could fly it).
  for (int i = 0; i < 300; ++i) {
    const Mission m = generate_mission(old, i);
    EXPECT_NO_THROW(check_mission_geometry(m, maps::WorldMap(m.world), sim::Remus100Parameters{}))
        << i;
  }
  const Mission task297 =
      generate_mission(load_suite(AUVNAV_EXAMPLES_DIR "/suites/train_worlds.yaml"), 297);
  EXPECT_NO_THROW(
      check_mission_geometry(task297, maps::WorldMap(task297.world), sim::Remus100Parameters{}));
  for (const char* benchmark : {"dynamic100", "currents", "disturbances", "multi_target"})
    EXPECT_TRUE(load_suite(std::string(AUVNAV_EXAMPLES_DIR "/suites/") + benchmark + ".yaml")
                    .moving_start_clear)
        << benchmark;
  try {
    const std::string text =
        "suite: x\ngenerate:\n  moving_spheres: {count: 1, start_clear: maybe}\n";
    parse_suite(text, "s.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_TRUE(mentions(e.problems(), "start_clear")) << e.what();
    EXPECT_TRUE(mentions(e.problems(), "expected true or false")) << e.what();
  }
}

TEST(Suite, BadSuitesAreRefusedWithTheKey) {
  try {
    parse_suite("suite: x\nepisodes: 0\ngenerate: {targets: {count: 1}}\n", "s.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_TRUE(mentions(e.problems(), "episodes: 0 is out of range"));
  }
  // Settings no generator can meet were generated anyway (legs of 16 m for 1000 m asked).
  try {
    parse_suite(
        "suite: x\nepisodes: 2\ngenerate:\n  start: {position: [0, 0, 0]}\n"
        "  targets: {count: 2, min: [-30, -30, -10], max: [30, 30, 10], "
        "min_leg_length: 1000}\n"
        "  static_spheres: {count: 3, on_path: 9}\n"
        "  moving_spheres: {count: 1, across_path: 2}\n",
        "s.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_TRUE(mentions(e.problems(),
                         "min_leg_length: 1000 m cannot be met: no two points of "
                         "the legs are farther apart than 43.589 m"));
    EXPECT_TRUE(mentions(e.problems(), "static_spheres.on_path: more on the path than count (3)"));
    EXPECT_TRUE(mentions(e.problems(), "across_path: more across the path than count (1)"));
  }
  try {
    parse_suite(
        "suite: x\nepisodes: 2\ngenerate: {targets: {count: 1, min: [5, 0, 0], "
        "max: [-5, 10, 10]}}\n",
        "s.yaml");
    FAIL();
  } catch (const MissionError& e) {
    EXPECT_TRUE(mentions(e.problems(), "min must not exceed max on any axis"));
  }
}

// A folder of suite files for the mix tests: two small generator suites, alpha (one target,
// spheres) and beta (two targets, no moving spheres), and the mix files each test writes.
class MixFolder {
 public:
  MixFolder()
      : dir_(std::filesystem::temp_directory_path() /
             ("auvnav_mix_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    write("alpha.yaml", R"(
suite: alpha
episodes: 10
seed: 5
template:
  world: {bounds: {min: [-35, -35, -35], max: [35, 35, 35]}, resolution: 0.5}
  limits: {max_steps: 300}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180]}
  targets: {count: 1, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 20}
  static_spheres: {count: 2, on_path: 1, radius: [2, 3]}
  moving_spheres: {count: 1, across_path: 1, radius: [2, 3], speed: [0.3, 1.0]}
)");
    write("beta.yaml", R"(
suite: beta
episodes: 10
seed: 9
template:
  world: {bounds: {min: [-35, -35, -35], max: [35, 35, 35]}, resolution: 0.5}
  limits: {max_steps: 400}
generate:
  start: {position: [0, 0, 0], heading_deg: [-180, 180]}
  targets: {count: 2, min: [-30, -30, -30], max: [30, 30, 30], min_leg_length: 15}
  static_spheres: {count: 4, on_path: 2, radius: [2, 3]}
)");
  }
  ~MixFolder() { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

std::vector<std::string> suite_problems(const std::string& path) {
  try {
    load_suite(path);
  } catch (const MissionError& e) {
    return e.problems();
  }
  return {};
}

std::string joined(const std::vector<std::string>& problems) {
  std::string out;
  for (const std::string& p : problems)
    out += p + "\n";
  return out;
}

// The documented contract: task k of a mix of n is task k / n of member k % n, drawn with seed
// mix_seed(mix seed, k % n) in place of the member's own, and named after the member.
TEST(Suite, MixTakesTaskKFromMemberKModN) {
  const MixFolder folder;
  const ScenarioFamily mix = load_suite(folder.write(
      "both.yaml", "suite: both\nepisodes: 8\nseed: 77\nmix: [alpha.yaml, beta.yaml]\n"));
  EXPECT_EQ(mix.name, "both");
  EXPECT_EQ(mix.episodes, 8);
  EXPECT_EQ(mix.seed, 77u);
  ASSERT_EQ(mix.mix.size(), 2u);
  const std::vector<ScenarioFamily> members{load_suite(folder.path("alpha.yaml")),
                                            load_suite(folder.path("beta.yaml"))};
  for (int k = 0; k < 8; ++k) {
    const Mission m = generate_mission(mix, k);
    const ScenarioFamily& own = members[static_cast<std::size_t>(k % 2)];
    ScenarioFamily reseeded = own;
    reseeded.seed = sim::mix_seed(77, static_cast<std::uint64_t>(k % 2));
    const Mission want = generate_mission(reseeded, k / 2);
    ASSERT_EQ(m.targets.size(), k % 2 == 0 ? 1u : 2u) << k;
    ASSERT_EQ(m.targets.size(), want.targets.size()) << k;
    for (std::size_t t = 0; t < m.targets.size(); ++t)
      EXPECT_EQ(m.targets[t].target.position, want.targets[t].target.position) << k;
    EXPECT_EQ(m.world.shapes.size(), want.world.shapes.size()) << k;
    EXPECT_EQ(m.world.shapes.size(), k % 2 == 0 ? 2u : 4u) << k;
    EXPECT_EQ(m.world.moving.size(), k % 2 == 0 ? 1u : 0u) << k;
    EXPECT_EQ(m.start.heading, want.start.heading) << k;
    EXPECT_EQ(m.limits.max_steps, k % 2 == 0 ? 300 : 400) << k;  // the member's own limits
    EXPECT_NE(m.name.find(own.name), std::string::npos) << m.name;
    EXPECT_NE(m.name.find("both"), std::string::npos) << m.name;
    // The member's own seed is not used: the mix holds new tasks of its families.
    EXPECT_NE(m.targets[0].target.position, generate_mission(own, k / 2).targets[0].target.position)
        << k;
    // Reproducible, task by task.
    EXPECT_EQ(generate_mission(mix, k).targets[0].target.position, m.targets[0].target.position);
  }
  EXPECT_NE(generate_mission(mix, 0).name, generate_mission(mix, 2).name);
  // A task of a mix is flown alone by the source it carries, SUITE.yaml#K.
  const Mission five = generate_mission(mix, 5);
  EXPECT_EQ(five.source, folder.path("both.yaml") + "#5");
  const Mission alone = load_mission_or_task(five.source);
  EXPECT_EQ(alone.name, five.name);
  ASSERT_EQ(alone.targets.size(), 2u);
  EXPECT_EQ(alone.targets[1].target.position, five.targets[1].target.position);
}

TEST(Suite, AMixOfMixesAMissingMemberAndAMixThatGeneratesAreRefused) {
  const MixFolder folder;
  folder.write("inner.yaml", "suite: inner\nepisodes: 4\nmix: [alpha.yaml, beta.yaml]\n");
  const std::vector<std::string> nested = suite_problems(
      folder.write("outer.yaml", "suite: outer\nepisodes: 4\nmix: [alpha.yaml, inner.yaml]\n"));
  ASSERT_FALSE(nested.empty());
  EXPECT_TRUE(mentions(nested, "mix[1]")) << joined(nested);
  EXPECT_TRUE(mentions(nested, "is itself a mix")) << joined(nested);
  const std::vector<std::string> missing = suite_problems(
      folder.write("gap.yaml", "suite: gap\nepisodes: 4\nmix: [alpha.yaml, nowhere.yaml]\n"));
  ASSERT_FALSE(missing.empty());
  EXPECT_TRUE(mentions(missing, "nowhere.yaml")) << joined(missing);
  EXPECT_TRUE(mentions(missing, "mix[1]")) << joined(missing);
  const std::vector<std::string> generating = suite_problems(folder.write(
      "gen.yaml", "suite: gen\nepisodes: 4\nmix: [alpha.yaml]\ngenerate: {targets: {count: 1}}\n"));
  EXPECT_TRUE(mentions(generating, "generate")) << joined(generating);
  EXPECT_TRUE(mentions(generating, "mix")) << joined(generating);
  const std::vector<std::string> empty =
      suite_problems(folder.write("empty.yaml", "suite: empty\nepisodes: 4\nmix: []\n"));
  EXPECT_TRUE(mentions(empty, "expected a list of suite files")) << joined(empty);
  // A good mix read after the refusals is read whole (the refusals left nothing behind).
  const ScenarioFamily ok =
      load_suite(folder.write("ok.yaml", "suite: ok\nepisodes: 4\nmix: [beta.yaml, alpha.yaml]\n"));
  ASSERT_EQ(ok.mix.size(), 2u);
  EXPECT_EQ(ok.mix[0].name, "beta");
}

}  // namespace
}  // namespace auvnav::missions

namespace auvnav::missions {
namespace {

bool same_outcome(const EpisodeSummary& a, const EpisodeSummary& b) {
  return a.status == b.status && a.steps == b.steps && a.path_length == b.path_length &&
         a.min_clearance == b.min_clearance && a.targets_reached == b.targets_reached;
}

// Ten controllers with long specs (scripts/main.sh's, and a model given by a long path) still
// fit a 120-column terminal: each has a label (A, B, ...) that the paired view's columns use, a
// name shortened where it would not fit, and a legend giving every label's full spec.
TEST(Compare, TheTablesOfTenLongNamesFit120ColumnsWithALegend) {
  std::vector<std::string> names = {
      "pid_apf",
      "sac",
      "cql",
      "select:model=models/cql_heads",
      "select:model=models/cql_heads_seed2",
      "iql",
      "select",
      "select:model=/home/someone/experiments/2024/models/offline_select_seed7",
      "ompl_los",
      "los_pid"};
  std::vector<ControllerStats> stats(names.size());
  std::vector<std::vector<int>> paired(names.size(), std::vector<int>(names.size(), 0));
  for (std::size_t k = 0; k < names.size(); ++k) {
    stats[k].controller = names[k];
    stats[k].episodes = 1000;
    paired[k][(k + 1) % names.size()] = static_cast<int>(100 * k + 7);
  }
  const std::string table = comparison_table(stats, paired, names);
  std::istringstream all(table);
  std::string line;
  while (std::getline(all, line))
    EXPECT_LE(line.size(), 120u) << line;
  const std::string labels = "ABCDEFGHIJ";
  // The statistics: each row starts with its label; names that fit are whole.
  std::istringstream first(table);
  std::getline(first, line);  // the header
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::getline(first, line);
    EXPECT_EQ(line.substr(0, 3), std::string(1, labels[k]) + "  ") << line;
    if (names[k].size() < 30) {
      EXPECT_NE(line.find(" " + names[k] + " "), std::string::npos) << line;
    }
  }
  // The paired view: columns by label, rows by label (then the name, maybe shortened).
  const std::string view = table.substr(table.find("paired:"));
  std::istringstream lines(view);
  std::getline(lines, line);  // the caption
  std::getline(lines, line);  // the column labels
  std::istringstream columns(line);
  const std::vector<std::string> heads{std::istream_iterator<std::string>(columns),
                                       std::istream_iterator<std::string>()};
  ASSERT_EQ(heads.size(), names.size()) << line;
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(heads[k], std::string(1, labels[k]));
  for (std::size_t row = 0; row < names.size(); ++row) {
    ASSERT_TRUE(std::getline(lines, line));
    std::istringstream cells(line);
    std::string label, name;
    cells >> label >> name;
    EXPECT_EQ(label, std::string(1, labels[row])) << line;
    std::vector<int> values{std::istream_iterator<int>(cells), std::istream_iterator<int>()};
    ASSERT_EQ(values.size(), names.size()) << line;
    EXPECT_EQ(values[(row + 1) % names.size()], 100 * static_cast<int>(row) + 7) << line;
  }
  // The legend: every label with its full spec.
  const std::string legend = view.substr(view.find("legend: "));
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_NE(legend.find(std::string(1, labels[k]) + " = " + names[k]), std::string::npos)
        << names[k] << "\n"
        << legend;
}

TEST(Compare, ParallelAndShardedRunsEqualTheSerialRun) {
  const ScenarioFamily f = parse_suite(kSuite, "tiny.yaml");
  controllers::Registry r;
  controllers::register_builtin_controllers(r);
  auto make = [&](const std::string& name) { return r.create(name, {}); };
  CompareSettings s;
  s.controllers = {"pid_apf", "los_pid"};
  s.episodes = 12;
  s.threads = 1;
  s.progress = false;
  const auto serial = run_comparison(f, s, make);
  s.threads = 3;
  const auto parallel = run_comparison(f, s, make);
  ASSERT_EQ(serial.size(), 24u);
  ASSERT_EQ(parallel.size(), serial.size());
  for (std::size_t i = 0; i < serial.size(); ++i) {
    EXPECT_EQ(serial[i].task, parallel[i].task);
    EXPECT_TRUE(same_outcome(serial[i].summary, parallel[i].summary)) << i;
  }
  std::vector<EpisodeRecord> merged;
  for (int k = 0; k < 3; ++k) {
    s.shard = {k, 3};
    const auto part = run_comparison(f, s, make);
    merged.insert(merged.end(), part.begin(), part.end());
  }
  ASSERT_EQ(merged.size(), serial.size());
  for (const EpisodeRecord& m : merged) {
    const auto it = std::find_if(serial.begin(), serial.end(), [&](const EpisodeRecord& x) {
      return x.task == m.task && x.controller == m.controller;
    });
    ASSERT_NE(it, serial.end());
    EXPECT_TRUE(same_outcome(it->summary, m.summary));
  }
  const auto stats = summarize(serial, s.controllers);
  EXPECT_EQ(stats[0].episodes, 12);
  EXPECT_LE(stats[0].success_ci_low, stats[0].success_rate);
  EXPECT_GE(stats[0].success_ci_high, stats[0].success_rate);
  const auto wins = paired_wins(serial, s.controllers);
  EXPECT_EQ(wins[0][0], 0);
  EXPECT_EQ(stats[0].successes - wins[0][1], stats[1].successes - wins[1][0]);  // both succeeded
}

// Shards 0/2 and 1/2 of a comparison of 10 tasks x {pid_apf, los_pid}, written as compare writes
// them (no flight: made-up summaries), for the merge tests to edit.
class ShardFolders {
 public:
  ShardFolders()
      : dir_(std::filesystem::temp_directory_path() /
             ("auvnav_merge_" + std::to_string(::getpid()) + "_" +
              ::testing::UnitTest::GetInstance()->current_test_info()->name())) {
    std::filesystem::remove_all(dir_);
    for (int k = 0; k < 2; ++k) {
      std::vector<EpisodeRecord> records;
      for (int task = k; task < 10; task += 2) {
        for (const std::string& c : controllers_) {
          EpisodeRecord r;
          r.task = task;
          r.controller = c;
          r.summary.status = task % 3 ? EpisodeStatus::success : EpisodeStatus::collision;
          r.summary.target_count = 2;
          r.summary.targets_reached = task % 3 ? 2 : 1;
          // No obstacle at all in task 4: an infinite clearance, which the file holds as inf.
          r.summary.min_clearance = task == 4 ? std::numeric_limits<double>::infinity() : 1.5;
          r.summary.path_length = 40.0 + task, r.summary.straight_line = 35.0;
          r.summary.steps = 300 + task, r.summary.sim_time = 30.0 + 0.1 * task;
          r.summary.controller_seconds = 0.01;
          records.push_back(r);
        }
      }
      write_comparison(shard(k), records, controllers_,
                       {{"suite", "tiny.yaml"},
                        {"seed", 1},
                        {"episodes", 10},
                        {"shard", std::to_string(k) + "/2"}});
    }
  }
  ~ShardFolders() { std::filesystem::remove_all(dir_); }
  std::string shard(int k) const { return (dir_ / ("s" + std::to_string(k))).string(); }
  const std::vector<std::string>& controllers() const { return controllers_; }

  // A copy of shard 1 with cell `column` (0-based) of line `line` (1-based) of its episodes.csv
  // replaced by `text` (column -1: the whole line).
  std::string edited(int line, int column, const std::string& text) const {
    const std::filesystem::path to = dir_ / ("edit" + std::to_string(edits_++));
    std::filesystem::copy(shard(1), to);
    std::ifstream in(to / "episodes.csv");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);)
      lines.push_back(l);
    std::string& l = lines.at(static_cast<std::size_t>(line - 1));
    if (column < 0) {
      l = text;
    } else {
      std::size_t from = 0;
      for (int c = 0; c < column; ++c)
        from = l.find(',', from) + 1;
      l.replace(from, l.find(',', from) - from, text);
    }
    std::ofstream out(to / "episodes.csv");
    for (const std::string& x : lines)
      out << x << '\n';
    return to.string();
  }

  // The message of merging shard 0 with `other`.
  std::string merge_error(const std::string& other) const {
    std::vector<std::string> names;
    nlohmann::json about;
    return auvnav::test_support::error_of([&] {
      merge_comparisons({shard(0), other}, names, about);
    });
  }

 private:
  std::filesystem::path dir_;
  std::vector<std::string> controllers_{"pid_apf", "los_pid"};
  mutable int edits_ = 0;
};

TEST(Compare, MergedShardsReadBackAsWritten) {
  const ShardFolders f;
  std::vector<std::string> names;
  nlohmann::json about;
  const auto all = merge_comparisons({f.shard(1), f.shard(0)}, names, about);
  ASSERT_EQ(all.size(), 20u);
  EXPECT_EQ(names, f.controllers());
  for (std::size_t i = 0; i < all.size(); ++i) {
    EXPECT_EQ(all[i].task, static_cast<int>(i / 2));
    EXPECT_EQ(all[i].controller, f.controllers()[i % 2]);
  }
  EXPECT_EQ(all[8].summary.min_clearance, std::numeric_limits<double>::infinity());  // task 4
  EXPECT_EQ(all[8].summary.steps, 304);
}

// An edited row of a shard's episodes.csv (a task of another shard or beyond the comparison, a
// controller it did not fly, a number that is not one) is refused naming the file, the line and
// the column, and what the column holds; nothing of it reaches the merged tables.
TEST(Compare, MergeRefusesARowItsSummaryDoesNotAllowByFileLineAndColumn) {
  const ShardFolders f;
  // Line 2 is task 1 of pid_apf, line 3 task 1 of los_pid, line 4 task 3 of pid_apf.
  const auto at = [&](const std::string& dir, int line, int column, const std::string& name) {
    return dir + "/episodes.csv:" + std::to_string(line) + ": column " + std::to_string(column) +
           " (" + name + "): ";
  };
  const std::string tasks =
      "expected a task of this comparison: 0 to 9 with task % 2 == 1 (summary.json: 10 tasks, "
      "shard 1/2)";
  struct Case {
    int line, column;
    std::string text, name, expected;
  };
  const std::vector<Case> cases{
      {3, 0, "99", "task", "'99', " + tasks},
      {3, 0, "4", "task", "'4', " + tasks},  // shard 0's
      {3, 0, "-1", "task", "'-1', " + tasks},
      {3, 0, "3abc", "task", "'3abc', " + tasks},
      {3, 0, "", "task", "'', " + tasks},
      {4, 1, "rrt_star", "controller",
       "'rrt_star', expected one of the comparison's controllers (pid_apf, los_pid, as its "
       "summary.json lists them)"},
      {2, 2, "running", "status",
       "'running', expected the status of a finished episode (success, collision, timeout, "
       "diverged, controller_error)"},
      {2, 3, "3", "targets_reached", "'3', expected a whole number from 0 to the row's 2 targets"},
      {2, 4, "two", "targets", "'two', expected a whole number of targets >= 1"},
      {2, 5, "nan", "min_clearance_m", "'nan', expected a number of metres (inf: nothing"},
      {2, 6, "NaN", "path_length_m", "'NaN', expected a finite number of metres >= 0"},
      {2, 6, "inf", "path_length_m", "'inf', expected a finite number of metres >= 0"},
      {2, 7, "-3", "straight_line_m", "'-3', expected a finite number of metres >= 0"},
      {2, 8, "x", "path_ratio", "'x', expected a finite ratio >= 0"},
      {2, 9, "301.5", "steps", "'301.5', expected a whole number of steps >= 0"},
      {2, 9, "99999999999", "steps", "'99999999999', expected a whole number of steps >= 0"},
      {2, 10, "30.1s", "sim_time_s", "'30.1s', expected a finite number of seconds >= 0"},
      {2, 11, " 5", "controller_us_per_step", "' 5', expected a finite number of microseconds"},
      {2, 12, "nan", "controller_s", "'nan', expected a finite number of seconds >= 0"},
  };
  for (const Case& c : cases) {
    const std::string dir = f.edited(c.line, c.column, c.text);
    EXPECT_PRED_FORMAT2(testing::IsSubstring, at(dir, c.line, c.column + 1, c.name) + c.expected,
                        f.merge_error(dir));
  }
  // A row cut short, one given twice, and a header that is not episodes.csv's.
  std::string dir = f.edited(5, -1, "3,los_pid,success,2,2,1.5");
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      dir + "/episodes.csv:5: 6 fields, expected 14 (task, controller, status",
                      f.merge_error(dir));
  std::ifstream in(f.shard(1) + "/episodes.csv");
  std::string header, second;
  std::getline(in, header);
  std::getline(in, second);
  dir = f.edited(5, -1, second);
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      dir +
                          "/episodes.csv:5: task 1 of pid_apf is also on line 2 (expected one "
                          "row each)",
                      f.merge_error(dir));
  dir = f.edited(1, -1, "task,controller,status,steps");
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      dir +
                          "/episodes.csv:1: expected the header of an auvnav compare "
                          "episodes.csv (task,controller,status,targets_reached,",
                      f.merge_error(dir));
  // summary.json's number of tasks, which the rows are checked against, must be one.
  dir = f.edited(2, 0, "1");  // unchanged
  {
    std::ifstream s(dir + "/summary.json");
    nlohmann::json j = nlohmann::json::parse(s);
    j["episodes"] = "10";
    std::ofstream(dir + "/summary.json") << j.dump();
  }
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      dir +
                          "/summary.json: episodes: expected the number of tasks compared, a "
                          "whole number >= 1, got \"10\"",
                      f.merge_error(dir));
}

}  // namespace
}  // namespace auvnav::missions
