// The world map against hand-computed geometry, OctoMap files, moving obstacles, and the FCL
// traps measured in FCL 0.7.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/world_map.hpp>

#include "error_of.hpp"

namespace auvnav::maps {
namespace {

namespace fs = std::filesystem;
using sim::kPi;

const Capsule kLevelHull = hull_capsule(Vec3::Zero(), 0.0, 0.0, 1.6, 0.19);  // along x, at origin

WorldSpec cube_world() {
  WorldSpec spec;
  spec.bounds = {Vec3(-15, -15, -15), Vec3(15, 15, 15)};
  spec.resolution = 0.25;
  return spec;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "auvnav_test_world_map";
  fs::create_directories(dir);
  return dir / name;
}

double occupied_volume(const octomap::OcTree& tree) {
  double v = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (tree.isNodeOccupied(*it)) v += std::pow(it.getSize(), 3);
  }
  return v;
}

TEST(WorldMap, SphereClearanceAndCollisionAreExact) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(5, 0, 0), 2.0});
  const WorldMap map(spec);
  EXPECT_NEAR(map.clearance(kLevelHull), 5 - 0.8 - 2.0, 1e-12);
  EXPECT_FALSE(map.in_collision(kLevelHull));
  // Nose 1 cm into the sphere.
  const Capsule touching = hull_capsule(Vec3(2.21, 0, 0), 0, 0, 1.6, 0.19);
  EXPECT_NEAR(map.clearance(touching), -0.01, 1e-12);
  EXPECT_TRUE(map.in_collision(touching));
}

TEST(WorldMap, BoxAndCylinderDistancesMatchHandGeometry) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Box{Vec3(0, 3, 0), Vec3(1, 1, 1), 0.0});  // face at y = 2
  WorldMap box_world(spec);
  EXPECT_NEAR(box_world.clearance(kLevelHull), 2.0 - 0.095, 1e-6);
  // Rotated 45 degrees: its nearest corner edge is at y = 3 - sqrt(2).
  spec.shapes[0] = Box{Vec3(0, 3, 0), Vec3(1, 1, 1), kPi / 4};
  EXPECT_NEAR(WorldMap(spec).clearance(kLevelHull), 3 - std::sqrt(2.0) - 0.095, 1e-4);  // GJK

  WorldSpec pipe = cube_world();
  pipe.shapes.push_back(Cylinder{Vec3(5, 0, 0), Vec3::UnitZ(), 1.0, 5.0});  // vertical pipe
  const WorldMap pipe_world(pipe);
  EXPECT_NEAR(pipe_world.clearance(kLevelHull), 5 - 1 - 0.8, 1e-6);
  // Heading east, the hull is beside the pipe: 5 - 1 - 0.095.
  EXPECT_NEAR(pipe_world.clearance(hull_capsule(Vec3::Zero(), 0, kPi / 2, 1.6, 0.19)),
              5 - 1 - 0.095, 1e-6);
  // Overlapping the box by 0.2 m: signed (negative) through FCL's EPA.
  const Capsule into_box = hull_capsule(Vec3(0, 2.105, 0), 0, 0, 1.6, 0.19);  // side at y = 2.2
  EXPECT_NEAR(box_world.clearance(into_box), -0.2, 1e-4);
  EXPECT_TRUE(box_world.in_collision(into_box));
}

TEST(WorldMap, RasterizedSphereKeepsItsVolumeWithinTheResolution) {
  WorldSpec spec = cube_world();
  const double r = 3.0, res = spec.resolution;
  spec.shapes.push_back(Sphere{Vec3(0.3, -0.2, 0.1), r});
  const WorldMap map(spec);
  const double exact = 4.0 / 3.0 * kPi * r * r * r;
  // Cells whose centre is inside lie between the spheres of radius r -+ sqrt(3)/2 res.
  const double h = std::sqrt(3.0) / 2.0 * res;
  const double v = occupied_volume(map.octree());
  EXPECT_GT(v, 4.0 / 3.0 * kPi * std::pow(r - h, 3));
  EXPECT_LT(v, 4.0 / 3.0 * kPi * std::pow(r + h, 3));
  EXPECT_NEAR(v, exact, 0.02 * exact);
}

