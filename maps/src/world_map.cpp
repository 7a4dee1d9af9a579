#include <algorithm>
#include <cmath>
#include <dynamicEDT3D/dynamicEDTOctomap.h>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/octree_io.hpp>
#include <auvnav/maps/world_map.hpp>

#include "occupancy_grid.hpp"

namespace auvnav::maps {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Above this many cells the dense distance field (24 bytes a cell) is not built and map-only
// distances fall back to FCL's distance(), which is exact but costs hundreds of microseconds.
constexpr double kMaxDistanceFieldCells = 64e6;
// The seabed in the paper's nearest-obstacle summary: a sphere this large tangent to the bottom
// reads as a surface to a state that knows only spheres.
constexpr double kSeabedRadius = 5.0;  // m

octomap::point3d to_point(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
Vec3 to_vec(const octomap::point3d& p) {
  return {p.x(), p.y(), p.z()};
}

std::string describe(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

fcl::Transform3d pose_along(const Vec3& center, const Vec3& axis) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = center;
  tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), axis).toRotationMatrix();
  return tf;
}

// The hull as an FCL capsule (axis along local z) and its pose.
struct FclCapsule {
  fcl::Capsuled shape;
  fcl::Transform3d pose;
  explicit FclCapsule(const Capsule& c)
      : shape(c.radius, std::max((c.b - c.a).norm(), 1e-9)),
        pose(pose_along(0.5 * (c.a + c.b), (c.b - c.a).norm() > 1e-12
                                               ? Vec3((c.b - c.a).normalized())
                                               : Vec3::UnitZ())) {}
};

// Signed distance between the hull and a box or cylinder through FCL (GJK, about 1e-5 m). FCL
// 0.7's signed-distance option does not report penetration for these pairs, so in contact the
// depth comes from collide() with contacts.
double fcl_signed_distance(const Capsule& hull, const fcl::CollisionGeometryd& shape,
                           const fcl::Transform3d& pose) {
  const FclCapsule cap(hull);
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&cap.shape, cap.pose, &shape, pose, request, result);
  if (result.min_distance > 0) return result.min_distance;
  fcl::CollisionRequestd contact_request(1, /*enable_contact=*/true);
  fcl::CollisionResultd contact;
  fcl::collide(&cap.shape, cap.pose, &shape, pose, contact_request, contact);
  if (contact.numContacts() == 0) return 0.0;  // touching
  return -contact.getContact(0).penetration_depth;
}

double angle_above_horizontal(const Vec3& d) {
  return std::atan2(-d.z(), std::hypot(d.x(), d.y()));
}

}  // namespace

// Everything that does not move: built once, shared by copies of the map (read-only).
struct WorldMap::Static {
  Bounds bounds;
  double resolution = 0.0;
  double field_range = 0.0;
  std::vector<Shape> shapes;
  std::optional<Seabed> seabed;
  double seabed_bound_factor = 1.0;  // 1 / sqrt(1 + steepest slope^2)
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> fcl_shapes;  // null for spheres
  std::vector<fcl::Transform3d> fcl_poses;
  std::shared_ptr<octomap::OcTree> all;         // shapes rasterized + map files
  std::shared_ptr<octomap::OcTree> map_only;    // map files; null without them
  std::shared_ptr<fcl::OcTreed> fcl_map_only;   // FCL's view of map_only
  std::unique_ptr<DynamicEDTOctomap> field;     // distances to map_only; null if too large
  std::unique_ptr<detail::OccupancyGrid> grid;  // `all` for rays; null if too large

  double map_only_distance(const Vec3& p) const;  // to the nearest map cell surface, >= 0
  double seabed_distance(const Vec3& p) const {   // signed; +inf without a seabed
    return seabed ? signed_distance(*seabed, p) : kInf;
  }
  // The least seabed distance of the hull's axis sampled every 0.2 m, less the hull's radius.
  double seabed_clearance(const Capsule& hull) const;
  // Entry distance into the first occupied cell of `all` along the unit `dir`, +inf if none
  // within max_range; 0 from an occupied start cell.
  double static_ray(const Vec3& origin, const Vec3& dir, double max_range) const;
};

double WorldMap::Static::map_only_distance(const Vec3& p) const {
  if (!map_only) return kInf;
  if (field) {
    const float d = field->getDistance(to_point(p));
    if (d < 0) return field_range;  // outside the field's box
    return std::max(0.0, static_cast<double>(d) - 0.5 * resolution);
  }
  // FCL distance() segfaults on an empty OcTree (FCL 0.7): guard it.
  if (map_only->getNumLeafNodes() == 0) return kInf;
  fcl::Sphered probe(1e-6);
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = p;
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&probe, tf, fcl_map_only.get(), fcl::Transform3d::Identity(), request, result);
  return std::max(0.0, result.min_distance);
}

