// The world the vehicle moves in: static obstacles (exact shapes, rasterized into an OctoMap
// OcTree, plus OctoMap files), moving obstacles, and the queries that the simulator, the planners
// and the controllers share. OctoMap, FCL and DynamicEDT3D stay behind this header.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <auvnav/maps/geometry.hpp>
#include <auvnav/maps/motion.hpp>
#include <auvnav/maps/seabed.hpp>
#include <auvnav/maps/shapes.hpp>

namespace octomap {
class OcTree;
}

namespace auvnav::maps {

struct WorldSpec {
  Bounds bounds{Vec3(-50, -50, -50), Vec3(50, 50, 50)};  // the workspace, NED, m
  double resolution = 0.25;                              // OcTree cell size, m
  std::vector<Shape> shapes;                             // static obstacles, exact
  std::vector<std::filesystem::path> map_files;          // .bt/.ot: static, map-only content
  std::vector<MovingSphere> moving;                      // moving obstacles
  std::optional<Seabed> seabed;                          // static, exact; its top 2 m in the OcTree
  // Distances from map-only content are exact up to this range (a distance field is built over
  // the workspace when map files are given); farther obstacles read as this far.
  double distance_field_range = 10.0;  // m
};

// What the paper's state needs of one nearby obstacle, measured from a query point.
struct NearbyObstacle {
  enum class Source { shape, moving, map_cell, seabed };
  Source source = Source::shape;
  int index = -1;                // into WorldSpec::shapes or ::moving; -1 for map cells, seabed
  Vec3 center = Vec3::Zero();    // of the obstacle, or of its equivalent sphere
  double radius = 0.0;           // m, of the obstacle or of its equivalent sphere
  Vec3 velocity = Vec3::Zero();  // m/s, earth frame
  double distance = 0.0;         // from the query point to the surface, m (negative inside)
  double bearing = 0.0;          // atan2(east, north) of the centre from the point, rad
  double elevation = 0.0;        // angle above the horizontal (up positive), rad
  // The obstacle's surface point nearest to the query point: exact for shapes, spheres and the
  // seabed (a wall's is on the wall, not on its equivalent sphere), on the cell's inscribed
  // sphere for map cells (within half a cell's diagonal of the cell's faces). What a controller
  // steers by when it treats obstacles as surfaces.
  Vec3 surface = Vec3::Zero();
};

class WorldMap {
 public:
  // Builds the map: checks every shape, moving obstacle and file (std::invalid_argument or
  // std::runtime_error naming the obstacle or the file and the bad value), rasterizes the shapes.
  explicit WorldMap(const WorldSpec& spec);
  ~WorldMap();
  WorldMap(const WorldMap&);  // shares the immutable static part; the moving part is copied
  WorldMap& operator=(const WorldMap&);
  WorldMap(WorldMap&&) noexcept;
  WorldMap& operator=(WorldMap&&) noexcept;

  const Bounds& bounds() const;
  double resolution() const;
  const std::vector<Shape>& shapes() const;
  const std::vector<MovingSphere>& moving() const { return moving_; }
  bool has_map_content() const;  // whether map files contributed obstacles
  const std::optional<Seabed>& seabed() const;

  // Moves the moving obstacles to time t (s since the start of the episode).
  void set_time(double t);
  double time() const { return time_; }
  const std::vector<Sphere>& moving_now() const { return moving_now_; }

  // Does the hull touch any obstacle (static shape, map cell or moving sphere)?
  bool in_collision(const Capsule& hull) const;
  // Smallest distance from the hull to any obstacle surface: signed (negative in contact) for
  // shapes and moving spheres, and at least zero for map-only content, accurate to the map's
  // resolution there. +infinity in an empty world.
  double clearance(const Capsule& hull) const;
  // The k obstacles nearest to `point`, nearest first.
  std::vector<NearbyObstacle> nearest(const Vec3& point, std::size_t k) const;
  // Distance along `direction` (normalized here) to the first static cell or moving sphere, if
  // within max_range. A ray starting inside an obstacle hits at 0. Static cells are the
  // OcTree's (octree()) at its resolution, the ones OcTree::castRay meets first, and the
  // distance is where the ray enters the cell's box. Throws std::invalid_argument for a
  // non-finite origin, a zero direction or a max_range that is negative or infinite.
  std::optional<double> cast_ray(const Vec3& origin, const Vec3& direction, double max_range) const;
  // cast_ray for `count` unit `directions` from one origin (a sonar's fan), written to
  // ranges[i]: the distance, or +infinity for no obstacle within max_range ("no return").
  // Through a bitmap of the occupied cells built with the map: a 128-beam fan to 40 m takes
  // 10-13 us in bench_sonar's harbour at 0.25 m, OctoMap's castRay about 40 times as long.
  // Throws std::invalid_argument as cast_ray does, and for a direction that is not a unit vector.
  void cast_rays(const Vec3& origin, const Vec3* directions, std::size_t count, double max_range,
                 double* ranges) const;
  void cast_rays(const Vec3& origin, const std::vector<Vec3>& directions, double max_range,
                 std::vector<double>& ranges) const;
  // Bytes of the bitmap the rays go through (0 for a world whose occupied cells span more than
  // about 2e9 cells: there the rays take OctoMap's castRay).
  std::size_t ray_grid_bytes() const;
  // For planners: `point` is inside the workspace by at least `inflation` and at least
  // `inflation` away from every static obstacle (moving ones are not part of a static plan).
  bool is_valid(const Vec3& point, double inflation) const;
  // For planners' clearance objectives: distance from `point` to the nearest static obstacle.
  double static_clearance(const Vec3& point) const;
  // Distance from `point` to the nearest structure: the static obstacles that are not spheres
  // (boxes, cylinders, the seabed, map cells), which a controller may treat as surfaces.
  double structure_clearance(const Vec3& point) const;
  // A lower bound of structure_clearance (where that is positive) that changes by at most the
  // distance moved, cheap to compute: the shapes' distances, the height over the seabed scaled
  // by its steepest slope, 0 when the map holds cells. Where it exceeds a clearance by r, every
  // point within r keeps that clearance.
  double structure_clearance_bound(const Vec3& point) const;

  // The static content as one OcTree (shapes rasterized + map files), for tools and files.
  const octomap::OcTree& octree() const;
  // Writes the static content as .bt or .ot (atomically; the tree in memory is unchanged).
  void save(const std::filesystem::path& path) const;

 private:
  struct Static;
  std::shared_ptr<const Static> static_;
  std::vector<MovingSphere> moving_;
  std::vector<Sphere> moving_now_;
  double time_ = 0.0;
};

}  // namespace auvnav::maps
