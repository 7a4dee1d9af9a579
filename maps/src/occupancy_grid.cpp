#include "occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <octomap/OcTree.h>

namespace auvnav::maps::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// OctoMap's key of the cell that starts at coordinate 0 (tree_max_val of its 16 levels).
constexpr int kCentreKey = 32768;
constexpr int kTreeKeys = 65536;  // keys per axis

// The axis of the smallest entry, ties broken as OcTree::castRay breaks them (the later axis).
inline int nearest_axis(const double* t) {
  const int a = t[1] <= t[0] ? 1 : 0;
  return t[2] <= t[a] ? 2 : a;
}

// floor(x) as an int for |x| < 1e9 (callers clamp farther values: they are far outside any grid).
inline int floor_to_int(double x) {
  x = std::min(std::max(x, -1e9), 1e9);
  const int i = static_cast<int>(x);
  return i - (x < static_cast<double>(i) ? 1 : 0);
}

// Bits of an s x s square of one block word (bit 8 y + x) at its corner.
constexpr std::uint64_t square_mask(int s) {
  std::uint64_t row = (std::uint64_t{1} << s) - 1, m = 0;
  for (int y = 0; y < s; ++y)
    m |= row << (8 * y);
  return m;
}

}  // namespace

void KeyBox::extend(const KeyBox& other) {
  if (other.empty()) return;
  if (empty()) {
    *this = other;
    return;
  }
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::min(lo[a], other.lo[a]);
    hi[a] = std::max(hi[a], other.hi[a]);
  }
}

bool OccupancyGrid::fits(const KeyBox& box) {
  if (box.empty()) return true;
  double blocks = 1.0;
  for (int a = 0; a < 3; ++a)
    blocks *= static_cast<double>((box.hi[a] / kBlock) - (box.lo[a] / kBlock) + 1);
  return blocks <= kMaxBlocks;
}

OccupancyGrid::OccupancyGrid(const KeyBox& box, double resolution)
    : res_(resolution), inv_res_(1.0 / resolution) {
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw std::invalid_argument("OccupancyGrid: resolution = " + std::to_string(resolution) +
                                ", expected a finite cell size > 0 m");
  }
  if (!fits(box)) throw std::invalid_argument("OccupancyGrid: the box exceeds kMaxBlocks blocks");
  if (box.empty()) return;
  for (int a = 0; a < 3; ++a) {
    if (box.lo[a] < 0 || box.hi[a] >= kTreeKeys) {
      throw std::invalid_argument("OccupancyGrid: keys outside OctoMap's range [0, 65535]");
    }
    lo_[a] = box.lo[a] / kBlock * kBlock;
    blocks_[a] = box.hi[a] / kBlock - box.lo[a] / kBlock + 1;
    cells_[a] = kBlock * blocks_[a];
    offset_[a] = lo_[a] - kCentreKey;
  }
  index_.assign(static_cast<std::size_t>(blocks_[0]) * static_cast<std::size_t>(blocks_[1]) *
                    static_cast<std::size_t>(blocks_[2]),
                kEmpty | 1u);
}

void OccupancyGrid::set(int kx, int ky, int kz) {
  const int x = kx - lo_[0], y = ky - lo_[1], z = kz - lo_[2];
  if (x < 0 || y < 0 || z < 0 || x >= cells_[0] || y >= cells_[1] || z >= cells_[2]) {
    throw std::out_of_range("OccupancyGrid::set: key outside the grid's box");
  }
  if (finished_) throw std::logic_error("OccupancyGrid::set after finish()");
  std::uint32_t& id = index_[block_at(x / kBlock, y / kBlock, z / kBlock)];
  if (id & kEmpty) {
    id = static_cast<std::uint32_t>(words_.size() / kBlock);
    words_.resize(words_.size() + kBlock, 0);
    extent_.push_back(kWholeBlock);
  }
  words_[id * kBlock + static_cast<std::size_t>(z % kBlock)] |=
      std::uint64_t{1} << (kBlock * (y % kBlock) + x % kBlock);
}

