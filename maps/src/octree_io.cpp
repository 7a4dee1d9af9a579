#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <octomap/AbstractOcTree.h>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::maps {
namespace {

std::runtime_error file_error(const std::filesystem::path& path, const std::string& what) {
  return std::runtime_error(path.string() + ": " + what);
}

// The node count an .ot file's header announces ("size N" before "data"), or -1 without one.
long ot_header_size(std::istream& in) {
  std::string line;
  long size = -1;
  while (std::getline(in, line) && line != "data")
    if (line.rfind("size ", 0) == 0) size = std::atol(line.c_str() + 5);
  in.clear();
  in.seekg(0);
  return size;
}

}  // namespace

void check_octree_extension(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".bt" || ext == ".ot") return;
  throw file_error(path, (ext.empty() ? std::string("no map file extension")
                                      : "unknown map file extension '" + ext + "'") +
                             " (expected .bt, binary occupancy, or .ot, full tree)");
}

std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& path) {
  check_octree_extension(path);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw file_error(path, "no such map file (expected an OctoMap .bt or .ot file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot be opened for reading");
  std::string header;
  std::getline(in, header);
  in.seekg(0);
  if (path.extension() == ".bt") {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (header.rfind("# Octomap OcTree binary file", 0) != 0 || !tree->readBinary(in)) {
      throw file_error(path, "not an OctoMap binary tree (.bt): the header or data did not parse");
    }
    return tree;
  }
  // .ot, the one other extension check_octree_extension lets through
  if (header.rfind("# Octomap OcTree file", 0) != 0) {
    throw file_error(path, "not an OctoMap tree file (.ot): the header did not parse");
  }
  const long announced = ot_header_size(in);
  std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
  if (!tree) throw file_error(path, "not an OctoMap tree file (.ot): the data did not parse");
  // OctoMap's reader goes on quietly past the end of a cut file: the stream and the header's
  // node count tell.
  if (!in || announced < 0 || static_cast<long>(tree->size()) != announced)
    throw file_error(path, "OctoMap tree file (.ot) cut short: it ends before the " +
                               std::to_string(announced) + " nodes its header announces");
  auto* occupancy = dynamic_cast<octomap::OcTree*>(tree.get());
  if (!occupancy) {
    throw file_error(path, "holds an octree of type " + tree->getTreeType() +
                               ", expected an OcTree (occupancy)");
  }
  tree.release();
  return std::unique_ptr<octomap::OcTree>(occupancy);
}

void save_octree(const octomap::OcTree& tree, const std::filesystem::path& path) {
  check_octree_extension(path);
  std::ostringstream out(std::ios::binary);
  const bool ok = path.extension() == ".bt" ? tree.writeBinaryConst(out)  // writeBinary() prunes
                                            : tree.write(out);
  if (!ok) throw file_error(path, "OctoMap could not serialize the tree");
  sim::write_file_atomically(path, out.str());
}

OctreeSummary summarize_octree(const octomap::OcTree& tree) {
  OctreeSummary s;
  s.resolution = tree.getResolution();
  s.depth = tree.getTreeDepth();
  s.leaves = tree.getNumLeafNodes();
  s.memory_bytes = tree.memoryUsage();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    ++s.occupied_leaves;
    // A leaf at depth d stands for 2^(depth - d) finest cells along each axis.
    const std::uint64_t edge = std::uint64_t{1} << (s.depth - it.getDepth());
    s.occupied_cells += edge * edge * edge;
    const Vec3 centre(it.getX(), it.getY(), it.getZ());
    const Vec3 half = Vec3::Constant(0.5 * it.getSize());
    lo = lo.cwiseMin(centre - half);
    hi = hi.cwiseMax(centre + half);
  }
  if (s.occupied_leaves > 0) s.occupied = Bounds{lo, hi};
  if (s.leaves > 0) {  // OctoMap's own extent; an empty tree has none
    double x = 0, y = 0, z = 0;
    tree.getMetricSize(x, y, z);
    s.metric_size = Vec3(x, y, z);
  }
  return s;
}

OccupiedCubes occupied_cubes(const octomap::OcTree& tree, std::size_t max_cubes) {
  if (max_cubes == 0) throw std::invalid_argument("occupied_cubes: max_cubes must be at least 1");
  OccupiedCubes out;
  out.resolution = tree.getResolution();
  const unsigned tree_depth = tree.getTreeDepth();
  // A cube as one integer: its depth above the three 16-bit key coordinates of its centre, so
  // that sorting orders by depth, then key, and equal cubes are neighbours.
  const auto pack = [](const octomap::OcTreeKey& k, unsigned depth) {
    return std::uint64_t{depth} << 48 | std::uint64_t{k[0]} << 32 | std::uint64_t{k[1]} << 16 |
           std::uint64_t{k[2]};
  };
  const auto depth_of = [](std::uint64_t c) { return static_cast<unsigned>(c >> 48); };
  const auto key_of = [](std::uint64_t c) {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(c >> 32 & 0xffff),
                              static_cast<octomap::key_type>(c >> 16 & 0xffff),
                              static_cast<octomap::key_type>(c & 0xffff));
  };
  std::vector<std::uint64_t> cubes;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const std::uint64_t edge = std::uint64_t{1} << (tree_depth - it.getDepth());
    out.occupied_cells += edge * edge * edge;
    cubes.push_back(pack(it.getKey(), it.getDepth()));
  }
  // The leaves of one tree do not overlap, and neither do the ancestors at depth d - 1 of the
  // depth-d leaves and the leaves shallower than d - 1 (those ancestors are inner nodes), so
  // merging one level at a time keeps the cubes disjoint.
  unsigned depth = tree_depth;
  std::sort(cubes.begin(), cubes.end());
  while (cubes.size() > max_cubes && depth > 0) {
    --depth;
    for (std::uint64_t& c : cubes)
      if (depth_of(c) > depth) c = pack(tree.adjustKeyAtDepth(key_of(c), depth), depth);
    std::sort(cubes.begin(), cubes.end());
    cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
  }
  out.depth = depth;
  out.cubes.reserve(cubes.size());
  for (const std::uint64_t c : cubes) {
    const octomap::OcTreeKey k = key_of(c);
    const unsigned d = depth_of(c);
    out.cubes.push_back(
        {Vec3(tree.keyToCoord(k[0], d), tree.keyToCoord(k[1], d), tree.keyToCoord(k[2], d)),
         tree.getNodeSize(d)});
  }
  return out;
}

OccupiedCubes occupied_cubes(const std::filesystem::path& path, std::size_t max_cubes) {
  return occupied_cubes(*load_octree(path), max_cubes);
}

}  // namespace auvnav::maps