double WorldMap::Static::seabed_clearance(const Capsule& hull) const {
  if (!seabed) return kInf;
  const int n = 1 + static_cast<int>(std::ceil((hull.b - hull.a).norm() / 0.2));
  double best = kInf;
  for (int i = 0; i <= n; ++i)
    best = std::min(best, signed_distance(*seabed, hull.a + (hull.b - hull.a) * (double(i) / n)));
  return best - hull.radius;
}

namespace {

void validate_spec(const WorldSpec& spec) {
  const Bounds& b = spec.bounds;
  if (!b.min.allFinite() || !b.max.allFinite() || !(b.max.array() > b.min.array()).all()) {
    throw std::invalid_argument("world bounds " + describe(b.min) + " to " + describe(b.max) +
                                ": expected finite corners with max > min on every axis");
  }
  if (!std::isfinite(spec.resolution) || spec.resolution <= 0 || spec.resolution > 10) {
    throw std::invalid_argument("world resolution = " + std::to_string(spec.resolution) +
                                ": expected a cell size in (0, 10] m");
  }
  if (!std::isfinite(spec.distance_field_range) || spec.distance_field_range <= 0) {
    throw std::invalid_argument("world distance_field_range = " +
                                std::to_string(spec.distance_field_range) + ": expected > 0 m");
  }
  for (std::size_t i = 0; i < spec.shapes.size(); ++i) {
    const std::string what =
        "static obstacle " + std::to_string(i) + " (" + shape_kind(spec.shapes[i]) + ")";
    validate_shape(spec.shapes[i], what);
    const Bounds box = bounding_box(spec.shapes[i]);
    const Vec3 center = 0.5 * (box.min + box.max);
    if (!b.contains(center)) {
      throw std::invalid_argument(what + " centred at " + describe(center) +
                                  " lies outside the workspace " + describe(b.min) + " to " +
                                  describe(b.max));
    }
  }
  if (spec.seabed) validate_seabed(*spec.seabed, "seabed");
  for (std::size_t i = 0; i < spec.moving.size(); ++i) {
    const MovingSphere& m = spec.moving[i];
    const std::string what = "moving obstacle " + std::to_string(i);
    if (!m.motion) throw std::invalid_argument(what + ": no motion given");
    if (!std::isfinite(m.radius) || m.radius <= 0) {
      throw std::invalid_argument(what + ": radius = " + std::to_string(m.radius) +
                                  ", expected a finite value > 0 m");
    }
    if (const auto* track = dynamic_cast<const BackAndForth*>(m.motion.get())) {
      for (const Vec3& end : {track->a(), track->b()}) {
        if (!(end.array() - m.radius >= b.min.array() - 1e-9).all() ||
            !(end.array() + m.radius <= b.max.array() + 1e-9).all()) {
          throw std::invalid_argument(what + ": its track reaches " + describe(end) +
                                      ", where a sphere of radius " + std::to_string(m.radius) +
                                      " m leaves the workspace");
        }
      }
    }
  }
}

// The keys of the cells that rasterize() may mark: the shape's bounding box clipped to the
// workspace (empty when they do not meet).
detail::KeyBox shape_keys(const Shape& shape, const Bounds& world, const octomap::OcTree& tree) {
  const Bounds box = bounding_box(shape);
  const Vec3 lo = box.min.cwiseMax(world.min), hi = box.max.cwiseMin(world.max);
  detail::KeyBox keys;
  if (!(hi.array() >= lo.array()).all()) return keys;
  const octomap::OcTreeKey k0 = tree.coordToKey(to_point(lo)), k1 = tree.coordToKey(to_point(hi));
  for (int a = 0; a < 3; ++a) {
    keys.lo[a] = k0[static_cast<unsigned>(a)];
    keys.hi[a] = k1[static_cast<unsigned>(a)];
  }
  return keys;
}

// Decides a cell centre against a box or cylinder by a margin test in the shape's own frame, and
// leaves to signed_distance() only the centres within kMargin of the surface: the same cells as
// signed_distance() <= 0 everywhere (the margin is far above the rounding of either), in a
// fraction of the time.
constexpr double kMargin = 1e-7;  // m
enum class Side { inside, outside, near };
Side classify(double gap) {  // gap: the largest excess over the shape's extent, m
  return gap < -kMargin ? Side::inside : (gap > kMargin ? Side::outside : Side::near);
}

// Marks (mark(key)) every cell whose centre lies inside the shape or on its surface, clipped to
// the workspace.
template <class Mark>
void rasterize(const Shape& shape, const Bounds& world, const octomap::OcTree& tree, Mark&& mark) {
  const detail::KeyBox keys = shape_keys(shape, world, tree);
  if (keys.empty()) return;
  const Vec3 lo = bounding_box(shape).min.cwiseMax(world.min),
             hi = bounding_box(shape).max.cwiseMin(world.max);
  auto key = [](int i, int j, int k) {
    return octomap::OcTreeKey(static_cast<octomap::key_type>(i), static_cast<octomap::key_type>(j),
                              static_cast<octomap::key_type>(k));
  };
  // Box and cylinder centres are taken as OcTree::keyToCoord(key) gives them (floats).
  auto centre = [&](int i) {
    return static_cast<double>(
        static_cast<float>(tree.keyToCoord(static_cast<octomap::key_type>(i))));
  };
  auto exact = [&](int i, int j, int k) {
    const octomap::OcTreeKey cell = key(i, j, k);
    if (signed_distance(shape, to_vec(tree.keyToCoord(cell))) <= 0) mark(cell);
  };
  if (const auto* sphere = std::get_if<Sphere>(&shape)) {
    for (int i = keys.lo[0]; i <= keys.hi[0]; ++i) {
      const double x = tree.keyToCoord(static_cast<octomap::key_type>(i));
      for (int j = keys.lo[1]; j <= keys.hi[1]; ++j) {
        const double y = tree.keyToCoord(static_cast<octomap::key_type>(j));
        // The column's z range in closed form.
        const double dx = x - sphere->center.x(), dy = y - sphere->center.y();
        const double h2 = sphere->radius * sphere->radius - dx * dx - dy * dy;
        if (h2 < 0) continue;
        const double h = std::sqrt(h2);
        const double z_lo = std::max(sphere->center.z() - h, lo.z()),
                     z_hi = std::min(sphere->center.z() + h, hi.z());
        if (z_hi < z_lo) continue;
        const int kz0 = tree.coordToKey(z_lo), kz1 = tree.coordToKey(z_hi);
        for (int k = kz0; k <= kz1; ++k) {
          const double z = tree.keyToCoord(static_cast<octomap::key_type>(k));
          if (dx * dx + dy * dy + (z - sphere->center.z()) * (z - sphere->center.z()) <=
              sphere->radius * sphere->radius) {
            mark(key(i, j, k));
          }
        }
      }
    }
  } else if (const auto* box = std::get_if<Box>(&shape)) {
    const double c = std::cos(box->yaw), s = std::sin(box->yaw);
    const Vec3& h = box->half_extents;
    for (int i = keys.lo[0]; i <= keys.hi[0]; ++i) {
      const double dx = centre(i) - box->center.x();
      for (int j = keys.lo[1]; j <= keys.hi[1]; ++j) {
        const double dy = centre(j) - box->center.y();
        const Side column = classify(
            std::max(std::abs(c * dx + s * dy) - h.x(), std::abs(-s * dx + c * dy) - h.y()));
        if (column == Side::outside) continue;
        for (int k = keys.lo[2]; k <= keys.hi[2]; ++k) {
          const Side cell = classify(std::abs(centre(k) - box->center.z()) - h.z());
          if (cell == Side::outside) continue;
          if (column == Side::inside && cell == Side::inside) {
            mark(key(i, j, k));
          } else {
            exact(i, j, k);
          }
        }
      }
    }
  } else {
    const auto& cyl = std::get<Cylinder>(shape);
    for (int i = keys.lo[0]; i <= keys.hi[0]; ++i) {
      for (int j = keys.lo[1]; j <= keys.hi[1]; ++j) {
        for (int k = keys.lo[2]; k <= keys.hi[2]; ++k) {
          const Vec3 d = Vec3(centre(i), centre(j), centre(k)) - cyl.center;
          const double along = d.dot(cyl.axis);
          const Side side = classify(std::max(std::abs(along) - cyl.half_length,
                                              (d - along * cyl.axis).norm() - cyl.radius));
          if (side == Side::inside) {
            mark(key(i, j, k));
          } else if (side == Side::near) {
            exact(i, j, k);
          }
        }
      }
    }
  }
}

// The seabed in the tree: the cells whose centres lie at most kSeabedShell below the bottom (the
// surface is what the sonar sees; a solid to the workspace's floor would cost cells for nothing).
constexpr double kSeabedShell = 2.0;  // m

detail::KeyBox seabed_keys(const Seabed& bed, const Bounds& world, const octomap::OcTree& tree) {
  detail::KeyBox keys;
  // The bottom's highest point is at most the flat depth less every term's height.
  double top = bed.depth;
  for (const SeabedRidge& r : bed.ridges)
    top -= r.height;
  for (const SeabedMound& m : bed.mounds)
    top -= m.height;
  const Vec3 lo(world.min.x(), world.min.y(), std::max(world.min.z(), top));
  const Vec3 hi(world.max.x(), world.max.y(), std::min(world.max.z(), bed.depth + kSeabedShell));
  if (hi.z() < lo.z()) return keys;
  const octomap::OcTreeKey k0 = tree.coordToKey(to_point(lo)), k1 = tree.coordToKey(to_point(hi));
  for (int a = 0; a < 3; ++a) {
    keys.lo[a] = k0[static_cast<unsigned>(a)];
    keys.hi[a] = k1[static_cast<unsigned>(a)];
  }
  return keys;
}

template <class Mark>
void rasterize_seabed(const Seabed& bed, const Bounds& world, const octomap::OcTree& tree,
                      Mark&& mark) {
  const detail::KeyBox keys = seabed_keys(bed, world, tree);
  if (keys.empty()) return;
  auto coord = [&](int i) { return tree.keyToCoord(static_cast<octomap::key_type>(i)); };
  for (int i = keys.lo[0]; i <= keys.hi[0]; ++i) {
    for (int j = keys.lo[1]; j <= keys.hi[1]; ++j) {
      const double bottom = bed.depth_at(coord(i), coord(j));
      for (int k = keys.lo[2]; k <= keys.hi[2]; ++k) {
        const double z = coord(k);
        if (z >= bottom && z <= bottom + kSeabedShell) {
          mark(octomap::OcTreeKey(static_cast<octomap::key_type>(i),
                                  static_cast<octomap::key_type>(j),
                                  static_cast<octomap::key_type>(k)));
        }
      }
    }
  }
}

// Calls cell(key of `into`) for every occupied cell of a loaded file (same resolution), pruned
// leaves expanded into cells.
template <class Cell>
void for_each_occupied_cell(const octomap::OcTree& from, const octomap::OcTree& into, Cell&& cell) {
  const double res = into.getResolution();
  for (auto it = from.begin_leafs(); it != from.end_leafs(); ++it) {
    if (!from.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const int n = std::max(1, static_cast<int>(std::lround(size / res)));
    const Vec3 corner = to_vec(it.getCoordinate()) - Vec3::Constant(0.5 * size - 0.5 * res);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          cell(into.coordToKey(to_point(corner + res * Vec3(a, b, c))));
        }
  }
}

// The keys for_each_occupied_cell() visits (the map is monotonic: the extreme cells bound it).
detail::KeyBox file_keys(const octomap::OcTree& from, const octomap::OcTree& into) {
  const double res = into.getResolution();
  detail::KeyBox keys;
  for (auto it = from.begin_leafs(); it != from.end_leafs(); ++it) {
    if (!from.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const int n = std::max(1, static_cast<int>(std::lround(size / res)));
    const Vec3 corner = to_vec(it.getCoordinate()) - Vec3::Constant(0.5 * size - 0.5 * res);
    const octomap::OcTreeKey k0 = into.coordToKey(to_point(corner)),
                             k1 = into.coordToKey(to_point(corner + res * Vec3::Constant(n - 1)));
    detail::KeyBox leaf;
    for (int a = 0; a < 3; ++a) {
      leaf.lo[a] = k0[static_cast<unsigned>(a)];
      leaf.hi[a] = k1[static_cast<unsigned>(a)];
    }
    keys.extend(leaf);
  }
  return keys;
}

// Copies the occupied cells of a loaded file into `into` (same resolution).
void merge_occupied(const octomap::OcTree& from, octomap::OcTree& into) {
  const float occupied = into.getClampingThresMaxLog();
  for_each_occupied_cell(
      from, into, [&](const octomap::OcTreeKey& k) { into.setNodeValue(k, occupied, true); });
}

}  // namespace

WorldMap::WorldMap(const WorldSpec& spec) : moving_(spec.moving) {
  validate_spec(spec);
  auto s = std::make_shared<Static>();
  s->bounds = spec.bounds;
  s->resolution = spec.resolution;
  s->field_range = spec.distance_field_range;
  s->shapes = spec.shapes;
  s->seabed = spec.seabed;
  if (s->seabed) s->seabed_bound_factor = 1.0 / std::hypot(1.0, s->seabed->max_slope());
  s->all = std::make_shared<octomap::OcTree>(spec.resolution);
  for (const Shape& shape : spec.shapes) {
    if (const auto* b = std::get_if<Box>(&shape)) {
      s->fcl_shapes.push_back(std::make_shared<fcl::Boxd>(2.0 * b->half_extents));
      fcl::Transform3d tf = fcl::Transform3d::Identity();
      tf.translation() = b->center;
      tf.linear() = Eigen::AngleAxisd(b->yaw, Vec3::UnitZ()).toRotationMatrix();
      s->fcl_poses.push_back(tf);
    } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
      s->fcl_shapes.push_back(std::make_shared<fcl::Cylinderd>(c->radius, 2.0 * c->half_length));
      s->fcl_poses.push_back(pose_along(c->center, c->axis));
    } else {
      s->fcl_shapes.push_back(nullptr);
      s->fcl_poses.push_back(fcl::Transform3d::Identity());
    }
  }
  std::vector<std::unique_ptr<octomap::OcTree>> files;
  if (!spec.map_files.empty()) {
    s->map_only = std::make_shared<octomap::OcTree>(spec.resolution);
    for (const auto& file : spec.map_files) {
      std::unique_ptr<octomap::OcTree> loaded = load_octree(file);
      if (std::abs(loaded->getResolution() - spec.resolution) > 1e-9) {
        throw std::runtime_error(file.string() + ": resolution " +
                                 std::to_string(loaded->getResolution()) +
                                 " m differs from the world's " + std::to_string(spec.resolution) +
                                 " m: expected equal (set the world resolution to the file's)");
      }
      merge_occupied(*loaded, *s->map_only);
      files.push_back(std::move(loaded));
    }
    s->map_only->updateInnerOccupancy();
    s->map_only->prune();
    s->fcl_map_only =
        std::make_shared<fcl::OcTreed>(std::shared_ptr<const octomap::OcTree>(s->map_only));
    const Vec3 extent = spec.bounds.max - spec.bounds.min;
    const double cells = (extent / spec.resolution).prod();
    if (cells <= kMaxDistanceFieldCells) {
      const auto range = static_cast<float>(spec.distance_field_range);  // metres
      s->field = std::make_unique<DynamicEDTOctomap>(
          range, s->map_only.get(), to_point(spec.bounds.min), to_point(spec.bounds.max), false);
      s->field->update();
    }
  }
  // The static tree: through the occupancy grid (which then serves the rays) when its box is
  // small enough, else cell by cell into the tree (castRay serves the rays).
  detail::KeyBox keys;
  for (const Shape& shape : spec.shapes)
    keys.extend(shape_keys(shape, spec.bounds, *s->all));
  for (const auto& file : files)
    keys.extend(file_keys(*file, *s->all));
  if (spec.seabed) keys.extend(seabed_keys(*spec.seabed, spec.bounds, *s->all));
  if (!keys.empty()) {  // slack: the boxes' keys come from float corners, spheres' columns not
    for (int a = 0; a < 3; ++a) {
      keys.lo[a] = std::max(0, keys.lo[a] - 1);
      keys.hi[a] = std::min(65535, keys.hi[a] + 1);
    }
  }
  if (detail::OccupancyGrid::fits(keys)) {
    auto grid = std::make_unique<detail::OccupancyGrid>(keys, spec.resolution);
    auto mark = [&](const octomap::OcTreeKey& k) { grid->set(k[0], k[1], k[2]); };
    for (const Shape& shape : spec.shapes)
      rasterize(shape, spec.bounds, *s->all, mark);
    for (const auto& file : files)
      for_each_occupied_cell(*file, *s->all, mark);
    if (spec.seabed) rasterize_seabed(*spec.seabed, spec.bounds, *s->all, mark);
    grid->finish();
    grid->write_to(*s->all);
    s->grid = std::move(grid);
  } else {
    octomap::OcTree& all = *s->all;
    const float occupied = all.getClampingThresMaxLog();
    auto mark = [&](const octomap::OcTreeKey& k) { all.setNodeValue(k, occupied, true); };
    for (const Shape& shape : spec.shapes)
      rasterize(shape, spec.bounds, all, mark);
    for (const auto& file : files)
      merge_occupied(*file, all);
    if (spec.seabed) rasterize_seabed(*spec.seabed, spec.bounds, all, mark);
    all.updateInnerOccupancy();
    all.prune();
  }
  static_ = std::move(s);
  set_time(0.0);
}

