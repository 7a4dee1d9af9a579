// Survey import: a bathymetry grid and a point cloud that the test writes, read into OcTrees
// whose cells are checked against the numbers the test wrote (a plane the bilinear seabed must
// reproduce), bad files refused by line, and grid -> .bt -> mission.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/maps/survey_import.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/missions/mission.hpp>

#include "error_of.hpp"

namespace auvnav::maps {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "auvnav_test_survey_import";
  fs::create_directories(dir);
  return dir / name;
}

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = scratch(name);
  std::ofstream(p) << text;
  return p;
}

// The seabed the grid samples: a plane, depth 20 m at the origin, deeper to the north.
double plane_depth(double x, double y) {
  return 20.0 + 0.3 * x - 0.2 * y;
}

// A 21 x 21 grid, 1 m apart over [-10, 10]^2, as CSV with a header; z up (elevation) when asked.
fs::path write_grid(const std::string& name, bool up) {
  std::string text = "x,y,z\n";
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      text += std::to_string(i) + "," + std::to_string(j) + "," +
              std::to_string((up ? -1 : 1) * plane_depth(i, j)) + "\n";
  return write(name, text);
}

bool occupied(const octomap::OcTree& tree, double x, double y, double z) {
  const octomap::OcTreeNode* n = tree.search(x, y, z);
  return n && tree.isNodeOccupied(n);
}

TEST(SurveyImport, AGridBecomesASolidSeabedAtTheWrittenDepths) {
  const SurveyPoints grid = read_survey_points(write_grid("plane.csv", false), VerticalAxis::down);
  ASSERT_EQ(grid.points.size(), 21u * 21u);
  EXPECT_EQ(grid.lines.front(), 2);  // the header is line 1
  const auto tree = octree_from_grid(grid, 0.25, 2.0);
  // Columns between the nodes too: the plane is what bilinear interpolation must give there.
  for (const double x : {-9.875, -3.125, 0.125, 4.625, 9.875}) {
    for (const double y : {-9.875, -0.375, 2.625, 9.625}) {
      const double d = plane_depth(x, y);
      EXPECT_TRUE(occupied(*tree, x, y, d + 0.3)) << x << ", " << y;   // just below the seabed
      EXPECT_TRUE(occupied(*tree, x, y, d + 1.7)) << x << ", " << y;   // within the 2 m
      EXPECT_FALSE(occupied(*tree, x, y, d - 0.3)) << x << ", " << y;  // water above it
      EXPECT_FALSE(occupied(*tree, x, y, d + 2.5)) << x << ", " << y;  // below the thickness
    }
  }
  EXPECT_FALSE(occupied(*tree, 10.5, 0, plane_depth(10, 0) + 0.5));  // outside the grid
  // 2 m of 0.25 m cells (8 or 9 a column, where the seabed falls in a cell) over 80 x 80 columns.
  const OctreeSummary s = summarize_octree(*tree);
  EXPECT_GE(s.occupied_cells, 81u * 81u * 8u);
  EXPECT_LE(s.occupied_cells, 81u * 81u * 9u);
}

TEST(SurveyImport, ElevationUpGivesTheSameSeabed) {
  const auto down = octree_from_grid(
      read_survey_points(write_grid("down.csv", false), VerticalAxis::down), 0.5, 1.0);
  const auto up =
      octree_from_grid(read_survey_points(write_grid("up.csv", true), VerticalAxis::up), 0.5, 1.0);
  EXPECT_EQ(summarize_octree(*down).occupied_cells, summarize_octree(*up).occupied_cells);
  EXPECT_TRUE(occupied(*up, 0.25, 0.25, plane_depth(0.25, 0.25) + 0.4));
}

