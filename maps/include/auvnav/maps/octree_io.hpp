// OctoMap files in and out (.bt binary occupancy, .ot full tree), with the traps of OctoMap 1.9
// handled: writeBinary() prunes the tree it is given (saving here never changes the tree in
// memory), and a file that is missing, truncated or of another tree type is refused by name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <octomap/OcTree.h>

#include <auvnav/maps/geometry.hpp>

namespace auvnav::maps {

// Throws std::runtime_error naming the path unless it ends in .bt or .ot, the extensions
// load_octree and save_octree know (so that a caller can refuse a name before building a tree).
void check_octree_extension(const std::filesystem::path& path);

// Reads a .bt or .ot file into an OcTree. Throws std::runtime_error naming the file and what was
// wrong (missing, unreadable, not an octree, an octree of another type).
std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& path);

// Writes the tree as .bt or .ot (by extension), atomically, leaving `tree` exactly as it was.
// Throws std::runtime_error for another extension or a failed write.
void save_octree(const octomap::OcTree& tree, const std::filesystem::path& path);

// What a tree holds, as `auvnav map info` reports it.
struct OctreeSummary {
  double resolution = 0.0;           // m
  unsigned depth = 0;                // levels below the root (16 in OctoMap)
  std::size_t leaves = 0;            // leaf nodes, free and occupied, pruned ones counted once
  std::size_t occupied_leaves = 0;   // of them, the occupied ones
  std::uint64_t occupied_cells = 0;  // occupied volume in cells of `resolution`
  std::optional<Bounds> occupied;    // box of the occupied cells' boxes, NED, m
  Vec3 metric_size = Vec3::Zero();   // extent of all leaves (OcTree::getMetricSize), m
  std::size_t memory_bytes = 0;      // OcTree::memoryUsage()
};
OctreeSummary summarize_octree(const octomap::OcTree& tree);

// An occupied region of a tree as an axis-aligned cube, NED, m. Its edge is the tree's resolution
// for a cell at the finest depth, twice that for a node one level up, and so on.
struct OccupiedCube {
  Vec3 center = Vec3::Zero();
  double size = 0.0;  // edge, m
};

// A tree's occupied leaves as cubes, for drawing. Where there would be more than `max_cubes`,
// the leaves below a depth are merged into their ancestor at that depth, one level coarser at a
// time, until at most `max_cubes` remain: a merged cube is drawn whole where any part of it was
// occupied (the occupied volume grows, never shrinks). The cubes do not overlap and come in a
// fixed order (by depth, then key: the same tree gives the same list).
struct OccupiedCubes {
  std::vector<OccupiedCube> cubes;
  std::uint64_t occupied_cells = 0;  // what they stand for: the occupied volume in cells of
                                     // `resolution`, as summarize_octree counts it
  double resolution = 0.0;           // the tree's finest cell, m
  unsigned depth = 0;                // the deepest level a cube lies at (tree depth: no merging)
};
// Throws std::invalid_argument for max_cubes = 0.
OccupiedCubes occupied_cubes(const octomap::OcTree& tree, std::size_t max_cubes);
// The same for a map file, read with load_octree (whose errors it throws).
OccupiedCubes occupied_cubes(const std::filesystem::path& path, std::size_t max_cubes);

}  // namespace auvnav::maps