WorldMap::~WorldMap() = default;
WorldMap::WorldMap(const WorldMap&) = default;
WorldMap& WorldMap::operator=(const WorldMap&) = default;
WorldMap::WorldMap(WorldMap&&) noexcept = default;
WorldMap& WorldMap::operator=(WorldMap&&) noexcept = default;

const Bounds& WorldMap::bounds() const {
  return static_->bounds;
}
double WorldMap::resolution() const {
  return static_->resolution;
}
const std::vector<Shape>& WorldMap::shapes() const {
  return static_->shapes;
}
bool WorldMap::has_map_content() const {
  return static_->map_only != nullptr;
}
const std::optional<Seabed>& WorldMap::seabed() const {
  return static_->seabed;
}
const octomap::OcTree& WorldMap::octree() const {
  return *static_->all;
}

void WorldMap::set_time(double t) {
  time_ = t;
  moving_now_.resize(moving_.size());
  for (std::size_t i = 0; i < moving_.size(); ++i)
    moving_now_[i] = moving_[i].at(t);
}

double WorldMap::clearance(const Capsule& hull) const {
  const Static& s = *static_;
  double best = kInf;
  for (std::size_t i = 0; i < s.shapes.size(); ++i) {
    if (const auto* sphere = std::get_if<Sphere>(&s.shapes[i])) {
      best = std::min(best, signed_distance(hull, *sphere));
    } else {
      best = std::min(best, fcl_signed_distance(hull, *s.fcl_shapes[i], s.fcl_poses[i]));
    }
  }
  for (const Sphere& m : moving_now_)
    best = std::min(best, signed_distance(hull, m));
  best = std::min(best, s.seabed_clearance(hull));
  if (s.map_only) {
    // Sample the hull's axis at half-cell spacing: the map is no finer than its cells.
    const double len = (hull.b - hull.a).norm();
    const int n = 1 + static_cast<int>(std::ceil(len / (0.5 * s.resolution)));
    for (int i = 0; i <= n; ++i) {
      const Vec3 p = hull.a + (hull.b - hull.a) * (static_cast<double>(i) / n);
      best = std::min(best, std::max(0.0, s.map_only_distance(p) - hull.radius));
    }
  }
  return best;
}

