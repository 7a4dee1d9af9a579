// Private to the maps layer: the static OcTree's occupied cells as a two-level bitmap, so that a
// ray costs nanoseconds a cell instead of a tree search per cell as in OcTree::castRay. The cells
// are the OcTree's at its finest depth, addressed by the tree's own keys (coordToKey), so a ray
// here meets the same first cell as castRay.
//
// Layout: blocks of 8 x 8 x 8 cells (512 bits, one 64-byte cache line: word z, bit 8 y + x) are
// stored only where they hold an occupied cell, under a dense index (4 bytes a block) over the
// occupied cells' bounding box. Memory: 4 bytes per block of that box plus 68 per stored block.
// bench_sonar's harbour (structure over 69 x 100 x 30 m at 0.25 m) takes 404 kB: a 124 kB index
// and 4 100 stored blocks, where its OcTree takes 1.8 MB and a dense bitmap of the workspace
// (100 x 100 x 50 m) would take 4 MB. Rays cross empty blocks whole, runs of them by their
// distance to the nearest stored block (empty-space skipping), and stored blocks from where they
// enter the box of the block's occupied cells.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <auvnav/maps/geometry.hpp>

namespace octomap {
class OcTree;
}

namespace auvnav::maps::detail {

// Inclusive key ranges per axis; empty when lo > hi on an axis.
struct KeyBox {
  std::array<int, 3> lo{1, 1, 1}, hi{0, 0, 0};
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
  void extend(const KeyBox& other);
};

class OccupancyGrid {
 public:
  static constexpr int kBlock = 8;     // cells per block edge
  static constexpr int kMaxReach = 8;  // blocks, the longest stride through empty blocks
  // Above this many blocks (a 16 MB index: occupied cells spread over 400 x 400 x 200 m at
  // 0.25 m) the grid is not built and the map casts through OctoMap.
  static constexpr double kMaxBlocks = 4194304.0;

  // Whether a grid over `box` stays within kMaxBlocks.
  static bool fits(const KeyBox& box);

  // An empty grid over the keys of `box` (rounded out to whole blocks), cells `resolution` m.
  OccupancyGrid(const KeyBox& box, double resolution);

  // Marks the cell of key (kx, ky, kz), which must lie in the box given at construction.
  void set(int kx, int ky, int kz);
  // Records how far each empty block is from the nearest stored one, so that rays cross open
  // water in strides of up to kMaxReach blocks, and the box of each stored block's occupied
  // cells, so that rays pass by the rest of the block. Call after the last set(): without it
  // casts are as exact, only slower.
  void finish();
  std::size_t memory_bytes() const;

  // Builds `tree` (empty, of the same resolution) from the occupied cells: occupied leaves as
  // large as they can be, which is the tree that marking every cell and then
  // updateInnerOccupancy() and prune() would leave, read through OctoMap's binary format.
  void write_to(octomap::OcTree& tree) const;

  // Distance from `origin` along the unit `dir` to the entry into the first occupied cell
  // (the ray/cell-box entry, not the cell centre), +infinity if there is none within max_range.
  // 0 when the origin's own cell is occupied.
  double cast(const Vec3& origin, const Vec3& dir, double max_range) const;
  // cast() for `count` directions from one origin into out[i].
  void cast(const Vec3& origin, const Vec3* dirs, std::size_t count, double max_range,
            double* out) const;

 private:
  enum class Fill { empty, full, mixed };
  // What the rays of one origin share.
  struct Origin {
    Vec3 p;
    int cell[3];            // local cell of p, perhaps outside the grid
    bool inside;            // whether that cell is in the grid
    double to_low_face[3];  // from p to the grid's lower face on each axis, m
  };
  Origin origin_of(const Vec3& o) const;
  double cast_from(const Origin& origin, const Vec3& dir, double max_range) const;

  std::size_t block_at(int bx, int by, int bz) const {
    return (static_cast<std::size_t>(bz) * static_cast<std::size_t>(blocks_[1]) +
            static_cast<std::size_t>(by)) *
               static_cast<std::size_t>(blocks_[0]) +
           static_cast<std::size_t>(bx);
  }
  // World coordinate of the lower face of local cell i on `axis` (i = cells gives the upper
  // face of the grid).
  double face(int axis, int i) const { return static_cast<double>(i + offset_[axis]) * res_; }
  Fill fill(const std::array<int, 3>& key, int size) const;
  Fill write_node(const std::array<int, 3>& key, int size, bool root, std::string& out) const;

  double res_ = 0.0, inv_res_ = 0.0;
  std::array<int, 3> lo_{};      // key of local cell 0, a multiple of kBlock
  std::array<int, 3> offset_{};  // lo_ - 32768 (the key at 0 m): cell i starts at (i+offset) res
  std::array<int, 3> blocks_{};  // per axis
  std::array<int, 3> cells_{};   // kBlock * blocks_
  // Per block: its number in words_ (8 words each), or for an empty one kEmpty | its reach r
  // >= 1: every block within Chebyshev distance r - 1 is empty as well.
  static constexpr std::uint32_t kEmpty = 0x80000000u;
  std::vector<std::uint32_t> index_;
  // Per stored block, the box of its occupied cells in local cells: lo x, y, z then hi x, y, z,
  // 3 bits each; the whole block until finish().
  static constexpr std::uint32_t kWholeBlock = 7u << 9 | 7u << 12 | 7u << 15;
  std::vector<std::uint32_t> extent_;
  bool finished_ = false;
  std::vector<std::uint64_t> words_;  // 8 words per stored block
};

}  // namespace auvnav::maps::detail
