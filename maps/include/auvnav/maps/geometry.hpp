// Geometry of the hull and of the paper's obstacles, as free functions: exact distances for known
// shapes, so that the per-step queries never need a general-purpose distance call.
#pragma once

#include <auvnav/sim/remus100.hpp>
#include <auvnav/sim/types.hpp>

namespace auvnav::maps {

using sim::Vec3;

// An axis-aligned box in the earth frame: the workspace, or a shape's bounding box.
struct Bounds {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};

struct Sphere {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

// The vehicle's body for collision: a capsule (a segment swept by a ball) whose total length and
// diameter are the hull's, along the body x axis.
struct Capsule {
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();  // segment end points (centres of the end caps)
  double radius = 0.0;
};

// The REMUS hull at a pose: centred on the body origin, oriented by pitch and yaw.
Capsule hull_capsule(const sim::Vec3& position, double pitch, double yaw, double length,
                     double diameter);
inline Capsule hull_capsule(const sim::VehicleState& s, const sim::Remus100Parameters& p) {
  return hull_capsule(s.position, s.pitch, s.yaw, p.length, p.diameter);
}

// Whether `holds(q)` is true at points q of segment [a, b] at most `step` apart, both ends
// included.
template <class Predicate>
bool holds_along(const Vec3& a, const Vec3& b, double step, Predicate&& holds) {
  const int n = 1 + static_cast<int>((b - a).norm() / step);
  for (int i = 0; i <= n; ++i)
    if (!holds(Vec3(a + (b - a) * (static_cast<double>(i) / n)))) return false;
  return true;
}

// The point of segment [a, b] closest to p.
Vec3 closest_point_on_segment(const Vec3& a, const Vec3& b, const Vec3& p);

// Signed distance between the surfaces of a capsule and a sphere: negative when they overlap
// (by the penetration depth along the line of centres), zero when tangent.
double signed_distance(const Capsule& c, const Sphere& s);

// Signed distance from a point to a sphere's surface.
inline double signed_distance(const Vec3& p, const Sphere& s) {
  return (p - s.center).norm() - s.radius;
}

}  // namespace auvnav::maps