bool WorldMap::in_collision(const Capsule& hull) const {
  const Static& s = *static_;
  for (std::size_t i = 0; i < s.shapes.size(); ++i) {
    if (const auto* sphere = std::get_if<Sphere>(&s.shapes[i])) {
      if (signed_distance(hull, *sphere) <= 0) return true;
    } else if (fcl_signed_distance(hull, *s.fcl_shapes[i], s.fcl_poses[i]) <= 0) {
      return true;
    }
  }
  for (const Sphere& m : moving_now_) {
    if (signed_distance(hull, m) <= 0) return true;
  }
  if (s.seabed_clearance(hull) <= 0) return true;
  if (s.fcl_map_only && s.map_only->getNumLeafNodes() > 0) {
    const FclCapsule cap(hull);
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&cap.shape, cap.pose, s.fcl_map_only.get(), fcl::Transform3d::Identity(), request,
                 result);
    if (result.isCollision()) return true;
  }
  return false;
}

namespace {

// The centre of the sphere of `radius` tangent to the surface at its point nearest `point`, on
// the obstacle's side (`distance` < 0: the point is inside); `fallback` points inward when the
// point lies on the surface.
Vec3 tangent_centre(const Vec3& surface, const Vec3& point, double distance, double radius,
                    const Vec3& fallback) {
  const Vec3 to_surface = surface - point;
  const double n = to_surface.norm();
  const Vec3 inward = n > 1e-12 ? Vec3((distance >= 0 ? 1.0 : -1.0) * to_surface / n) : fallback;
  return surface + radius * inward;
}

// The point of the sphere (centre, radius) nearest to `point`; straight above the centre when the
// point is at the centre.
Vec3 on_sphere(const Vec3& centre, double radius, const Vec3& point) {
  const Vec3 d = point - centre;
  const double n = d.norm();
  return centre + radius * (n > 1e-12 ? Vec3(d / n) : Vec3(-Vec3::UnitZ()));
}

}  // namespace