TEST(SurveyImport, PointsOccupyTheirCells) {
  const fs::path f = write("cloud.xyz",
                           "# three soundings\n"
                           "1.0 2.0 30.0\n"
                           "\n"
                           "-4.2\t7.7\t31.5 0.9 extra columns ignored\n"
                           "10 -10 29\n");
  const SurveyPoints cloud = read_survey_points(f, VerticalAxis::down);
  ASSERT_EQ(cloud.points.size(), 3u);
  EXPECT_EQ(cloud.lines, (std::vector<int>{2, 4, 5}));
  const auto tree = octree_from_points(cloud, 0.5);
  EXPECT_EQ(summarize_octree(*tree).occupied_cells, 3u);
  EXPECT_TRUE(occupied(*tree, -4.2, 7.7, 31.5));
  EXPECT_FALSE(occupied(*tree, -4.2, 7.7, 32.5));
}

TEST(SurveyImport, BadFilesAreRefusedNamingTheLine) {
  const fs::path bad = write("bad.csv", "x,y,z\n1,2,3\n1,2,deep\n");
  EXPECT_PRED_FORMAT2(testing::IsSubstring, bad.string() + ":3: expected three numbers",
                      test_support::error_of([&] { read_survey_points(bad, VerticalAxis::down); }));
  const fs::path nan = write("nan.xyz", "1 2 nan\n");
  EXPECT_PRED_FORMAT2(testing::IsSubstring, nan.string() + ":1: a coordinate is not finite",
                      test_support::error_of([&] { read_survey_points(nan, VerticalAxis::down); }));
  const fs::path empty = write("empty.xyz", "# nothing\n\n");
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "no point in the file", test_support::error_of([&] {
                        read_survey_points(empty, VerticalAxis::down);
                      }));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "missing.xyz: no such file (expected a survey file)",
                      test_support::error_of(
                          [&] { read_survey_points(scratch("missing.xyz"), VerticalAxis::down); }));
}

TEST(SurveyImport, AGridWithAHoleADuplicateOrAStrayPointIsRefused) {
  const auto grid_error = [](const std::string& name, const std::string& text) {
    const SurveyPoints s = read_survey_points(write(name, text), VerticalAxis::down);
    return test_support::error_of([&] { octree_from_grid(s, 0.25, 1.0); });
  };
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "has no depth at (1.000000, 1.000000)",
                      grid_error("hole.xyz", "0 0 5\n0 1 5\n1 0 5\n"));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "hole2.xyz: the grid of 2 x 2 nodes",
                      grid_error("hole2.xyz", "0 0 5\n0 1 5\n1 0 5\n"));
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      "twice.xyz:5: the node (0.000000, 1.000000) was given "
                      "already on line 2",
                      grid_error("twice.xyz", "0 0 5\n0 1 5\n1 0 5\n1 1 5\n0 1 6\n"));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "stray.xyz:3: x = 0.400000 is off the grid",
                      grid_error("stray.xyz", "0 0 5\n1 0 5\n0.4 0 5\n0 1 5\n1 1 5\n"));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "at least two nodes along y",
                      grid_error("line.xyz", "0 0 5\n1 0 5\n"));
  const SurveyPoints fine = read_survey_points(write_grid("fine.csv", false), VerticalAxis::down);
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "thickness",
                      test_support::error_of([&] { octree_from_grid(fine, 0.25, 0.0); }));
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "resolution",
                      test_support::error_of([&] { octree_from_points(fine, -1.0); }));
}

