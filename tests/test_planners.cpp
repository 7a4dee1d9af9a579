// OMPL planning on the world map: paths that avoid obstacles and respect the climb limit,
// statuses for expected failures, errors for misuse, determinism.
#include <cmath>

#include <gtest/gtest.h>

#include <auvnav/planners/planner.hpp>

namespace auvnav::planners {
namespace {

maps::WorldSpec wall_world() {
  maps::WorldSpec w;
  w.bounds = {Vec3(-30, -30, -30), Vec3(30, 30, 30)};
  w.resolution = 0.25;
  // A thin wall (0.3 m) across the direct line, with room to go round its ends.
  w.shapes.push_back(maps::Box{Vec3(0, 0, 0), Vec3(0.15, 15, 15), 0.0});
  return w;
}

void expect_flyable(const maps::WorldMap& world, const PlanResult& r, double margin,
                    double max_angle) {
  ASSERT_GE(r.waypoints.size(), 2u);
  for (std::size_t i = 1; i < r.waypoints.size(); ++i) {
    const Vec3 a = r.waypoints[i - 1], b = r.waypoints[i];
    const Vec3 d = b - a;
    EXPECT_LE(std::abs(d.z()), std::tan(max_angle) * std::hypot(d.x(), d.y()) + 1e-6)
        << "segment " << i;
    for (int k = 0; k <= 20; ++k) {
      const Vec3 p = a + d * (k / 20.0);
      ASSERT_TRUE(world.is_valid(p, planning_radius(margin) - 1e-6))
          << "segment " << i << " at " << p.transpose();
    }
  }
}

TEST(OmplPlanner, GoesAroundAThinWallAtTheMapsResolution) {
  const maps::WorldMap world(wall_world());
  OmplPlannerSettings s;
  auto planner = make_ompl_planner(world, s);
  const PlanResult r = planner->plan({Vec3(-10, 0, 0), Vec3(10, 0, 0), 2.0});
  ASSERT_EQ(r.status, PlanStatus::exact);
  expect_flyable(world, r, s.safety_margin, s.max_flight_path_angle);
  EXPECT_GT(r.length, 2 * std::hypot(10.0, 15.0 + planning_radius(1.0)) - 1.0);  // round an end
  EXPECT_LE(r.length, r.raw_length + 1e-9);                                      // simplified
  EXPECT_GT(r.min_clearance, planning_radius(1.0) - 1e-6);
  EXPECT_EQ(r.waypoints.front(), Vec3(-10, 0, 0));
  EXPECT_EQ(r.waypoints.back(), Vec3(10, 0, 0));
}

TEST(OmplPlanner, EveryNamedPlannerSolvesAnOpenScene) {
  maps::WorldSpec w = wall_world();
  w.shapes = {maps::Sphere{Vec3(0, 0, 0), 3.0}};
  const maps::WorldMap world(w);
  for (const std::string& name : ompl_planner_names()) {
    OmplPlannerSettings s;
    s.planner = name;
    s.stop_at_first_solution = true;
    // Each needs milliseconds alone; the seeded search finds the same path however loaded the
    // machine is (SameSeedSamePathForEveryPlanner), so only the budget could make this depend on
    // load: far more than needed, except for PRMstar, which grows its roadmap until the budget is
    // spent.
    const double budget = name == "PRMstar" ? 3.0 : 60.0;
    const PlanResult r =
        make_ompl_planner(world, s)->plan({Vec3(-15, 1, 2), Vec3(15, -1, 5), budget});
    EXPECT_EQ(r.status, PlanStatus::exact)
        << name << " after " << r.planning_time << " s of " << budget << " s";
    if (r.ok()) expect_flyable(world, r, s.safety_margin, s.max_flight_path_angle);
  }
}

TEST(OmplPlanner, ClimbsNoSteeperThanTheLimit) {
  maps::WorldSpec w = wall_world();
  w.shapes.clear();
  const maps::WorldMap world(w);
  OmplPlannerSettings s;
  s.max_flight_path_angle = 0.4;
  const PlanResult r = make_ompl_planner(world, s)->plan({Vec3(0, 0, 20), Vec3(3, 3, -20), 2.0});
  ASSERT_EQ(r.status, PlanStatus::exact);  // 40 m up over 4 m: the path has to wind
  expect_flyable(world, r, s.safety_margin, s.max_flight_path_angle);
  EXPECT_GT(r.length, 40.0 / std::sin(0.4) - 1.0);
}

TEST(OmplPlanner, ExpectedFailuresAreStatuses) {
  const maps::WorldMap world(wall_world());
  auto planner = make_ompl_planner(world, {});
  EXPECT_EQ(planner->plan({Vec3(0, 0, 0), Vec3(10, 0, 0), 1.0}).status, PlanStatus::invalid_start);
  EXPECT_EQ(planner->plan({Vec3(-10, 0, 0), Vec3(0.5, 0, 0), 1.0}).status,
            PlanStatus::invalid_goal);
  EXPECT_EQ(planner->plan({Vec3(-10, 0, 0), Vec3(50, 0, 0), 1.0}).status, PlanStatus::invalid_goal);
  EXPECT_EQ(planner->plan({Vec3(-10, 0, 0), Vec3(10, 0, 0), 0.0}).status,
            PlanStatus::invalid_request);
  EXPECT_EQ(planner->plan({Vec3(NAN, 0, 0), Vec3(10, 0, 0), 1.0}).status,
            PlanStatus::invalid_request);
  // A goal sealed inside a box: no path, and no silent straight line.
  maps::WorldSpec sealed = wall_world();
  sealed.shapes.clear();
  for (double side : {-1.0, 1.0}) {
    sealed.shapes.push_back(maps::Box{Vec3(10 + 4 * side, 0, 0), Vec3(0.2, 4.2, 4.2), 0});
    sealed.shapes.push_back(maps::Box{Vec3(10, 4 * side, 0), Vec3(4.2, 0.2, 4.2), 0});
    sealed.shapes.push_back(maps::Box{Vec3(10, 0, 4 * side), Vec3(4.2, 4.2, 0.2), 0});
  }
  const maps::WorldMap box(sealed);
  const PlanResult r = make_ompl_planner(box, {})->plan({Vec3(-10, 0, 0), Vec3(10, 0, 0), 0.3});
  EXPECT_NE(r.status, PlanStatus::exact);
}

// With a turning radius, a piece that no valid curve of it joins (it would leave the bounds or
// meet an obstacle) is flown as the checked straight segment: the plan counts those pieces and
// the sharpest turn at their ends, so that a path turning sharper than the radius is not taken
// for a flyable one.
TEST(OmplPlanner, CurvesThatDoNotFitAreCountedAsStraightPieces) {
  maps::WorldSpec w = wall_world();  // 60 m across
  w.shapes.clear();
  const maps::WorldMap world(w);
  const auto plan = [&](double radius, double heading) {
    OmplPlannerSettings s;
    s.turning_radius = radius;
    PlanRequest r{Vec3(-10, 0, 0), Vec3(10, 0, 0), 2.0, heading};
    return make_ompl_planner(world, s)->plan(r);
  };
  // Along the line, and turning round first on a 10 m circle: curves throughout.
  for (const double heading : {0.0, sim::kPi}) {
    const PlanResult r = plan(5.0, heading);
    ASSERT_EQ(r.status, PlanStatus::exact);
    EXPECT_EQ(r.straight_pieces, 0) << heading;
    EXPECT_EQ(r.sharpest_turn, 0.0) << heading;
  }
  // Due west as sim::wrap_angle gives it (pi, outside OMPL's [-pi, pi)) and unwrapped headings
  // aborted the process in OMPL's SO2 distance; they are the same directions as any other.
  for (const double heading : {sim::kPi, -sim::kPi, 1.5 * sim::kPi, -7.0, 20 * sim::kPi}) {
    const PlanResult r = plan(5.0, heading);
    EXPECT_EQ(r.status, PlanStatus::exact) << heading;
    EXPECT_EQ(r.straight_pieces, 0) << heading;
  }
  EXPECT_EQ(plan(5.0, NAN).status, PlanStatus::invalid_request);
  // Facing away with a 100 m circle in the 60 m box: no curve turns round, and the path starts
  // with a half turn on the spot.
  const PlanResult wide = plan(50.0, sim::kPi);
  EXPECT_EQ(wide.status, PlanStatus::exact);  // it reaches the goal, clear of everything
  EXPECT_GE(wide.straight_pieces, 1);
  EXPECT_NEAR(wide.sharpest_turn, sim::kPi, 0.05);
}

TEST(OmplPlanner, MisuseIsRefusedByName) {
  const maps::WorldMap world(wall_world());
  OmplPlannerSettings s;
  s.planner = "RRTStar";
  try {
    make_ompl_planner(world, s);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'RRTStar' (known: BITstar"),
              std::string::npos)
        << e.what();
  }
  OmplPlannerSettings p;
  p.parameters["rnage"] = "5";
  try {
    make_ompl_planner(world, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'rnage' (known: "), std::string::npos)
        << e.what();
  }
  // A Dubins radius of nanometres aborted the process inside OMPL.
  OmplPlannerSettings tiny;
  tiny.turning_radius = 5e-9;
  try {
    make_ompl_planner(world, tiny);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("turning_radius = 5e-09 m: expected 0 (straight "
                                         "segments) or 0.1 to 1000 m"),
              std::string::npos)
        << e.what();
  }
  OmplPlannerSettings ok;
  ok.parameters["range"] = "5";
  EXPECT_NO_THROW(make_ompl_planner(world, ok));
}

TEST(OmplPlanner, SameSeedSamePath) {
  const maps::WorldMap world(wall_world());
  const PlanRequest req{Vec3(-10, 0, 0), Vec3(10, 0, 0), 2.0};
  const PlanResult a = make_ompl_planner(world, {})->plan(req),
                   b = make_ompl_planner(world, {})->plan(req);
  EXPECT_EQ(a.waypoints, b.waypoints);
}

// OMPL's own generators take their seeds from one process-wide sequence, so a planner drawing
// from them would plan differently after other planners ran: each plan here follows another's.
TEST(OmplPlanner, SameSeedSamePathForEveryPlanner) {
  maps::WorldSpec w = wall_world();
  w.shapes = {maps::Sphere{Vec3(0, 0, 0), 3.0}};
  const maps::WorldMap world(w);
  const PlanRequest req{Vec3(-15, 1, 2), Vec3(15, -1, 5), 60.0};
  auto plan = [&](const std::string& name, std::uint64_t seed) {
    OmplPlannerSettings s;
    s.planner = name;
    s.seed = seed;
    s.stop_at_first_solution = true;
    return make_ompl_planner(world, s)->plan(req);
  };
  for (const std::string& name : ompl_planner_names()) {
    if (name == "PRMstar") continue;  // its roadmap grows for the whole budget: time decides
    const PlanResult first = plan(name, 7);
    for (const std::string& other : ompl_planner_names())
      if (other != "PRMstar") plan(other, 8);
    const PlanResult again = plan(name, 7);
    ASSERT_EQ(first.status, PlanStatus::exact) << name;
    EXPECT_EQ(first.waypoints, again.waypoints) << name;
  }
}

}  // namespace
}  // namespace auvnav::planners