std::vector<NearbyObstacle> WorldMap::nearest(const Vec3& point, std::size_t k) const {
  const Static& s = *static_;
  std::vector<NearbyObstacle> out;
  out.reserve(s.shapes.size() + moving_now_.size() + 1);
  auto add = [&](NearbyObstacle o) {
    const Vec3 d = o.center - point;
    o.bearing = std::atan2(d.y(), d.x());
    o.elevation = angle_above_horizontal(d);
    out.push_back(o);
  };
  for (std::size_t i = 0; i < s.shapes.size(); ++i) {
    NearbyObstacle o;
    o.source = NearbyObstacle::Source::shape;
    o.index = static_cast<int>(i);
    if (const auto* sphere = std::get_if<Sphere>(&s.shapes[i])) {
      o.center = sphere->center;
      o.radius = sphere->radius;
      o.distance = signed_distance(point, *sphere);
      o.surface = on_sphere(o.center, o.radius, point);
    } else {
      o.distance = signed_distance(s.shapes[i], point);
      o.radius = equivalent_radius(s.shapes[i]);
      o.surface = nearest_surface_point(s.shapes[i], point);
      o.center = tangent_centre(o.surface, point, o.distance, o.radius, Vec3::UnitX());
    }
    add(o);
  }
  for (std::size_t i = 0; i < moving_now_.size(); ++i) {
    NearbyObstacle o;
    o.source = NearbyObstacle::Source::moving;
    o.index = static_cast<int>(i);
    o.center = moving_now_[i].center;
    o.radius = moving_now_[i].radius;
    o.velocity = moving_[i].motion->velocity(time_);
    o.distance = signed_distance(point, moving_now_[i]);
    o.surface = on_sphere(o.center, o.radius, point);
    add(o);
  }
  if (s.seabed) {
    // The bottom as the sphere of kSeabedRadius tangent to it at the nearest surface point.
    NearbyObstacle o;
    o.source = NearbyObstacle::Source::seabed;
    const Vec3 surface = nearest_surface_point(*s.seabed, point);  // one search for both
    const double gap = (point - surface).norm();
    o.distance = point.z() > s.seabed->depth_at(point.x(), point.y()) ? -gap : gap;
    o.radius = kSeabedRadius;
    o.center = tangent_centre(surface, point, o.distance, o.radius, Vec3::UnitZ());
    o.surface = surface;
    add(o);
  }
  if (s.field) {
    // Map-only content: the nearest occupied cell, as a sphere of the cell's extent.
    float d = 0;
    octomap::point3d cell;
    s.field->getDistanceAndClosestObstacle(to_point(point), d, cell);
    if (d >= 0 && d < s.field->getMaxDist()) {  // at the range there may be no closest cell
      NearbyObstacle o;
      o.source = NearbyObstacle::Source::map_cell;
      o.center = to_vec(cell);
      o.radius = 0.5 * s.resolution;
      o.distance = (point - o.center).norm() - o.radius;
      o.surface = on_sphere(o.center, o.radius, point);
      add(o);
    }
  }
  const std::size_t n = std::min(k, out.size());
  std::partial_sort(
      out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), out.end(),
      [](const NearbyObstacle& a, const NearbyObstacle& b) { return a.distance < b.distance; });
  out.resize(n);
  return out;
}