// Chebyshev distance in blocks to the nearest stored block, capped at kMaxReach: exact along x
// by two sweeps, then along y and z as min over k of max(|k|, previous at k).
void OccupancyGrid::finish() {
  finished_ = true;
  const std::size_t n = index_.size();
  if (n == 0) return;
  std::vector<std::uint8_t> reach(n), previous;
  for (int z = 0; z < blocks_[2]; ++z) {
    for (int y = 0; y < blocks_[1]; ++y) {
      const std::size_t row = block_at(0, y, z);
      int run = kMaxReach;
      for (int x = 0; x < blocks_[0]; ++x) {
        run =
            (index_[row + static_cast<std::size_t>(x)] & kEmpty) ? std::min(kMaxReach, run + 1) : 0;
        reach[row + static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(run);
      }
      run = kMaxReach;
      for (int x = blocks_[0] - 1; x >= 0; --x) {
        run =
            (index_[row + static_cast<std::size_t>(x)] & kEmpty) ? std::min(kMaxReach, run + 1) : 0;
        std::uint8_t& r = reach[row + static_cast<std::size_t>(x)];
        r = static_cast<std::uint8_t>(std::min<int>(r, run));
      }
    }
  }
  for (int axis = 1; axis < 3; ++axis) {
    previous = reach;
    const std::ptrdiff_t stride =
        axis == 1 ? blocks_[0] : static_cast<std::ptrdiff_t>(blocks_[0]) * blocks_[1];
    for (int z = 0; z < blocks_[2]; ++z) {
      for (int y = 0; y < blocks_[1]; ++y) {
        for (int x = 0; x < blocks_[0]; ++x) {
          const std::size_t at = block_at(x, y, z);
          const int pos = axis == 1 ? y : z;
          int best = previous[at];
          for (int k = 1; k < best; ++k) {
            for (int side : {-1, 1}) {
              const int q = pos + side * k;
              if (q < 0 || q >= blocks_[axis]) continue;
              const int far = previous[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) +
                                                                side * k * stride)];
              best = std::min(best, std::max(k, far));
            }
          }
          reach[at] = static_cast<std::uint8_t>(best);
        }
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (index_[i] & kEmpty) index_[i] = kEmpty | std::max<std::uint32_t>(1u, reach[i]);
  }
  // The box of each stored block's occupied cells: z from its non-zero words, y and x from the
  // rows and columns of their union.
  for (std::size_t id = 0; id < extent_.size(); ++id) {
    const std::uint64_t* w = &words_[id * kBlock];
    std::uint64_t all = 0;
    int z0 = kBlock, z1 = -1;
    for (int z = 0; z < kBlock; ++z) {
      if (w[z] == 0) continue;
      all |= w[z];
      z0 = std::min(z0, z);
      z1 = z;
    }
    std::uint64_t columns = 0;
    int y0 = kBlock, y1 = -1;
    for (int y = 0; y < kBlock; ++y) {
      const std::uint64_t row = (all >> (kBlock * y)) & 0xFFu;
      if (row == 0) continue;
      columns |= row;
      y0 = std::min(y0, y);
      y1 = y;
    }
    int x0 = kBlock, x1 = -1;
    for (int x = 0; x < kBlock; ++x) {
      if (!((columns >> x) & 1u)) continue;
      x0 = std::min(x0, x);
      x1 = x;
    }
    extent_[id] =
        static_cast<std::uint32_t>(x0 | y0 << 3 | z0 << 6 | x1 << 9 | y1 << 12 | z1 << 15);
  }
}

std::size_t OccupancyGrid::memory_bytes() const {
  return index_.size() * sizeof(std::uint32_t) + words_.size() * sizeof(std::uint64_t) +
         extent_.size() * sizeof(std::uint32_t);
}

// Exact for cubes within one block; for larger ones only `empty` (outside the box) is certain.
OccupancyGrid::Fill OccupancyGrid::fill(const std::array<int, 3>& key, int size) const {
  std::array<int, 3> l{};
  for (int a = 0; a < 3; ++a) {
    l[a] = key[a] - lo_[a];
    if (l[a] + size <= 0 || l[a] >= cells_[a]) return Fill::empty;
  }
  if (size > kBlock) return Fill::mixed;
  const std::uint32_t id = index_[block_at(l[0] / kBlock, l[1] / kBlock, l[2] / kBlock)];
  if (id & kEmpty) return Fill::empty;
  const std::uint64_t* w = &words_[id * kBlock];
  const std::uint64_t mask = square_mask(size) << (kBlock * (l[1] % kBlock) + l[0] % kBlock);
  bool any = false, all = true;
  for (int z = l[2] % kBlock; z < l[2] % kBlock + size; ++z) {
    const std::uint64_t v = w[z] & mask;
    any = any || v != 0;
    all = all && v == mask;
  }
  return all ? Fill::full : (any ? Fill::mixed : Fill::empty);
}

// Appends the node's record of OctoMap's binary format (two bytes, two bits a child, low bit
// first as in OccupancyOcTreeBase::writeBinaryNode: 00 none, 01 occupied leaf, 11 inner node;
// then the inner children's records, depth first) when the node is mixed; a full or empty node
// leaves `out` as it was and its parent records it as a leaf or nothing. The root always has a
// record, as OctoMap never prunes it.
OccupancyGrid::Fill OccupancyGrid::write_node(const std::array<int, 3>& key, int size, bool root,
                                              std::string& out) const {
  const Fill f = fill(key, size);
  if (f != Fill::mixed || size == 1) return f;
  const std::size_t at = out.size();
  out.append(2, '\0');
  unsigned codes[2] = {0, 0};
  bool all_full = true, all_empty = true;
  const int half = size / 2;
  for (int i = 0; i < 8; ++i) {
    const std::array<int, 3> child{key[0] + (i & 1) * half, key[1] + ((i >> 1) & 1) * half,
                                   key[2] + ((i >> 2) & 1) * half};
    const Fill c = write_node(child, half, false, out);
    const unsigned code = c == Fill::full ? 2u : (c == Fill::mixed ? 3u : 0u);
    codes[i / 4] |= code << (2 * (i % 4));
    all_full = all_full && c == Fill::full;
    all_empty = all_empty && c == Fill::empty;
  }
  if (all_empty || (all_full && !root)) {
    out.resize(at);
    return all_empty ? Fill::empty : Fill::full;
  }
  out[at] = static_cast<char>(codes[0]);
  out[at + 1] = static_cast<char>(codes[1]);
  return Fill::mixed;
}

void OccupancyGrid::write_to(octomap::OcTree& tree) const {
  if (tree.getRoot() != nullptr || std::abs(tree.getResolution() - res_) > 1e-12) {
    throw std::logic_error("OccupancyGrid::write_to: expected an empty tree of the grid's cells");
  }
  if (words_.empty()) return;
  std::string stream;
  if (write_node({0, 0, 0}, kTreeKeys, true, stream) == Fill::empty) return;
  std::istringstream in(stream);
  tree.readBinaryData(in);
}

OccupancyGrid::Origin OccupancyGrid::origin_of(const Vec3& o) const {
  Origin out;
  out.p = o;
  out.inside = true;
  for (int a = 0; a < 3; ++a) {
    out.cell[a] = floor_to_int(o[a] * inv_res_) - offset_[a];
    out.inside =
        out.inside && static_cast<unsigned>(out.cell[a]) < static_cast<unsigned>(cells_[a]);
    out.to_low_face[a] = face(a, 0) - o[a];
  }
  return out;
}

double OccupancyGrid::cast(const Vec3& origin, const Vec3& dir, double max_range) const {
  if (words_.empty()) return kInf;
  return cast_from(origin_of(origin), dir, max_range);
}

void OccupancyGrid::cast(const Vec3& origin, const Vec3* dirs, std::size_t count, double max_range,
                         double* out) const {
  if (words_.empty()) {
    std::fill(out, out + count, kInf);
    return;
  }
  const Origin from = origin_of(origin);
  for (std::size_t i = 0; i < count; ++i)
    out[i] = cast_from(from, dirs[i], max_range);
}

double OccupancyGrid::cast_from(const Origin& origin, const Vec3& dir, double max_range) const {
  const Vec3& o = origin.p;
  // A zero component is taken as +1e-300: its faces are then met beyond any range (1e299 m
  // from a quarter-metre cell), which is what OcTree::castRay's "never" amounts to, and every
  // axis steps by +-1 without a case of its own.
  double d[3], inv[3];
  int c[3] = {origin.cell[0], origin.cell[1], origin.cell[2]};
  int step[3], up[3];  // up: 1 where the ray goes up the axis
  for (int a = 0; a < 3; ++a) {
    d[a] = dir[a] == 0.0 ? 1e-300 : dir[a];
    inv[a] = 1.0 / d[a];
    up[a] = d[a] > 0 ? 1 : 0;
    step[a] = 2 * up[a] - 1;
  }
  double t = 0.0;        // where the ray enters the current cell
  if (!origin.inside) {  // enter the box through its slabs
    double t_in = 0.0, t_out = max_range;
    int entry = -1;
    for (int a = 0; a < 3; ++a) {
      double t_lo = (face(a, 0) - o[a]) * inv[a], t_hi = (face(a, cells_[a]) - o[a]) * inv[a];
      if (!up[a]) std::swap(t_lo, t_hi);
      if (t_lo >= t_in) {
        t_in = t_lo;
        entry = a;
      }
      t_out = std::min(t_out, t_hi);
    }
    if (entry < 0 || t_in > t_out) return kInf;
    for (int a = 0; a < 3; ++a) {
      c[a] = a == entry ? (up[a] ? 0 : cells_[a] - 1)
                        : std::clamp(floor_to_int((o[a] + t_in * d[a]) * inv_res_) - offset_[a], 0,
                                     cells_[a] - 1);
    }
    t = t_in;
  }
  // Two DDAs (Amanatides & Woo) over the same ray: blocks, whose empty ones are crossed in one
  // step or in strides of their reach, and cells within the blocks that hold any, from where the
  // ray enters the box of the block's occupied cells. The ray crosses face i of axis e (the
  // lower face of cell i) at base[e] + i * delta[e]; next and block_next: the faces ahead of the
  // current cell and block.
  double base[3], delta[3], step_delta[3], block_step[3], inv_block_step[3], next[3], block_next[3];
  int b[3];
  const std::ptrdiff_t stride[3] = {1, blocks_[0],
                                    static_cast<std::ptrdiff_t>(blocks_[0]) * blocks_[1]};
  for (int e = 0; e < 3; ++e) {
    base[e] = origin.to_low_face[e] * inv[e];
    delta[e] = res_ * inv[e];
    step_delta[e] = step[e] * delta[e];  // > 0: from one face to the next
    block_step[e] = kBlock * step_delta[e];
    inv_block_step[e] = 1.0 / block_step[e];
    b[e] = c[e] / kBlock;
    block_next[e] = base[e] + kBlock * (b[e] + up[e]) * delta[e];
  }
  std::ptrdiff_t at = static_cast<std::ptrdiff_t>(block_at(b[0], b[1], b[2]));
  int entered = -1;  // the axis the last block step crossed; -1: the cells c are current
  // On from block b: to the next block, or out of the cube of the r - 1 blocks around b that
  // are all empty. False when the ray leaves the grid or max_range first.
  auto next_block = [&](int r) {
    int a;
    if (r <= 1) {
      a = nearest_axis(block_next);
      t = std::max(t, block_next[a]);
      if (t > max_range) return false;
      b[a] += step[a];
      if (static_cast<unsigned>(b[a]) >= static_cast<unsigned>(blocks_[a])) return false;
      at += step[a] * stride[a];
      block_next[a] += block_step[a];
    } else {
      double leave[3];
      for (int e = 0; e < 3; ++e)
        leave[e] = block_next[e] + (r - 1) * block_step[e];
      a = nearest_axis(leave);
      t = std::max(t, leave[a]);
      if (t > max_range) return false;
      for (int e = 0; e < 3; ++e) {  // the block faces crossed on each axis by t
        const int k =
            e == a ? r
                   : (t < block_next[e] ? 0
                                        : std::min(r - 1, 1 + static_cast<int>((t - block_next[e]) *
                                                                               inv_block_step[e])));
        b[e] += step[e] * k;
        if (static_cast<unsigned>(b[e]) >= static_cast<unsigned>(blocks_[e])) return false;
        at += step[e] * k * stride[e];
        block_next[e] += k * block_step[e];
      }
    }
    entered = a;
    return true;
  };
  for (;;) {
    const std::uint32_t id = index_[static_cast<std::size_t>(at)];
    if (id & kEmpty) {
      if (!next_block(static_cast<int>(id & ~kEmpty))) return kInf;
      continue;
    }
    // The box of the block's occupied cells, local cells lo to hi on each axis: where the ray
    // is in it, if at all. Counted from the block's face behind the ray, the box spans cells
    // m_lo to m_hi (lo to hi going up the axis, 7 - hi to 7 - lo going down).
    const std::uint32_t box = extent_[id];
    double t_in = t, t_out = max_range;
    int in_axis = -1;
    for (int e = 0; e < 3; ++e) {
      const int lo = static_cast<int>((box >> (3 * e)) & 7u);
      const int hi = static_cast<int>((box >> (3 * e + 9)) & 7u);
      if (dir[e] == 0.0) {
        // The ray stays in one layer of cells on this axis: in the box's range or not. (Its
        // 1e300-scaled face distances differ by rounding from zero where the ray runs along a
        // face, and would decide wrongly.)
        const int layer = c[e] - kBlock * b[e];
        if (layer < lo || layer > hi) t_in = kInf;
        continue;
      }
      const int m_lo = up[e] ? lo : kBlock - 1 - hi, m_hi = up[e] ? hi : kBlock - 1 - lo;
      const double behind = block_next[e] - block_step[e];
      const double t_lo = behind + m_lo * step_delta[e];
      if (t_lo > t_in) {
        t_in = t_lo;
        in_axis = e;
      }
      t_out = std::min(t_out, behind + (m_hi + 1) * step_delta[e]);
    }
    if (t_in > t_out) {  // passes the occupied cells by: on to the next block
      if (!next_block(1)) return kInf;
      continue;
    }
    if (in_axis >= 0 || entered >= 0) {  // the cells where the ray comes into the box
      const int from = in_axis >= 0 ? in_axis : entered;
      t = t_in;
      for (int e = 0; e < 3; ++e) {
        const int lo = kBlock * b[e] + static_cast<int>((box >> (3 * e)) & 7u);
        const int hi = kBlock * b[e] + static_cast<int>((box >> (3 * e + 9)) & 7u);
        c[e] = e == from
                   ? (up[e] ? lo : hi)
                   : std::clamp(floor_to_int((o[e] + t * d[e]) * inv_res_) - offset_[e], lo, hi);
      }
    }
    entered = -1;
    // Cell by cell through the box, in the block's own coordinates l (0 to 7): the cell's bit is
    // bit l0 + 8 l1 of word l2. Past t_out there is no occupied cell in this block.
    int l[3];
    for (int e = 0; e < 3; ++e) {
      next[e] = base[e] + (c[e] + up[e]) * delta[e];
      l[e] = c[e] - kBlock * b[e];
    }
    const std::uint64_t* w = &words_[static_cast<std::size_t>(id) * kBlock];
    int bit = l[0] + kBlock * l[1];
    const int bit_step[3] = {step[0], kBlock * step[1], 0};
    for (;;) {
      if ((w[l[2]] >> bit) & 1u) return t;
      const int a = nearest_axis(next);
      t = std::max(t, next[a]);
      if (t > t_out) break;
      next[a] += step_delta[a];
      l[a] += step[a];
      bit += bit_step[a];
      if (static_cast<unsigned>(l[a]) >= static_cast<unsigned>(kBlock)) break;
    }
    if (t > max_range) return kInf;
    if (!next_block(1)) return kInf;
  }
}

}  // namespace auvnav::maps::detail