// The static tree holds exactly the cells whose centre (OcTree::keyToCoord) lies inside a shape
// or on its surface, however it is built.
TEST(WorldMap, OccupiedCellsAreThoseWhoseCentreIsInAShape) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(-6, 4, 1), 2.2});
  spec.shapes.push_back(Box{Vec3(5, -5, 2), Vec3(1.5, 2.5, 1), 0.7});
  spec.shapes.push_back(
      Box{Vec3(0.125, 0.125, 0.125), Vec3(1, 1.5, 0.5), 0.0});  // faces on centres
  spec.shapes.push_back(Cylinder{Vec3(4, 6, -3), Vec3(1, 2, 2).normalized(), 1.2, 3});
  spec.shapes.push_back(Cylinder{Vec3(-5, -6, 0), Vec3::UnitZ(), 0.75, 4});
  // Its lowest point just below a cell face, which its float-rounded box puts on the face.
  spec.shapes.push_back(Sphere{Vec3(8.125, 8.125, 3.2499999999), 2.0});
  const WorldMap map(spec);
  const octomap::OcTree& tree = map.octree();
  std::size_t checked = 0, occupied = 0;
  for (const Shape& shape : spec.shapes) {
    const Bounds box = bounding_box(shape);
    const octomap::OcTreeKey k0 =
        tree.coordToKey(box.min.x() - 1, box.min.y() - 1, box.min.z() - 1);
    const octomap::OcTreeKey k1 =
        tree.coordToKey(box.max.x() + 1, box.max.y() + 1, box.max.z() + 1);
    for (unsigned i = k0[0]; i <= k1[0]; ++i)
      for (unsigned j = k0[1]; j <= k1[1]; ++j)
        for (unsigned k = k0[2]; k <= k1[2]; ++k) {
          const octomap::OcTreeKey key(static_cast<octomap::key_type>(i),
                                       static_cast<octomap::key_type>(j),
                                       static_cast<octomap::key_type>(k));
          const octomap::point3d c = tree.keyToCoord(key);
          const Vec3 centre(c.x(), c.y(), c.z());
          bool inside = false;
          for (const Shape& s : spec.shapes)
            inside = inside || signed_distance(s, centre) <= 0;
          const octomap::OcTreeNode* node = tree.search(key);
          ASSERT_EQ(node != nullptr && tree.isNodeOccupied(node), inside)
              << "cell at (" << c.x() << ", " << c.y() << ", " << c.z() << ")";
          ++checked;
          occupied += inside ? 1 : 0;
        }
  }
  EXPECT_GT(occupied, 5000u);
  EXPECT_GT(checked, 3 * occupied);
}

TEST(WorldMap, SavedMapRoundTripsThroughBtAndOtFiles) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(5, 0, 0), 2.0});
  spec.shapes.push_back(Box{Vec3(-5, 5, 0), Vec3(1, 2, 3), 0.3});
  const WorldMap original(spec);
  const std::size_t leaves = original.octree().getNumLeafNodes();
  for (const char* name : {"world.bt", "world.ot"}) {
    original.save(scratch(name));
    EXPECT_EQ(original.octree().getNumLeafNodes(), leaves);
    WorldSpec from_file = cube_world();
    from_file.map_files.push_back(scratch(name));
    const WorldMap loaded(from_file);
    EXPECT_TRUE(loaded.has_map_content());
    EXPECT_NEAR(occupied_volume(loaded.octree()), occupied_volume(original.octree()), 1e-9);
    // Map-only content: FCL finds the contact, the distance field the clearance (within a cell).
    EXPECT_TRUE(loaded.in_collision(hull_capsule(Vec3(2.5, 0, 0), 0, 0, 1.6, 0.19)));
    EXPECT_FALSE(loaded.in_collision(kLevelHull));
    EXPECT_NEAR(loaded.clearance(kLevelHull), original.clearance(kLevelHull), spec.resolution);
  }
}

