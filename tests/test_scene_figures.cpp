// Map-file cells as cubes for the figures (maps::occupied_cubes): every occupied cell inside one
// cube, the cubes disjoint, merged to coarser depths until at most the cap remain. The command
// line and the figures are checked by tests/cli/check_scene_figures.sh.
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::maps {
namespace {

bool inside(const OccupiedCube& c, const Vec3& p) {
  return ((p - c.center).cwiseAbs().array() <= 0.5 * c.size + 1e-9).all();
}

bool overlap(const OccupiedCube& a, const OccupiedCube& b) {
  return ((a.center - b.center).cwiseAbs().array() < 0.5 * (a.size + b.size) - 1e-9).all();
}

// The centres of a tree's occupied cells at the finest resolution.
std::vector<Vec3> finest_cells(const octomap::OcTree& tree) {
  std::vector<Vec3> out;
  const double r = tree.getResolution();
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double s = it.getSize();
    const Vec3 lo = Vec3(it.getX(), it.getY(), it.getZ()) - Vec3::Constant(0.5 * s);
    const int n = static_cast<int>(std::lround(s / r));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          out.push_back(lo + r * Vec3(i + 0.5, j + 0.5, k + 0.5));
  }
  return out;
}

void expect_cover(const OccupiedCubes& c, const std::vector<Vec3>& cells) {
  for (const Vec3& p : cells) {
    int holders = 0;
    for (const OccupiedCube& q : c.cubes)
      holders += inside(q, p) ? 1 : 0;
    ASSERT_EQ(holders, 1) << "cell at " << p.transpose();
  }
  for (std::size_t i = 0; i < c.cubes.size(); ++i)
    for (std::size_t k = i + 1; k < c.cubes.size(); ++k)
      ASSERT_FALSE(overlap(c.cubes[i], c.cubes[k])) << i << " and " << k;
}

TEST(OccupiedCubes, AreTheLeavesWhenTheyFit) {
  octomap::OcTree tree(0.5);
  tree.updateNode(0.25, 0.25, 0.25, true);
  tree.updateNode(3.25, -1.75, 2.25, true);
  tree.updateNode(5.25, 5.25, 5.25, false);  // free: not drawn
  const OccupiedCubes c = occupied_cubes(tree, 100);
  ASSERT_EQ(c.cubes.size(), 2u);
  EXPECT_EQ(c.occupied_cells, 2u);
  EXPECT_EQ(c.depth, 16u);
  EXPECT_DOUBLE_EQ(c.resolution, 0.5);
  for (const OccupiedCube& q : c.cubes)
    EXPECT_DOUBLE_EQ(q.size, 0.5);
  expect_cover(c, {Vec3(0.25, 0.25, 0.25), Vec3(3.25, -1.75, 2.25)});
  EXPECT_TRUE(c.cubes[0].center.isApprox(Vec3(0.25, 0.25, 0.25)) ||
              c.cubes[1].center.isApprox(Vec3(0.25, 0.25, 0.25)));
}

TEST(OccupiedCubes, APrunedNodeIsOneCubeOfItsSize) {
  octomap::OcTree tree(0.25);  // a 1 m cube of 0.25 m cells, pruned into one node
  for (double x = 0.125; x < 1.0; x += 0.25)
    for (double y = 0.125; y < 1.0; y += 0.25)
      for (double z = 0.125; z < 1.0; z += 0.25)
        tree.updateNode(x, y, z, true);
  tree.prune();
  const OccupiedCubes c = occupied_cubes(tree, 10);
  ASSERT_EQ(c.cubes.size(), 1u);
  EXPECT_DOUBLE_EQ(c.cubes[0].size, 1.0);
  EXPECT_TRUE(c.cubes[0].center.isApprox(Vec3(0.5, 0.5, 0.5)));
  EXPECT_EQ(c.occupied_cells, 64u);
}

TEST(OccupiedCubes, MergeToCoarserDepthsUntilAtMostTheCapRemain) {
  octomap::OcTree tree(0.25);
  sim::Rng rng(7);
  for (int i = 0; i < 3000; ++i)
    tree.updateNode(rng.uniform(-20, 20), rng.uniform(-20, 20), rng.uniform(0, 10), true);
  const std::vector<Vec3> cells = finest_cells(tree);
  const OccupiedCubes fine = occupied_cubes(tree, 1000000);
  EXPECT_EQ(fine.occupied_cells, cells.size());
  EXPECT_EQ(fine.depth, 16u);
  for (const std::size_t cap : {std::size_t{500}, std::size_t{40}, std::size_t{1}}) {
    const OccupiedCubes c = occupied_cubes(tree, cap);
    EXPECT_LE(c.cubes.size(), cap);
    EXPECT_GT(c.cubes.size(), 0u);
    EXPECT_LT(c.depth, 16u);
    EXPECT_EQ(c.occupied_cells, fine.occupied_cells);  // what they stand for, unchanged
    for (const OccupiedCube& q : c.cubes)
      EXPECT_LE(q.size, tree.getNodeSize(c.depth) + 1e-9);
    expect_cover(c, cells);
  }
  EXPECT_THROW(occupied_cubes(tree, 0), std::invalid_argument);
}

TEST(OccupiedCubes, OfAFileAreThoseOfItsTreeAndAMissingFileIsNamed) {
  octomap::OcTree tree(0.5);
  for (int i = 0; i < 20; ++i)
    tree.updateNode(0.5 * i + 0.25, 0.25, 1.25, true);
  const auto dir = std::filesystem::temp_directory_path() / "auvnav_test_scene_figures";
  std::filesystem::create_directories(dir);
  save_octree(tree, dir / "row.bt");
  const OccupiedCubes a = occupied_cubes(tree, 5), b = occupied_cubes(dir / "row.bt", 5);
  ASSERT_EQ(a.cubes.size(), b.cubes.size());
  for (std::size_t i = 0; i < a.cubes.size(); ++i) {
    EXPECT_TRUE(a.cubes[i].center.isApprox(b.cubes[i].center));
    EXPECT_DOUBLE_EQ(a.cubes[i].size, b.cubes[i].size);
  }
  try {
    occupied_cubes(dir / "missing.bt", 5);
    FAIL() << "a missing file was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.bt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace auvnav::maps
