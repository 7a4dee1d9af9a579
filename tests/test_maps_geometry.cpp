// Hull and obstacle geometry against hand-computed cases, and the moving obstacles' tracks.
#include <cmath>

#include <gtest/gtest.h>

#include <auvnav/maps/geometry.hpp>
#include <auvnav/maps/motion.hpp>

namespace auvnav::maps {
namespace {

constexpr double kHalfSegment = 0.8 - 0.095;  // REMUS: 1.6 m long, 0.19 m diameter

TEST(HullCapsule, LiesAlongTheBodyAxis) {
  const Capsule level = hull_capsule(Vec3(1, 2, 3), 0.0, 0.0, 1.6, 0.19);
  EXPECT_NEAR((level.b - Vec3(1 + kHalfSegment, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((level.a - Vec3(1 - kHalfSegment, 2, 3)).norm(), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(level.radius, 0.095);
  // Heading east, nose up 90 degrees would point at -z (up, in NED); at 30 degrees nose up:
  const Capsule climbing = hull_capsule(Vec3::Zero(), sim::deg_to_rad(30), sim::kPi / 2, 1.6, 0.19);
  EXPECT_NEAR(climbing.b.x(), 0.0, 1e-12);
  EXPECT_NEAR(climbing.b.y(), kHalfSegment * std::cos(sim::deg_to_rad(30)), 1e-12);
  EXPECT_NEAR(climbing.b.z(), -kHalfSegment * 0.5, 1e-12);
}

TEST(SignedDistance, SphereAheadOfTheNose) {
  const Capsule hull = hull_capsule(Vec3::Zero(), 0.0, 0.0, 1.6, 0.19);
  // Sphere of radius 2 centred 5 m ahead: gap = 5 - 0.8 - 2 = 2.2 m (the nose cap reaches 0.8 m).
  EXPECT_NEAR(signed_distance(hull, {Vec3(5, 0, 0), 2.0}), 2.2, 1e-12);
}

TEST(SignedDistance, SphereBesideTheHullAndTangentAndOverlapping) {
  const Capsule hull = hull_capsule(Vec3::Zero(), 0.0, 0.0, 1.6, 0.19);
  EXPECT_NEAR(signed_distance(hull, {Vec3(0.3, 3, 0), 1.0}), 3 - 0.095 - 1.0, 1e-12);
  EXPECT_NEAR(signed_distance(hull, {Vec3(0, 1.095, 0), 1.0}), 0.0, 1e-12);   // tangent
  EXPECT_NEAR(signed_distance(hull, {Vec3(0, 0, 0.5), 1.0}), -0.595, 1e-12);  // 0.595 m deep
}

TEST(SignedDistance, AttitudeTurnsTheHullAwayFromAnObstacle) {
  // An obstacle 1.5 m to starboard of the nose position: close when heading east, far when north.
  const Sphere s{Vec3(0, 1.5, 0), 0.5};
  const double heading_east =
      signed_distance(hull_capsule(Vec3::Zero(), 0, sim::kPi / 2, 1.6, 0.19), s);
  const double heading_north = signed_distance(hull_capsule(Vec3::Zero(), 0, 0, 1.6, 0.19), s);
  EXPECT_NEAR(heading_east, 1.5 - kHalfSegment - 0.095 - 0.5, 1e-12);
  EXPECT_NEAR(heading_north, 1.5 - 0.095 - 0.5, 1e-12);
}

TEST(BackAndForth, MovesTurnsAroundAndRepeats) {
  const BackAndForth m(Vec3(0, 0, 0), Vec3(10, 0, 0), 1.0, 0.0);
  EXPECT_NEAR(m.position(3.0).x(), 3.0, 1e-12);
  EXPECT_NEAR(m.velocity(3.0).x(), 1.0, 1e-12);
  EXPECT_NEAR(m.position(13.0).x(), 7.0, 1e-12);  // 10 out, 3 back
  EXPECT_NEAR(m.velocity(13.0).x(), -1.0, 1e-12);
  EXPECT_NEAR(m.position(23.0).x(), 3.0, 1e-12);  // period 20 s
  const BackAndForth half(Vec3(0, 0, 0), Vec3(10, 0, 0), 1.0, 0.5);
  EXPECT_NEAR(half.position(0.0).x(), 10.0, 1e-12);
}

TEST(BackAndForth, TurnsAroundWhereItWouldTouchTheWorkspaceWalls) {
  const Bounds box{Vec3(0, 0, 0), Vec3(30, 30, 30)};
  const BackAndForth m = back_and_forth_within(box, Vec3(10, 15, 15), Vec3(1, 0, 0), 2.0, 1.2, 0.0);
  EXPECT_NEAR(m.a().x(), 2.0, 1e-12);
  EXPECT_NEAR(m.b().x(), 28.0, 1e-12);
  for (double t = 0; t < 200; t += 0.1) {
    const Vec3 p = m.position(t);
    ASSERT_GE(p.x(), 2.0 - 1e-9);
    ASSERT_LE(p.x(), 28.0 + 1e-9);
  }
  const BackAndForth diagonal =
      back_and_forth_within(box, Vec3(15, 15, 15), Vec3(1, 2, 0), 3.0, 1.0, 0.0);
  EXPECT_NEAR(diagonal.b().y(), 27.0, 1e-12);  // y reaches its wall first
  EXPECT_NEAR(diagonal.a().y(), 3.0, 1e-12);
}

TEST(BackAndForth, BadTracksAreRefused) {
  EXPECT_THROW(BackAndForth(Vec3::Zero(), Vec3::Zero(), 1.0), std::invalid_argument);
  EXPECT_THROW(BackAndForth(Vec3::Zero(), Vec3(1, 0, 0), 0.0), std::invalid_argument);
  EXPECT_THROW(BackAndForth(Vec3::Zero(), Vec3(1, 0, 0), 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(BackAndForth(Vec3(NAN, 0, 0), Vec3(1, 0, 0), 1.0), std::invalid_argument);
  const Bounds box{Vec3(0, 0, 0), Vec3(30, 30, 30)};
  EXPECT_THROW(back_and_forth_within(box, Vec3(1, 15, 15), Vec3(1, 0, 0), 2.0, 1.0, 0.0),
               std::invalid_argument);  // the sphere pokes out of the workspace
}

}  // namespace
}  // namespace auvnav::maps