TEST(WorldMap, MapOnlyObstacleIsFoundByTheNearestQuery) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(0, 6, 0), 1.5});
  WorldMap(spec).save(scratch("lonely.bt"));
  WorldSpec from_file = cube_world();
  from_file.map_files.push_back(scratch("lonely.bt"));
  const WorldMap map(from_file);
  const auto near = map.nearest(Vec3::Zero(), 2);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].source, NearbyObstacle::Source::map_cell);
  EXPECT_NEAR(near[0].distance, 6.0 - 1.5, spec.resolution);
  EXPECT_NEAR(near[0].bearing, kPi / 2, 0.05);  // due east
  EXPECT_NEAR(near[0].radius, 0.125, 1e-12);
}

TEST(WorldMap, NearestReportsAnglesSizesAndVelocities) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(10, 0, 0), 1.0});              // north, 9 m
  spec.shapes.push_back(Sphere{Vec3(0, 0, -4), 1.0});              // straight up (NED z < 0), 3 m
  spec.shapes.push_back(Box{Vec3(0, -6, 0), Vec3(0.5, 1, 1), 0});  // west, face at 5 m
  spec.moving.push_back(
      {1.5, std::make_shared<BackAndForth>(Vec3(-8, 4, 0), Vec3(8, 4, 0), 1.2, 0.0)});
  WorldMap map(spec);
  map.set_time(10.0 / 1.2);  // the moving sphere is at (2, 4, 0), heading north
  const auto near = map.nearest(Vec3::Zero(), 3);
  ASSERT_EQ(near.size(), 3u);
  EXPECT_EQ(near[0].source, NearbyObstacle::Source::moving);  // sqrt(20) - 1.5 = 2.97 m
  EXPECT_NEAR(near[0].distance, std::sqrt(20.0) - 1.5, 1e-9);
  EXPECT_NEAR(near[0].velocity.x(), 1.2, 1e-12);
  EXPECT_NEAR(near[0].bearing, std::atan2(4.0, 2.0), 1e-9);
  EXPECT_NEAR(near[0].elevation, 0.0, 1e-12);
  EXPECT_EQ(near[1].index, 1);  // the sphere overhead: 3 m
  EXPECT_NEAR(near[1].distance, 3.0, 1e-12);
  EXPECT_NEAR(near[1].elevation, kPi / 2, 1e-12);
  EXPECT_EQ(near[2].index, 2);  // the box, as its tangent sphere of radius 0.5
  EXPECT_NEAR(near[2].distance, 5.0, 1e-12);
  EXPECT_NEAR(near[2].radius, 0.5, 1e-12);
  EXPECT_NEAR((near[2].center - Vec3(0, -5.5, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(near[2].bearing, -kPi / 2, 1e-12);
}

// The nearest points on the obstacles themselves, worked out by hand: a wall's is on the wall,
// not on its equivalent sphere.
TEST(WorldMap, NearestGivesEachObstaclesOwnSurfacePoint) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(10, 0, 0), 1.0});                // surface at (9, 0, 0)
  spec.shapes.push_back(Box{Vec3(3, -6, 2), Vec3(0.5, 0.5, 4), 0});  // face y = -5.5, x 2.5-3.5
  spec.shapes.push_back(Cylinder{Vec3(0, 7, 0), Vec3::UnitZ(), 1.0, 8.0});  // side at y = 6
  spec.moving.push_back(
      {1.5, std::make_shared<BackAndForth>(Vec3(0, 0, 8), Vec3(0, 0, 9), 0.1, 0)});
  const WorldMap map(spec);
  const auto near = map.nearest(Vec3::Zero(), 4);
  ASSERT_EQ(near.size(), 4u);
  const auto find = [&](NearbyObstacle::Source source, int index) {
    for (const NearbyObstacle& o : near)
      if (o.source == source && o.index == index) return o.surface;
    ADD_FAILURE() << "no obstacle " << index;
    return Vec3(Vec3::Zero());
  };
  EXPECT_NEAR((find(NearbyObstacle::Source::shape, 0) - Vec3(9, 0, 0)).norm(), 0, 1e-12);
  // The box's nearest point: the corner region x = 2.5 of the face y = -5.5, at z = 0.
  EXPECT_NEAR((find(NearbyObstacle::Source::shape, 1) - Vec3(2.5, -5.5, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((find(NearbyObstacle::Source::shape, 2) - Vec3(0, 6, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((find(NearbyObstacle::Source::moving, 0) - Vec3(0, 0, 6.5)).norm(), 0, 1e-9);
  // A flat seabed 20 m down: straight below.
  WorldSpec bottom = cube_world();
  bottom.bounds = {Vec3(-30, -30, -30), Vec3(30, 30, 30)};
  bottom.seabed = Seabed{20.0, {}, {}};
  const auto floor = WorldMap(bottom).nearest(Vec3(1, 2, 10), 1);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_NEAR((floor[0].surface - Vec3(1, 2, 20)).norm(), 0, 1e-6);
}

TEST(WorldMap, MovingObstaclesCollideWhenTheyArrive) {
  WorldSpec spec = cube_world();
  spec.moving.push_back(
      {2.0, std::make_shared<BackAndForth>(Vec3(0, -12, 0), Vec3(0, 12, 0), 1.0, 0.0)});
  WorldMap map(spec);
  EXPECT_FALSE(map.in_collision(kLevelHull));  // at (0, -12, 0)
  map.set_time(12.0);                          // at the hull
  EXPECT_TRUE(map.in_collision(kLevelHull));
  const WorldMap copy = map;  // shares the static part, carries its own time
  map.set_time(0.0);
  EXPECT_TRUE(copy.in_collision(kLevelHull));
  EXPECT_FALSE(map.in_collision(kLevelHull));
}

TEST(WorldMap, RaysHitStaticCellsAndMovingSpheres) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(10, 0, 0), 2.0});
  spec.moving.push_back(
      {1.0, std::make_shared<BackAndForth>(Vec3(-10, -5, 0), Vec3(-10, 5, 0), 1.0, 0.5)});
  const WorldMap map(spec);  // the moving sphere starts at (-10, 5, 0)
  const auto ahead = map.cast_ray(Vec3::Zero(), Vec3::UnitX(), 20.0);
  ASSERT_TRUE(ahead.has_value());
  EXPECT_NEAR(*ahead, 8.0, spec.resolution);
  EXPECT_FALSE(map.cast_ray(Vec3::Zero(), Vec3::UnitX(), 5.0).has_value());  // out of range
  EXPECT_FALSE(map.cast_ray(Vec3::Zero(), Vec3::UnitY(), 14.0).has_value());
  const auto to_moving = map.cast_ray(Vec3(-10, 0, 0), Vec3::UnitY(), 20.0);
  ASSERT_TRUE(to_moving.has_value());
  EXPECT_NEAR(*to_moving, 4.0, 1e-12);
  EXPECT_EQ(map.cast_ray(Vec3(10, 0, 0), Vec3::UnitX(), 20.0), 0.0);  // starting inside
}

TEST(WorldMap, PointValidityHonoursInflationAndBounds) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(5, 0, 0), 2.0});
  const WorldMap map(spec);
  EXPECT_TRUE(map.is_valid(Vec3(2, 0, 0), 0.9));
  EXPECT_FALSE(map.is_valid(Vec3(2, 0, 0), 1.1));
  EXPECT_FALSE(map.is_valid(Vec3(14.5, 0, 0), 1.0));  // too near the workspace wall
  EXPECT_FALSE(map.is_valid(Vec3(NAN, 0, 0), 0.0));
  EXPECT_NEAR(map.static_clearance(Vec3::Zero()), 3.0, 1e-12);
}