namespace {

// Distance along the unit `dir` to the first of `spheres` ahead, +infinity if none; 0 inside one.
double first_sphere(const std::vector<Sphere>& spheres, const Vec3& origin, const Vec3& dir) {
  double best = kInf;
  for (const Sphere& m : spheres) {  // ray-sphere in closed form
    const Vec3 oc = origin - m.center;
    const double b = oc.dot(dir), c = oc.squaredNorm() - m.radius * m.radius;
    if (c <= 0) return 0.0;  // inside
    const double disc = b * b - c;
    if (disc < 0) continue;
    const double t = -b - std::sqrt(disc);
    if (t >= 0) best = std::min(best, t);
  }
  return best;
}

void check_ray(const Vec3& origin, double max_range, const char* what) {
  if (!origin.allFinite()) {
    throw std::invalid_argument(std::string(what) + ": origin " + describe(origin) +
                                ", expected finite coordinates");
  }
  if (!(max_range >= 0) || std::isinf(max_range)) {
    throw std::invalid_argument(std::string(what) + ": max_range = " + std::to_string(max_range) +
                                ", expected a finite range >= 0 m");
  }
}

}  // namespace

double WorldMap::Static::static_ray(const Vec3& origin, const Vec3& dir, double max_range) const {
  if (grid) return grid->cast(origin, dir, max_range);
  // A world too large for the grid: OctoMap's castRay, which answers from the start cell at
  // once (so that case is asked first) and takes max_range <= 0 for no limit.
  const octomap::OcTree& tree = *all;
  const octomap::OcTreeNode* start = tree.search(to_point(origin));
  if (start && tree.isNodeOccupied(start)) return 0.0;
  octomap::point3d end;
  if (max_range > 0 &&
      tree.castRay(to_point(origin), to_point(dir), end, /*ignoreUnknownCells=*/true, max_range)) {
    octomap::point3d hit;
    const bool surface = tree.getRayIntersection(to_point(origin), to_point(dir), end, hit);
    return ((surface ? to_vec(hit) : to_vec(end)) - origin).norm();
  }
  return kInf;
}

