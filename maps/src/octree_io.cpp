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

}  // namespace auvnav::maps
