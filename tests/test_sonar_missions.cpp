// The sonar in missions: the sonar block of mission and suite files, the scans the episode loop
// hands a controller (Perception::sonar), their seed, and trajectory.csv's sonar columns.
#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/results.hpp>
#include <auvnav/missions/scenario.hpp>

#include "mission_problems.hpp"

namespace auvnav::missions {
namespace {

// The vehicle at the origin heading north (+x) at a wall whose face is kWallFace ahead, in cells
// of kCell; the ocean draws currents and disturbances, so that any change to its draws shows.
constexpr double kWallFace = 10.0;
constexpr double kCell = 0.25;

std::string wall_mission(const std::string& sonar) {
  return R"(seed: 12
start: {position: [0, 0, 0], heading_deg: 0, speed: 1.0}
targets:
  - {position: [-15, 0, 0]}
world:
  bounds: {min: [-20, -30, -30], max: [30, 30, 30]}
  resolution: 0.25
  obstacles:
    - box: {center: [10.5, 0, 0], half_extents: [0.5, 30, 30]}
ocean: {current_sigma: [0.05, 0.05, 0.01], disturbance_sigma: [3, 3, 3, 0.6, 0.6]}
limits: {max_steps: 40}
)" + sonar;
}

// Flies on with a slow weave of the rudder and keeps every scan it is given; it never reads them,
// so the sonar must leave its flight as it was.
class Recorder final : public controllers::Controller {
 public:
  void reset(const controllers::MissionContext&) override {
    scans.clear();
    times.clear();
    without = 0;
  }
  sim::ActuatorCommand act(const controllers::Perception& p) override {
    if (p.sonar)
      scans.push_back(*p.sonar);
    else
      ++without;
    times.push_back(p.time);
    return {20.0, 0.0, 0.1 * std::sin(p.time)};
  }
  std::vector<maps::SonarScan> scans;
  std::vector<double> times;
  int without = 0;
};

EpisodeResult fly(const Mission& m, controllers::Controller& c) {
  return run_episode(m, c, std::make_shared<const sim::Remus100>(), maps::WorldMap(m.world));
}

// The beams about the sonar's axis with the default 16 x 8 fan: columns 7 and 8, rows 3 and 4.
const std::vector<std::size_t> kCentreBeams = {3 * 16 + 7, 3 * 16 + 8, 4 * 16 + 7, 4 * 16 + 8};

using test_support::problems_of;

// Whether a problem reads "bad.yaml:LINE:...: TEXT", LINE the line of `at` in `yaml`.
bool reported_at(const std::vector<std::string>& problems, const std::string& yaml,
                 const std::string& at, const std::string& text) {
  const auto before = yaml.substr(0, yaml.find(at));
  const std::string line =
      "bad.yaml:" + std::to_string(1 + std::count(before.begin(), before.end(), '\n')) + ":";
  for (const std::string& p : problems) {
    if (p.rfind(line, 0) == 0 && p.find(text) != std::string::npos) return true;
  }
  return false;
}

std::string all(const std::vector<std::string>& problems) {
  return ::testing::PrintToString(problems);
}

TEST(SonarFile, TheBlockSetsItsKeysAndLeavesTheRestAtTheDefaults) {
  const Mission m = parse_mission(
      wall_mission("sonar: {horizontal_beams: 9, vertical_fov_deg: 20, range_noise: 0}\n"),
      "m.yaml");
  ASSERT_TRUE(m.sonar.has_value());
  const maps::SonarSpec defaults;
  EXPECT_EQ(m.sonar->horizontal_beams, 9);
  EXPECT_EQ(m.sonar->vertical_beams, defaults.vertical_beams);
  EXPECT_EQ(m.sonar->horizontal_fov_deg, defaults.horizontal_fov_deg);
  EXPECT_EQ(m.sonar->vertical_fov_deg, 20.0);
  EXPECT_EQ(m.sonar->max_range, defaults.max_range);
  EXPECT_EQ(m.sonar->range_noise, 0.0);
  EXPECT_EQ(m.sonar->update_rate, defaults.update_rate);
  for (const char* block : {"sonar: default\n", "sonar: {}\n"}) {
    const Mission d = parse_mission(wall_mission(block), "m.yaml");
    ASSERT_TRUE(d.sonar.has_value()) << block;
    EXPECT_EQ(d.sonar->beam_count(), 16 * 8);
    EXPECT_EQ(d.sonar->max_range, 40.0);
    EXPECT_EQ(d.sonar->range_noise, 0.05);
  }
  EXPECT_FALSE(parse_mission(wall_mission(""), "m.yaml").sonar.has_value());
}

TEST(SonarFile, BadValuesAreRefusedWithFileLineAndKey) {
  const std::string yaml = wall_mission(R"(sonar:
  horizontal_beams: 0
  vertical_beams: 2.5
  max_range: -1
  update_rate: 0
  pings: 4
)");
  const auto p = problems_of(yaml);
  EXPECT_EQ(p.size(), 5u) << all(p);
  EXPECT_TRUE(reported_at(p, yaml, "horizontal_beams",
                          "sonar: horizontal_beams = 0, expected an integer in [1, 4096]"))
      << all(p);
  EXPECT_TRUE(reported_at(p, yaml, "vertical_beams",
                          "sonar.vertical_beams: expected a whole number of beams"))
      << all(p);
  EXPECT_TRUE(
      reported_at(p, yaml, "max_range", "sonar: max_range = -1, expected a finite range > 0 m"))
      << all(p);
  EXPECT_TRUE(
      reported_at(p, yaml, "update_rate", "sonar: update_rate = 0, expected a finite rate > 0 Hz"))
      << all(p);
  EXPECT_TRUE(reported_at(p, yaml, "pings", "sonar.pings: unknown key (expected one of: "))
      << all(p);

  // Beam counts each in range, too many together: reported at the block.
  const std::string many = wall_mission("sonar: {horizontal_beams: 100, vertical_beams: 100}\n");
  const auto q = problems_of(many);
  ASSERT_EQ(q.size(), 1u) << all(q);
  EXPECT_TRUE(reported_at(
      q, many,
      "sonar:", "sonar: horizontal_beams * vertical_beams = 10000, expected at most 4096 beams"))
      << all(q);
  EXPECT_TRUE(problems_of(wall_mission("sonar: {horizontal_beams: 512, vertical_beams: 8}\n"))
                  .empty());  // 4096 beams: the most

  const std::string word = wall_mission("sonar: yes\n");
  EXPECT_TRUE(
      reported_at(problems_of(word), word, "sonar:", "sonar: expected default or a mapping"))
      << all(problems_of(word));
}

TEST(SonarFile, TheExampleCarriesTheDefaultSonar) {
  const Mission m = load_mission(AUVNAV_EXAMPLES_DIR "/missions/wall_window_sonar.yaml");
  ASSERT_TRUE(m.sonar.has_value());
  EXPECT_EQ(m.sonar->beam_count(), maps::SonarSpec{}.beam_count());
  EXPECT_EQ(m.sonar->max_range, maps::SonarSpec{}.max_range);
}

TEST(SonarFile, ASuitesTemplateSonarGoesToEveryTask) {
  const ScenarioFamily f = parse_suite(
      "suite: s\nepisodes: 3\ntemplate:\n  sonar: {vertical_beams: 4}\n"
      "  limits: {max_steps: 100}\ngenerate: {targets: {count: 1}}\n",
      "s.yaml");
  for (int k = 0; k < f.episodes; ++k) {
    const Mission m = generate_mission(f, k);
    ASSERT_TRUE(m.sonar.has_value()) << k;
    EXPECT_EQ(m.sonar->vertical_beams, 4);
    EXPECT_EQ(m.sonar->horizontal_beams, 16);
    EXPECT_EQ(m.limits.max_steps, 100);
  }
  EXPECT_FALSE(generate_mission(parse_suite("suite: s\nepisodes: 1\ngenerate: {}\n", "s.yaml"), 0)
                   .sonar.has_value());
  try {
    parse_suite(
        "suite: s\nepisodes: 3\ntemplate:\n  sonar: {max_range: -1, pings: 4}\n"
        "generate: {targets: {count: 1}}\n",
        "s.yaml");
    FAIL();
  } catch (const MissionError& e) {
    // The lines are the suite file's own (line 4), not those of the template re-emitted.
    ASSERT_EQ(e.problems().size(), 2u) << e.what();
    EXPECT_EQ(e.problems()[0].rfind("s.yaml:4:", 0), 0u) << e.what();
    EXPECT_EQ(e.problems()[1].rfind("s.yaml:4:", 0), 0u) << e.what();
    EXPECT_NE(all(e.problems()).find("template.sonar: max_range = -1, expected"), std::string::npos)
        << e.what();
    EXPECT_NE(all(e.problems()).find("template.sonar.pings: unknown key"), std::string::npos)
        << e.what();
  }
}

// The first scan is taken at the start, before the first act(); with no noise its beams about
// the axis read the wall's distance along them, and every later scan the distance from where the
// vehicle is then.
TEST(SonarEpisode, TheControllerSeesTheWallAheadAtItsDistance) {
  const Mission m = parse_mission(wall_mission("sonar: {range_noise: 0}\n"), "wall.yaml");
  Recorder c;
  const EpisodeResult r = fly(m, c);
  EXPECT_EQ(r.summary.steps, 40) << r.summary.detail;
  EXPECT_EQ(c.without, 0);
  ASSERT_EQ(c.scans.size(), 40u);
  const maps::SonarScan& first = c.scans.front();
  EXPECT_EQ(first.time, 0.0);
  EXPECT_EQ(first.origin, m.start.position);
  ASSERT_EQ(first.ranges.size(), 128u);
  // Azimuth +-3.75 deg (half a column of 120 / 16 deg), elevation +-1.875 deg (30 / 8 / 2).
  const double axis = std::cos(sim::deg_to_rad(3.75)) * std::cos(sim::deg_to_rad(1.875));
  for (const std::size_t i : kCentreBeams) {
    EXPECT_TRUE(first.returned[i]) << i;
    EXPECT_NEAR(first.ranges[i], kWallFace / axis, kCell) << i;
  }
  for (std::size_t k = 0; k < c.scans.size(); ++k) {
    const maps::SonarScan& s = c.scans[k];
    EXPECT_EQ(s.time, c.times[k]);  // 10 Hz: a scan every 0.1 s step
    for (const std::size_t i : kCentreBeams) {
      const double along = (kWallFace - s.origin.x()) / s.directions[i].x();
      EXPECT_NEAR(s.ranges[i], along, kCell / s.directions[i].x()) << "step " << k << " beam " << i;
    }
  }
  EXPECT_LT(c.scans.back().origin.x(), kWallFace - 3.0);  // still short of the wall
  EXPECT_GT(c.scans.back().origin.x(), 2.0);              // but well on its way
}

TEST(SonarEpisode, ScansComeAtTheSonarsRate) {
  const Mission m = parse_mission(wall_mission("sonar: {update_rate: 4}\n"), "wall.yaml");
  Recorder c;
  fly(m, c);
  ASSERT_EQ(c.scans.size(), c.times.size());
  int scans = 0;
  for (std::size_t k = 0; k < c.scans.size(); ++k) {
    EXPECT_LE(c.scans[k].time, c.times[k]);
    EXPECT_LT(c.times[k] - c.scans[k].time, 0.25);
    scans += k == 0 || c.scans[k].time != c.scans[k - 1].time;
  }
  EXPECT_EQ(scans, 16);  // slots 0, 0.25, ..., 3.75 s within the 40 steps' 3.9 s
}

bool same_step(const StepRecord& a, const StepRecord& b) {
  const sim::VehicleState &x = a.state, &y = b.state;
  return x.position == y.position && x.pitch == y.pitch && x.yaw == y.yaw &&
         x.velocity == y.velocity && x.actuators.thrust == y.actuators.thrust &&
         x.actuators.stern_plane == y.actuators.stern_plane &&
         x.actuators.rudder == y.actuators.rudder && x.time == y.time &&
         a.requested.thrust == b.requested.thrust && a.requested.rudder == b.requested.rudder &&
         a.requested.stern_plane == b.requested.stern_plane && a.clearance == b.clearance &&
         a.target == b.target;
}

void expect_same_flight(const EpisodeResult& a, const EpisodeResult& b, const std::string& who) {
  ASSERT_EQ(a.trajectory.size(), b.trajectory.size()) << who;
  for (std::size_t k = 0; k < a.trajectory.size(); ++k)
    ASSERT_TRUE(same_step(a.trajectory[k], b.trajectory[k])) << who << ", step " << k;
  EXPECT_EQ(a.summary.status, b.summary.status) << who;
  EXPECT_EQ(a.summary.min_clearance, b.summary.min_clearance) << who;
  EXPECT_EQ(a.summary.path_length, b.summary.path_length) << who;
}

// The noise has its own stream of the episode's seed: the same seed draws the same scans, another
// seed others, and the vehicle (whose ocean draws from the same seed) flies exactly as without a
// sonar.
TEST(SonarEpisode, SameSeedSameScansAndTheFlightIsAsWithoutASonar) {
  const Mission with = parse_mission(wall_mission("sonar: {}\n"), "wall.yaml");
  const Mission without = parse_mission(wall_mission(""), "wall.yaml");
  Mission reseeded = with;
  reseeded.seed = 13;
  Recorder a, b, c, d;
  const EpisodeResult ra = fly(with, a), rb = fly(with, b), rc = fly(without, c);
  fly(reseeded, d);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  for (std::size_t k = 0; k < a.scans.size(); ++k)
    EXPECT_EQ(a.scans[k].ranges, b.scans[k].ranges) << k;
  EXPECT_EQ(ra.sonar_ranges, rb.sonar_ranges);
  EXPECT_NE(a.scans[0].ranges, d.scans[0].ranges);  // one pose, other noise
  EXPECT_EQ(c.without, rc.summary.steps);
  EXPECT_TRUE(c.scans.empty());
  EXPECT_EQ(rc.sonar_beams, 0);
  EXPECT_TRUE(rc.sonar_ranges.empty());
  expect_same_flight(ra, rc, "recorder");

  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  for (const char* name : {"pid_apf", "los_pid"}) {
    const EpisodeResult x = fly(with, *registry.create_from_spec(name));
    const EpisodeResult y = fly(without, *registry.create_from_spec(name));
    expect_same_flight(x, y, name);
  }
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string field; std::getline(in, field, ',');)
    out.push_back(field);
  return out;
}