std::optional<double> WorldMap::cast_ray(const Vec3& origin, const Vec3& direction,
                                         double max_range) const {
  check_ray(origin, max_range, "cast_ray");
  if (!direction.allFinite() || !(direction.norm() > 0)) {
    throw std::invalid_argument("cast_ray: direction " + describe(direction) +
                                ", expected a finite non-zero vector");
  }
  const Vec3 dir = direction.normalized();
  const double best =
      std::min(static_->static_ray(origin, dir, max_range), first_sphere(moving_now_, origin, dir));
  if (best <= max_range) return best;
  return std::nullopt;
}

void WorldMap::cast_rays(const Vec3& origin, const Vec3* directions, std::size_t count,
                         double max_range, double* ranges) const {
  check_ray(origin, max_range, "cast_rays");
  for (std::size_t i = 0; i < count; ++i) {
    if (!(std::abs(directions[i].squaredNorm() - 1.0) < 1e-9)) {
      throw std::invalid_argument("cast_rays: direction " + std::to_string(i) + " " +
                                  describe(directions[i]) + ", expected a unit vector");
    }
  }
  const Static& s = *static_;
  if (s.grid) {
    s.grid->cast(origin, directions, count, max_range, ranges);
  } else {
    for (std::size_t i = 0; i < count; ++i)
      ranges[i] = s.static_ray(origin, directions[i], max_range);
  }
  for (std::size_t i = 0; i < count; ++i) {
    if (!moving_now_.empty())
      ranges[i] = std::min(ranges[i], first_sphere(moving_now_, origin, directions[i]));
    if (!(ranges[i] <= max_range)) ranges[i] = kInf;
  }
}

