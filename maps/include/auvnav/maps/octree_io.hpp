// OctoMap files in and out (.bt binary occupancy, .ot full tree), with the traps of OctoMap 1.9
// handled: writeBinary() prunes the tree it is given (saving here never changes the tree in
// memory), and a file that is missing, truncated or of another tree type is refused by name.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>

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

}  // namespace auvnav::maps