// With a sonar each row goes on with sonar_0 ... sonar_127: the scan the controller acts on next,
// max_range where nothing returned. Without one the file is as it always was.
TEST(SonarEpisode, TrajectoryCsvHasTheSonarColumnsOnlyWithASonar) {
  const Mission with = parse_mission(wall_mission("sonar: {max_range: 12}\n"), "wall.yaml");
  const Mission without = parse_mission(wall_mission(""), "wall.yaml");
  Recorder a, c;
  const EpisodeResult ra = fly(with, a), rc = fly(without, c);
  const std::vector<std::string> rows = lines_of(trajectory_csv(ra));
  const std::vector<std::string> plain = lines_of(trajectory_csv(rc));
  ASSERT_EQ(rows.size(), plain.size());
  ASSERT_EQ(rows.size(), ra.trajectory.size() + 1);
  EXPECT_EQ(plain[0].find("sonar"), std::string::npos);
  EXPECT_EQ(plain[0].substr(plain[0].size() - 7), ",target");
  std::string header = plain[0];
  for (int i = 0; i < 128; ++i)
    header += ",sonar_" + std::to_string(i);
  EXPECT_EQ(rows[0], header);
  const std::size_t columns = fields_of(plain[0]).size();
  int no_returns = 0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    ASSERT_EQ(rows[k].rfind(plain[k] + ",", 0), 0u) << "row " << k;
    const std::vector<std::string> f = fields_of(rows[k]);
    ASSERT_EQ(f.size(), columns + 128) << "row " << k;
    if (k >= a.scans.size()) continue;  // the last row's scan was not acted on
    const maps::SonarScan& next = a.scans[k];
    for (std::size_t i = 0; i < 128; ++i) {
      EXPECT_EQ(std::stof(f[columns + i]), static_cast<float>(next.ranges[i]));
      if (!next.returned[i]) {
        EXPECT_EQ(f[columns + i], "12");
        ++no_returns;
      }
    }
  }
  EXPECT_GT(no_returns, 0);  // the fan's sides reach the wall beyond 12 m
}

}  // namespace
}  // namespace auvnav::missions