void WorldMap::cast_rays(const Vec3& origin, const std::vector<Vec3>& directions, double max_range,
                         std::vector<double>& ranges) const {
  ranges.resize(directions.size());
  cast_rays(origin, directions.data(), directions.size(), max_range, ranges.data());
}

std::size_t WorldMap::ray_grid_bytes() const {
  return static_->grid ? static_->grid->memory_bytes() : 0;
}

double WorldMap::static_clearance(const Vec3& point) const {
  const Static& s = *static_;
  double best = std::min(s.map_only_distance(point), s.seabed_distance(point));
  for (const Shape& shape : s.shapes)
    best = std::min(best, signed_distance(shape, point));
  return best;
}

double WorldMap::structure_clearance(const Vec3& point) const {
  const Static& s = *static_;
  return std::min(
      {structure_distance(s.shapes, point), s.map_only_distance(point), s.seabed_distance(point)});
}

double WorldMap::structure_clearance_bound(const Vec3& point) const {
  const Static& s = *static_;
  if (s.map_only) return 0.0;
  double bound = structure_distance(s.shapes, point);
  if (s.seabed) {
    // Between p and any point of the bottom, the bottom rises by at most the slope times the
    // horizontal way: the distance is at least p's height over it times the factor.
    const double height = s.seabed->depth_at(point.x(), point.y()) - point.z();
    bound = std::min(bound, std::max(height, 0.0) * s.seabed_bound_factor);
  }
  return bound;
}

bool WorldMap::is_valid(const Vec3& point, double inflation) const {
  const Bounds& b = static_->bounds;
  if (!point.allFinite()) return false;
  if (!(point.array() - inflation >= b.min.array()).all() ||
      !(point.array() + inflation <= b.max.array()).all()) {
    return false;
  }
  return static_clearance(point) >= inflation;
}

void WorldMap::save(const std::filesystem::path& path) const {
  save_octree(*static_->all, path);
}

}  // namespace auvnav::maps
