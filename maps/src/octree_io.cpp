#include <fstream>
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

}  // namespace

std::unique_ptr<octomap::OcTree> load_octree(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw file_error(path, "no such map file (expected an OctoMap .bt or .ot file)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, "cannot be opened for reading");
  const std::string ext = path.extension().string();
  if (ext == ".bt") {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    std::string header;
    std::getline(in, header);
    in.seekg(0);
    if (header.rfind("# Octomap OcTree binary file", 0) != 0 || !tree->readBinary(in)) {
      throw file_error(path, "not an OctoMap binary tree (.bt): the header or data did not parse");
    }
    return tree;
  }
  if (ext == ".ot") {
    std::string header;
    std::getline(in, header);
    in.seekg(0);
    if (header.rfind("# Octomap OcTree file", 0) != 0) {
      throw file_error(path, "not an OctoMap tree file (.ot): the header did not parse");
    }
    std::unique_ptr<octomap::AbstractOcTree> tree(octomap::AbstractOcTree::read(in));
    if (!tree) throw file_error(path, "not an OctoMap tree file (.ot): the data did not parse");
    auto* occupancy = dynamic_cast<octomap::OcTree*>(tree.get());
    if (!occupancy) {
      throw file_error(path, "holds an octree of type " + tree->getTreeType() +
                                 ", expected an OcTree (occupancy)");
    }
    tree.release();
    return std::unique_ptr<octomap::OcTree>(occupancy);
  }
  throw file_error(path, "unknown map file extension '" + ext + "' (expected .bt or .ot)");
}

void save_octree(const octomap::OcTree& tree, const std::filesystem::path& path) {
  std::ostringstream out(std::ios::binary);
  const std::string ext = path.extension().string();
  bool ok = false;
  if (ext == ".bt") {
    ok = tree.writeBinaryConst(out);  // writeBinary() would prune `tree` first
  } else if (ext == ".ot") {
    ok = tree.write(out);
  } else {
    throw file_error(path, "unknown map file extension '" + ext + "' (expected .bt or .ot)");
  }
  if (!ok) throw file_error(path, "OctoMap could not serialize the tree");
  sim::write_file_atomically(path, out.str());
}

}  // namespace auvnav::maps
