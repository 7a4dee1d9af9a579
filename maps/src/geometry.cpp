#include <algorithm>
#include <cmath>

#include <auvnav/maps/geometry.hpp>

namespace auvnav::maps {

Capsule hull_capsule(const sim::Vec3& position, double pitch, double yaw, double length,
                     double diameter) {
  // Body x axis in the earth frame (first column of R = Rz(yaw) Ry(pitch)).
  const Vec3 axis(std::cos(yaw) * std::cos(pitch), std::sin(yaw) * std::cos(pitch),
                  -std::sin(pitch));
  const double radius = 0.5 * diameter;
  const double half_segment = std::max(0.0, 0.5 * length - radius);
  return {position - half_segment * axis, position + half_segment * axis, radius};
}

Vec3 closest_point_on_segment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return a;
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double signed_distance(const Capsule& c, const Sphere& s) {
  return (closest_point_on_segment(c.a, c.b, s.center) - s.center).norm() - c.radius - s.radius;
}

}  // namespace auvnav::maps