TEST(WorldMap, EmptyWorldHasInfiniteClearanceAndNoNeighbours) {
  const WorldMap map(cube_world());
  EXPECT_TRUE(std::isinf(map.clearance(kLevelHull)));
  EXPECT_FALSE(map.in_collision(kLevelHull));
  EXPECT_TRUE(map.nearest(Vec3::Zero(), 2).empty());
}

using test_support::error_of;

TEST(WorldMap, BadInputNamesTheObstacleOrFileAndTheValue) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(0, 0, 0), 1.0});
  spec.shapes.push_back(Sphere{Vec3(1, 1, 1), -2.0});
  EXPECT_NE(error_of([&] { WorldMap m(spec); }).find("static obstacle 1 (sphere): radius = -2"),
            std::string::npos);
  spec.shapes[1] = Sphere{Vec3(40, 0, 0), 1.0};
  EXPECT_NE(error_of([&] { WorldMap m(spec); }).find("static obstacle 1 (sphere) centred at (40"),
            std::string::npos);
  spec.shapes[1] = Box{Vec3(0, NAN, 0), Vec3(1, 1, 1), 0};
  EXPECT_NE(error_of([&] { WorldMap m(spec); }).find("static obstacle 1 (box): center = nan"),
            std::string::npos);
  WorldSpec coarse = cube_world();
  coarse.resolution = -0.5;
  EXPECT_NE(error_of([&] { WorldMap m(coarse); }).find("resolution = -0.5"), std::string::npos);
  WorldSpec mover = cube_world();
  mover.moving.push_back({3.0, std::make_shared<BackAndForth>(Vec3(0, 0, 0), Vec3(14, 0, 0), 1.0)});
  EXPECT_NE(error_of([&] { WorldMap m(mover); }).find("moving obstacle 0: its track reaches (14"),
            std::string::npos);
  WorldSpec missing = cube_world();
  missing.map_files.push_back(scratch("nowhere.bt"));
  EXPECT_NE(error_of([&] { WorldMap m(missing); }).find("nowhere.bt: no such map file"),
            std::string::npos);
  std::ofstream(scratch("text.bt")) << "not an octree";
  WorldSpec garbage = cube_world();
  garbage.map_files.push_back(scratch("text.bt"));
  EXPECT_NE(error_of([&] { WorldMap m(garbage); }).find("text.bt: not an OctoMap"),
            std::string::npos);
  WorldSpec other_res = cube_world();
  other_res.resolution = 0.5;
  WorldMap(cube_world()).save(scratch("quarter.bt"));
  other_res.map_files.push_back(scratch("quarter.bt"));
  EXPECT_NE(error_of([&] { WorldMap m(other_res); }).find("differs from the world's"),
            std::string::npos);
}

