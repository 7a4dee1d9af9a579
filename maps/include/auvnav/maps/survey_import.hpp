// Survey data into the OcTree: soundings and point clouds as survey tools export them (one point
// a line, "x y z" or CSV), as occupied cells, and bathymetry grids as a solid seabed.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <octomap/OcTree.h>

#include <auvnav/sim/types.hpp>

namespace auvnav::maps {

using sim::Vec3;

// Which way the file's third coordinate points: down (NED depth, auvnav's frame) or up
// (elevation, as most bathymetry exports give it; turned into depth on reading).
enum class VerticalAxis { down, up };

struct SurveyPoints {
  std::string source;        // the file, for messages
  std::vector<Vec3> points;  // NED, m
  std::vector<int> lines;    // the line each point was read from (1-based)
};

// Reads one point a line: three numbers separated by spaces, tabs or commas (x north, y east,
// z, in metres), further columns ignored; blank lines and lines starting with '#' are skipped,
// and so is a first data line that holds no number (a CSV header).
// @throws std::runtime_error "FILE:LINE: ..." for a line that is not three finite numbers, a
//         file that cannot be read or one without a point.
SurveyPoints read_survey_points(const std::filesystem::path& file, VerticalAxis z);

// The resolutions an imported map may have: those of a mission's world.resolution, whose map
// files must have the world's resolution (docs/mission-format.md).
inline constexpr double kMinMapResolution = 0.01;  // m
inline constexpr double kMaxMapResolution = 10.0;  // m

// Every point's cell occupied (OctoMap's updateNode), at `resolution` m.
// @throws std::invalid_argument for a resolution outside kMinMapResolution to kMaxMapResolution;
//         std::runtime_error "FILE:LINE: ..." naming the first point outside the cells the OcTree
//         can address at that resolution (2^15 cells either side of the origin on each axis,
//         +-8192 m at 0.25 m), with how many are: OctoMap would drop them without a word.
std::unique_ptr<octomap::OcTree> octree_from_points(const SurveyPoints& survey, double resolution);

// The points as a bathymetry grid: one depth a node, the nodes evenly spaced in x and in y and
// each node given once. The seabed between nodes is interpolated bilinearly and every column of
// cells from the seabed down to `thickness` m below it is occupied, so the seabed is solid at
// any resolution finer than the grid's spacing.
// @throws std::runtime_error naming the file and line of a point off the lattice or a node given
//         twice, or the first node missing, or the first node that lies, or whose seabed
//         `thickness` m below it lies, outside the OcTree's cells (as octree_from_points);
//         std::invalid_argument for a resolution out of range (as octree_from_points) or a
//         thickness that is not positive and finite.
std::unique_ptr<octomap::OcTree> octree_from_grid(const SurveyPoints& survey, double resolution,
                                                  double thickness);

}  // namespace auvnav::maps
