// OctoMap files in and out (.bt binary occupancy, .ot full tree), with the traps of OctoMap 1.9
// handled: writeBinary() prunes the tree it is given (saving here never changes the tree in
// memory), and a file that is missing, truncated or of another tree type is refused by name.
#pragma once

#include <filesystem>
#include <memory>

#include <octomap/OcTree.h>

namespace auvnav::maps {

// Reads a .bt or .ot file into an OcTree. Throws std::runtime_error naming the file and what was
// wrong (missing, unreadable, not an octree, an octree of another type).
std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& path);

// Writes the tree as .bt or .ot (by extension), atomically, leaving `tree` exactly as it was.
// Throws std::runtime_error for another extension or a failed write.
void save_octree(const octomap::OcTree& tree, const std::filesystem::path& path);

}  // namespace auvnav::maps
