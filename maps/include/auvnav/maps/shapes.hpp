// Static obstacle shapes beyond the paper's spheres: boxes (walls, hulls of wrecks) and cylinders
// (pipes, piles), with exact point queries as free functions.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include <auvnav/maps/geometry.hpp>

namespace auvnav::maps {

// A box rotated by `yaw` about the vertical axis (NED z), the usual freedom of walls and wrecks.
struct Box {
  Vec3 center = Vec3::Zero();
  Vec3 half_extents = Vec3::Zero();  // m, along the box's own x, y, z
  double yaw = 0.0;                  // rad
};

// A solid cylinder with flat ends, along any unit axis.
struct Cylinder {
  Vec3 center = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();  // unit vector
  double radius = 0.0;        // m
  double half_length = 0.0;   // m
};

using Shape = std::variant<Sphere, Box, Cylinder>;

const char* shape_kind(const Shape& s);

// Throws std::invalid_argument naming `what` (e.g. "static obstacle 3") and the bad value for a
// non-finite number, a non-positive size, or a zero cylinder axis.
void validate_shape(const Shape& s, const std::string& what);

// The point of the shape's surface nearest to p (for p inside: the nearest point on the surface).
Vec3 nearest_surface_point(const Shape& s, const Vec3& p);

// Signed distance from p to the shape's surface: negative inside.
double signed_distance(const Shape& s, const Vec3& p);

// Signed distance from p to the nearest structure among `shapes` (a box or cylinder: every shape
// but a sphere), 1e18 without any. The world families' walls, piles and hulls, as against the
// paper's spheres.
double structure_distance(const std::vector<Shape>& shapes, const Vec3& p);

// Axis-aligned bounding box of the shape.
Bounds bounding_box(const Shape& s);

// Radius of the sphere that stands in for the shape in the nearest-obstacle state: the sphere
// tangent to the surface at the nearest point, as large as the shape's thinnest dimension.
double equivalent_radius(const Shape& s);

}  // namespace auvnav::maps
