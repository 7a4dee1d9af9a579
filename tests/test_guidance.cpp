// LOS, PID and APF math on their own, against hand-computed values.
#include <cmath>

#include <gtest/gtest.h>

#include <auvnav/controllers/guidance.hpp>

namespace auvnav::controllers {
namespace {

using sim::kPi;

sim::VehicleState at(const Vec3& p, double yaw = 0.0, double u = 1.5, double v = 0.0) {
  sim::VehicleState s;
  s.position = p;
  s.yaw = yaw;
  s.velocity[0] = u;
  s.velocity[1] = v;
  return s;
}

TEST(Los, BearingElevationAndDistance) {
  const LosAngles a = los_angles(at(Vec3::Zero()), Vec3(10, 10, -5));
  EXPECT_NEAR(a.bearing, kPi / 4, 1e-12);
  EXPECT_NEAR(a.horizontal_distance, std::sqrt(200.0), 1e-12);
  // Eq. 32: theta_g = -atan((z_g - z) / horizontal): a shallower point (z_g < z) means climb.
  EXPECT_NEAR(a.elevation, std::atan(5.0 / std::sqrt(200.0)), 1e-12);
  EXPECT_NEAR(a.distance, 15.0, 1e-12);
}

TEST(Los, SideslipIsCompensatedSoTheCourseMeetsThePoint) {
  // Sliding to starboard at v = 0.15 (beta = atan(0.1)): the course is psi + beta, so the
  // heading that puts the course on a point due north is -beta.
  const sim::VehicleState s = at(Vec3::Zero(), 0.0, 1.5, 0.15);
  EXPECT_NEAR(sideslip(s), std::atan(0.1), 1e-12);
  const LosAngles a = los_angles(s, Vec3(100, 0, 0));
  EXPECT_NEAR(a.heading, -std::atan(0.1), 1e-12);
}

TEST(Los, GroundDriftFromACurrentIsCompensatedToo) {
  // Heading north at 1.5 m/s through the water, pushed east by 0.5 m/s: the course is
  // atan2(0.5, 1.5) to starboard of the heading; heading for a point due north must be minus that.
  const sim::VehicleState s = at(Vec3::Zero(), 0.0, 1.5, 0.0);
  const LosAngles a = los_angles(s, Vec3(100, 0, 0), Vec3(1.5, 0.5, 0.0));
  EXPECT_NEAR(a.heading, -std::atan2(0.5, 1.5), 1e-12);
}

TEST(Pid, ProportionalIntegralAndDerivativeOnMeasurement) {
  PidGains g{2.0, 0.5, 1.0, 10.0};
  PidState st;
  EXPECT_NEAR(pid(g, st, 1.0, 0.0, 0.1), 2.0 + 0.5 * 0.1, 1e-12);
  EXPECT_NEAR(pid(g, st, 1.0, 0.3, 0.1), 2.0 + 0.5 * 0.2 - 0.3, 1e-12);
}

TEST(Pid, AntiWindupCapsTheIntegralContribution) {
  PidGains g{0.0, 1.0, 0.0, 0.25};
  PidState st;
  double u = 0;
  for (int i = 0; i < 1000; ++i)
    u = pid(g, st, 1.0, 0.0, 0.1);
  EXPECT_NEAR(u, 0.25, 1e-12);
  u = pid(g, st, -1.0, 0.0, 0.1);  // unwinds at once instead of after 100 s
  EXPECT_NEAR(u, 0.15, 1e-12);
}

TEST(Apf, AttractionIsAUnitVectorTowardTheGoal) {
  const Vec3 f = apf_force(Vec3::Zero(), Vec3(3, 4, 0), {}, ApfSettings{});
  EXPECT_NEAR((f - Vec3(0.6, 0.8, 0)).norm(), 0.0, 1e-12);
}

TEST(Apf, RepulsionFollowsTheGradientOfEquation34) {
  ApfSettings s;
  s.vortex = 0.0;
  s.attraction = 0.0;
  s.goal_exponent = 0.0;
  // Obstacle of radius 2 at 5 m: surface distance 3, influence 8.
  const FieldObstacle o{Vec3(5, 0, 0), 2.0, Vec3::Zero()};
  const Vec3 f = apf_force(Vec3::Zero(), Vec3(100, 0, 0), {o}, s);
  const double dd = 3.1;
  const double expected = s.repulsion * 2.0 * (1.0 / dd - 1.0 / 8.0) / (dd * dd);
  EXPECT_NEAR(f.x(), -expected, 1e-12);  // pushes away from the obstacle
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Beyond the influence distance: nothing.
  const Vec3 far =
      apf_force(Vec3::Zero(), Vec3(100, 0, 0), {{Vec3(20, 0, 0), 2.0, Vec3::Zero()}}, s);
  EXPECT_EQ(far, Vec3::Zero());
}

TEST(Apf, VortexTurnsAroundAnObstacleStraightAhead) {
  // Goal directly behind the obstacle: pure attraction and repulsion cancel on the axis (the
  // classic local minimum); the tangential part gives a way round.
  const FieldObstacle o{Vec3(5, 0, 0), 2.0, Vec3::Zero()};
  const Vec3 f = apf_force(Vec3::Zero(), Vec3(10, 0, 0), {o}, ApfSettings{});
  EXPECT_GT(Vec3(f.y(), f.z(), 0).norm(), 0.1);
}

TEST(Apf, LocalPathGoesAroundTheObstacleAndKeepsTheClimbLimit) {
  const FieldObstacle o{Vec3(10, 0.5, 0), 3.0, Vec3::Zero()};
  PathSettings ps;
  ps.points = 30;
  ps.max_climb = 0.5;
  const std::vector<Vec3> path =
      apf_local_path(Vec3::Zero(), Vec3::UnitX(), Vec3(20, 0, -20), {o}, ApfSettings{}, ps);
  ASSERT_GT(path.size(), 10u);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_GT((path[i] - o.center).norm(), o.radius) << "point " << i;
    const Vec3 d = path[i] - path[i - 1];
    EXPECT_LE(std::abs(d.z()) / d.norm(), std::sin(0.5) + 1e-9);
  }
}

TEST(SteepTargetGuard, SpiralsWhileTheTargetIsTooSteepThenAimsAtIt) {
  SteepTargetGuard guard(0.7);
  const Vec3 above(2, 0, -20);  // 20 m up, 2 m away: far steeper than 40 degrees
  const Vec3 aim = guard.aim(at(Vec3::Zero()), above);
  EXPECT_TRUE(guard.spiralling());
  EXPECT_LT(aim.z(), 0.0);  // climbing
  EXPECT_NEAR((aim - Vec3::Zero()).head<2>().norm(), 10.0, 1e-9);
  EXPECT_EQ(guard.aim(at(Vec3(-40, 0, 0)), above), above);  // 42 m away: flyable again
  EXPECT_FALSE(guard.spiralling());
}

// Hand-computed: path (0,0,0) -> (10,0,0) -> (10,10,0), vehicle at (4,1,0): projection (4,0,0),
// cross-track 1 m, 5 m ahead along the path is (9,0,0); at (9.5,1,0) the aim turns the corner
// to (10, 4.5, 0); past the first segment's end (x = 11) the second segment is current.
TEST(PathFollowing, LookaheadAlongThePathAndAlongTrackSwitching) {
  const std::vector<Vec3> path{{0, 0, 0}, {10, 0, 0}, {10, 10, 0}};
  std::size_t segment = 0;
  PathFollowing f = follow_path(path, segment, 1, Vec3(4, 1, 0), 5.0);
  EXPECT_EQ(segment, 0u);
  EXPECT_NEAR(f.cross_track, 1.0, 1e-12);
  EXPECT_NEAR((f.aim - Vec3(9, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_FALSE(f.at_end);
  f = follow_path(path, segment, 1, Vec3(9.5, 1, 0), 5.0);
  EXPECT_EQ(segment, 0u);
  EXPECT_NEAR((f.aim - Vec3(10, 4.5, 0)).norm(), 0.0, 1e-12);
  f = follow_path(path, segment, 1, Vec3(11, 2, 0), 5.0);
  EXPECT_EQ(segment, 1u);  // the first waypoint was never captured, only passed
  EXPECT_NEAR(f.cross_track, 1.0, 1e-12);
  EXPECT_NEAR((f.aim - Vec3(10, 7, 0)).norm(), 0.0, 1e-12);
  // Never back: behind the second segment's start, the projection clamps to it.
  f = follow_path(path, segment, 1, Vec3(5, -1, 0), 5.0);
  EXPECT_EQ(segment, 1u);
  f = follow_path(path, segment, 1, Vec3(10, 8, 0), 5.0);
  EXPECT_TRUE(f.at_end);
  EXPECT_NEAR((f.aim - Vec3(10, 10, 0)).norm(), 0.0, 1e-12);
}

// A wall as a shape pushes along its face normal wherever the field is evaluated; as the
// paper's equivalent sphere it would push from one point.
TEST(Apf, AShapeObstaclePushesAlongItsSurfaceNormal) {
  const maps::Shape wall = maps::Box{Vec3(10, 0, 0), Vec3(0.5, 20, 20), 0.0};
  FieldObstacle o;
  o.shape = &wall;
  o.radius = 3.0;
  ApfSettings s;
  s.vortex = 0.0;
  s.attraction = 0.0;
  // 5 m off the face at y = 12: the push is straight back (-x), of eq. 34's size at d = 5.
  const Vec3 f = apf_force(Vec3(4.5, 12, 0), Vec3(20, 12, 0), {o}, s);
  const double dd = 5.1, excess = 1.0 / dd - 1.0 / s.influence;
  EXPECT_NEAR(f.x(), -s.repulsion * 3.0 * excess / (dd * dd) * 1.0, 1e-9);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  EXPECT_NEAR(f.z(), 0.0, 1e-12);
}

}  // namespace
}  // namespace auvnav::controllers
