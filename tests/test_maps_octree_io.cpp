// OctoMap files: round trips, the writeBinary() pruning trap, and bad files refused by name.
#include <filesystem>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>

#include <auvnav/maps/octree_io.hpp>

namespace auvnav::maps {
namespace {

namespace fs = std::filesystem;

// A 1 m cube of occupied 0.25 m cells: 64 leaves that pruning collapses into one 1 m node.
octomap::OcTree unpruned_cube() {
  octomap::OcTree tree(0.25);
  for (double x = 0.125; x < 1.0; x += 0.25)
    for (double y = 0.125; y < 1.0; y += 0.25)
      for (double z = 0.125; z < 1.0; z += 0.25)
        tree.updateNode(x, y, z, true, /*lazy_eval=*/true);
  tree.updateInnerOccupancy();  // inner nodes valid, but no pruning (non-lazy updates would prune)
  return tree;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "auvnav_test_octree_io";
  fs::create_directories(dir);
  return dir / name;
}

TEST(OctreeIo, OctoMapsOwnWriteBinaryPrunesTheTreeItIsGiven) {
  // Pins the library behaviour that save_octree works around.
  octomap::OcTree tree = unpruned_cube();
  const std::size_t before = tree.getNumLeafNodes();
  std::ostringstream sink;
  tree.writeBinary(sink);
  EXPECT_LT(tree.getNumLeafNodes(), before);
}

TEST(OctreeIo, SavingLeavesTheTreeInMemoryUnchanged) {
  for (const char* name : {"cube.bt", "cube.ot"}) {
    octomap::OcTree tree = unpruned_cube();
    const std::size_t before = tree.getNumLeafNodes();
    save_octree(tree, scratch(name));
    EXPECT_EQ(tree.getNumLeafNodes(), before) << name;
  }
}

TEST(OctreeIo, BinaryAndFullFilesRoundTrip) {
  const octomap::OcTree tree = unpruned_cube();
  for (const char* name : {"round.bt", "round.ot"}) {
    save_octree(tree, scratch(name));
    const auto loaded = load_octree(scratch(name));
    EXPECT_DOUBLE_EQ(loaded->getResolution(), 0.25);
    for (double x : {0.1, 0.6, 0.9}) {
      const octomap::OcTreeNode* n = loaded->search(x, 0.5, 0.5);
      ASSERT_NE(n, nullptr) << name;
      EXPECT_TRUE(loaded->isNodeOccupied(n));
    }
    EXPECT_EQ(loaded->search(1.5, 0.5, 0.5), nullptr);  // unknown outside the cube
  }
}

TEST(OctreeIo, MissingGarbageAndForeignFilesAreRefusedByName) {
  try {
    load_octree(scratch("does-not-exist.bt"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("does-not-exist.bt"), std::string::npos) << e.what();
  }
  std::ofstream(scratch("garbage.bt")) << "this is not an octree\n";
  EXPECT_THROW(load_octree(scratch("garbage.bt")), std::runtime_error);
  std::ofstream(scratch("garbage.ot")) << "# Octomap OcTree file\nid Nonsense\n";
  EXPECT_THROW(load_octree(scratch("garbage.ot")), std::runtime_error);
  std::ofstream(scratch("map.xyz")) << "1 2 3\n";
  EXPECT_THROW(load_octree(scratch("map.xyz")), std::runtime_error);
  EXPECT_THROW(save_octree(unpruned_cube(), scratch("map.xyz")), std::runtime_error);
}

// A file cut in half is refused, .ot as .bt (OctoMap's .ot reader stops quietly at its end).
TEST(OctreeIo, AFileCutInHalfIsRefusedByName) {
  for (const char* name : {"cut.bt", "cut.ot"}) {
    save_octree(unpruned_cube(), scratch(name));
    std::ifstream in(scratch(name), std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(scratch(name), std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    try {
      load_octree(scratch(name));
      ADD_FAILURE() << name << " loaded";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace auvnav::maps