// Resolutions outside a mission world's (0.01 to 10 m) are refused: 1e-9 m gave a tree of no cell
// (every point beyond its reach); and so is a point beyond the cells an OcTree of the resolution
// can address (2^15 either side of the origin), which OctoMap drops without a word: the first
// such line is named with the range and how many points are outside it.
TEST(SurveyImport, AResolutionOutOfRangeOrAPointBeyondTheTreeIsRefused) {
  const SurveyPoints fine = read_survey_points(write_grid("range.csv", false), VerticalAxis::down);
  for (const double r : {1e-9, 0.005, 10.5, 1e9, std::nan("")}) {
    const std::string points = test_support::error_of([&] { octree_from_points(fine, r); });
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "m: expected 0.01 to 10 m (the range of a mission's",
                        points);
    EXPECT_PRED_FORMAT2(testing::IsSubstring, "expected 0.01 to 10 m",
                        test_support::error_of([&] { octree_from_grid(fine, r, 1.0); }));
  }
  EXPECT_PRED_FORMAT2(testing::IsSubstring, "resolution = 1e-09 m: expected 0.01 to 10 m",
                      test_support::error_of([&] { octree_from_points(fine, 1e-9); }));
  EXPECT_EQ(summarize_octree(*octree_from_points(fine, 0.01)).occupied_cells, 21u * 21u);
  EXPECT_GT(summarize_octree(*octree_from_points(fine, 10)).occupied_cells, 0u);

  // At 0.25 m the tree reaches 8192 m either way: UTM eastings are far beyond it.
  const fs::path utm = write("utm.xyz",
                             "# easting northing depth\n"
                             "10 20 30\n"
                             "8191 -8192 30\n"
                             "500000.5 20 30\n"
                             "10 20 9000\n"
                             "500001.5 20 30\n");
  const SurveyPoints far = read_survey_points(utm, VerticalAxis::down);
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      utm.string() +
                          ":4: the point (500000.5, 20, 30) m NED is outside what an OcTree of "
                          "0.25 m cells holds: -8192 to 8192 m from the origin on each axis (3 of "
                          "5 points are outside it; shift the survey to a local origin, or choose "
                          "a coarser resolution, up to 10 m)",
                      test_support::error_of([&] { octree_from_points(far, 0.25); }));
  // At 10 m it reaches 327680 m, and still not 500000.
  EXPECT_PRED_FORMAT2(testing::IsSubstring, ":4: the point (500000.5, 20, 30) m NED is outside",
                      test_support::error_of([&] { octree_from_points(far, 10); }));
  // A grid's seabed reaches `thickness` below its nodes: that too must be in the tree.
  const fs::path deep = write("deep.xyz", "0 0 8000\n0 1 8000\n1 0 8000\n1 1 8190\n");
  const SurveyPoints grid = read_survey_points(deep, VerticalAxis::down);
  EXPECT_NO_THROW(octree_from_grid(grid, 0.25, 1.0));
  EXPECT_PRED_FORMAT2(testing::IsSubstring,
                      deep.string() +
                          ":4: the point (1, 1, 8190) m NED, with the seabed 2 m below it, is "
                          "outside what an OcTree of 0.25 m cells holds: -8192 to 8192 m",
                      test_support::error_of([&] { octree_from_grid(grid, 0.25, 2.0); }));
}

// grid -> .bt -> a mission's map file: the seabed's clearance as the mission's world sees it.
TEST(SurveyImport, AnImportedSeabedIsAMissionsMapFile) {
  const auto tree = octree_from_grid(
      read_survey_points(write_grid("seabed.csv", false), VerticalAxis::down), 0.25, 2.0);
  save_octree(*tree, scratch("seabed.bt"));
  const fs::path mission = write("seabed_mission.yaml",
                                 "name: seabed\n"
                                 "start: {position: [0, 0, 10], heading_deg: 0}\n"
                                 "targets: [{position: [5, 5, 12]}]\n"
                                 "world:\n"
                                 "  bounds: {min: [-12, -12, 0], max: [12, 12, 30]}\n"
                                 "  resolution: 0.25\n"
                                 "  map_files: [seabed.bt]\n");
  const missions::Mission m = missions::load_mission(mission.string());
  const WorldMap world(m.world);
  // 4 m above the seabed (measured along the vertical; the plane's normal is steeper by
  // 1 / sqrt(1 + 0.3^2 + 0.2^2), so the distance to the surface is 4 m times that).
  const double d = plane_depth(2.0, 3.0);
  const double expected = 4.0 / std::sqrt(1.0 + 0.09 + 0.04);
  // The cell the seabed falls in is occupied whole (up to a cell above the surface) and the
  // map's distance is accurate to a cell: two cells of 0.25 m either way.
  EXPECT_NEAR(world.static_clearance({2.0, 3.0, d - 4.0}), expected, 0.5);
  EXPECT_LE(world.static_clearance({2.0, 3.0, d + 1.0}), 0.0);
}

}  // namespace
}  // namespace auvnav::maps