// FCL 0.7 behaviour that WorldMap works around, pinned so that an upgrade that changes it shows.
TEST(FclTraps, DistanceToAnEmptyOcTreeCrashes) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  auto empty = std::make_shared<const octomap::OcTree>(0.25);
  EXPECT_DEATH(
      {
        fcl::OcTreed tree(empty);
        fcl::Sphered ball(0.5);
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        fcl::distance(&ball, fcl::Transform3d::Identity(), &tree, fcl::Transform3d::Identity(),
                      request, result);
      },
      "");
}

TEST(FclTraps, NearestPointsComeBackSwappedWithTheShapeFirst) {
  auto tree = std::make_shared<octomap::OcTree>(0.25);
  tree->updateNode(octomap::point3d(5.125f, 0.125f, 0.125f), true);  // one cell at x in [5, 5.25]
  const std::shared_ptr<const octomap::OcTree> shared = tree;
  fcl::OcTreed fcl_tree(shared);
  fcl::Sphered ball(0.5);
  fcl::Transform3d at = fcl::Transform3d::Identity();
  at.translation() = Vec3(0, 0.125, 0.125);
  fcl::DistanceRequestd request(true);
  fcl::DistanceResultd result;
  fcl::distance(&ball, at, &fcl_tree, fcl::Transform3d::Identity(), request, result);
  EXPECT_NEAR(result.min_distance, 4.5, 1e-6);
  // Asked as (sphere, tree), point 0 is on the tree (x = 5) and point 1 on the sphere (x = 0.5).
  EXPECT_NEAR(result.nearest_points[0].x(), 5.0, 1e-6);
  EXPECT_NEAR(result.nearest_points[1].x(), 0.5, 1e-6);
}

}  // namespace
}  // namespace auvnav::maps
