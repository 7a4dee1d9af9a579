#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include <auvnav/maps/shapes.hpp>

#include "checks.hpp"

namespace auvnav::maps {
namespace {

template <class... Fs>
struct Overloaded : Fs... {
  using Fs::operator()...;
};
template <class... Fs>
Overloaded(Fs...) -> Overloaded<Fs...>;

using detail::require;

void require_finite(const Vec3& v, const std::string& what, const char* field) {
  for (int i = 0; i < 3; ++i) {
    require(std::isfinite(v[i]), what, field, v[i], "finite coordinates");
  }
}

// Box frame: local = R^T (p - c) with R the yaw rotation.
Vec3 to_box(const Box& b, const Vec3& p) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  const Vec3 d = p - b.center;
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
}
Vec3 from_box(const Box& b, const Vec3& l) {
  const double c = std::cos(b.yaw), s = std::sin(b.yaw);
  return b.center + Vec3(c * l.x() - s * l.y(), s * l.x() + c * l.y(), l.z());
}

Vec3 nearest_on_box(const Box& b, const Vec3& p) {
  const Vec3 l = to_box(b, p);
  const Vec3 h = b.half_extents;
  Vec3 q = l.cwiseMax(-h).cwiseMin(h);
  if (q == l) {  // inside: push out through the nearest face
    const Vec3 gap = h - l.cwiseAbs();
    int i;
    gap.minCoeff(&i);
    q[i] = l[i] >= 0 ? h[i] : -h[i];
  }
  return from_box(b, q);
}

Vec3 nearest_on_cylinder(const Cylinder& c, const Vec3& p) {
  const Vec3 d = p - c.center;
  const double along = d.dot(c.axis);
  const Vec3 radial = d - along * c.axis;
  const double rho = radial.norm();
  // A radial direction even on the axis itself.
  const Vec3 e = rho > 1e-12 ? Vec3(radial / rho) : Vec3(c.axis.unitOrthogonal());
  const double a = std::clamp(along, -c.half_length, c.half_length);
  const double r = std::min(rho, c.radius);
  const bool inside = std::abs(along) <= c.half_length && rho <= c.radius;
  if (!inside) return c.center + a * c.axis + r * e;
  // Inside: the nearer of the side wall and the nearer end cap.
  if (c.radius - rho < c.half_length - std::abs(along))
    return c.center + along * c.axis + c.radius * e;
  return c.center + (along >= 0 ? c.half_length : -c.half_length) * c.axis + rho * e;
}

bool inside(const Shape& s, const Vec3& p) {
  return std::visit(
      Overloaded{[&](const Sphere& x) { return (p - x.center).norm() < x.radius; },
                 [&](const Box& x) {
                   return (to_box(x, p).cwiseAbs().array() < x.half_extents.array()).all();
                 },
                 [&](const Cylinder& x) {
                   const Vec3 d = p - x.center;
                   const double along = d.dot(x.axis);
                   return std::abs(along) < x.half_length && (d - along * x.axis).norm() < x.radius;
                 }},
      s);
}

}  // namespace

const char* shape_kind(const Shape& s) {
  return std::visit(
      Overloaded{[](const Sphere&) { return "sphere"; }, [](const Box&) { return "box"; },
                 [](const Cylinder&) { return "cylinder"; }},
      s);
}

void validate_shape(const Shape& shape, const std::string& what) {
  std::visit(Overloaded{[&](const Sphere& s) {
                          require_finite(s.center, what, "center");
                          require(std::isfinite(s.radius) && s.radius > 0, what, "radius", s.radius,
                                  "a finite value > 0 m");
                        },
                        [&](const Box& b) {
                          require_finite(b.center, what, "center");
                          for (int i = 0; i < 3; ++i) {
                            require(std::isfinite(b.half_extents[i]) && b.half_extents[i] > 0, what,
                                    "half_extents", b.half_extents[i], "finite values > 0 m");
                          }
                          require(std::isfinite(b.yaw), what, "yaw", b.yaw, "a finite angle");
                        },
                        [&](const Cylinder& c) {
                          require_finite(c.center, what, "center");
                          require_finite(c.axis, what, "axis");
                          require(std::abs(c.axis.norm() - 1.0) < 1e-6, what, "|axis|",
                                  c.axis.norm(), "a unit vector");
                          require(std::isfinite(c.radius) && c.radius > 0, what, "radius", c.radius,
                                  "a finite value > 0 m");
                          require(std::isfinite(c.half_length) && c.half_length > 0, what,
                                  "half_length", c.half_length, "a finite value > 0 m");
                        }},
             shape);
}

Vec3 nearest_surface_point(const Shape& shape, const Vec3& p) {
  return std::visit(Overloaded{[&](const Sphere& s) -> Vec3 {
                                 const Vec3 d = p - s.center;
                                 const double n = d.norm();
                                 const Vec3 dir = n > 1e-12 ? Vec3(d / n) : Vec3::UnitX();
                                 return s.center + s.radius * dir;
                               },
                               [&](const Box& b) { return nearest_on_box(b, p); },
                               [&](const Cylinder& c) { return nearest_on_cylinder(c, p); }},
                    shape);
}

double signed_distance(const Shape& shape, const Vec3& p) {
  if (const auto* s = std::get_if<Sphere>(&shape)) return signed_distance(p, *s);
  const double d = (nearest_surface_point(shape, p) - p).norm();
  return inside(shape, p) ? -d : d;
}

double structure_distance(const std::vector<Shape>& shapes, const Vec3& p) {
  double best = 1e18;
  for (const Shape& s : shapes)
    if (!std::holds_alternative<Sphere>(s)) best = std::min(best, signed_distance(s, p));
  return best;
}

Bounds bounding_box(const Shape& shape) {
  return std::visit(
      Overloaded{[](const Sphere& s) {
                   return Bounds{s.center.array() - s.radius, s.center.array() + s.radius};
                 },
                 [](const Box& b) {
                   const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
                   const Vec3 h(c * b.half_extents.x() + s * b.half_extents.y(),
                                s * b.half_extents.x() + c * b.half_extents.y(),
                                b.half_extents.z());
                   return Bounds{b.center - h, b.center + h};
                 },
                 [](const Cylinder& c) {
                   // Per axis: the end discs' extent plus the half length along the axis.
                   Vec3 h;
                   for (int i = 0; i < 3; ++i) {
                     const double ai = c.axis[i];
                     h[i] = c.half_length * std::abs(ai) +
                            c.radius * std::sqrt(std::max(0.0, 1 - ai * ai));
                   }
                   return Bounds{c.center - h, c.center + h};
                 }},
      shape);
}

double equivalent_radius(const Shape& shape) {
  return std::visit(Overloaded{[](const Sphere& s) { return s.radius; },
                               [](const Box& b) { return b.half_extents.minCoeff(); },
                               [](const Cylinder& c) { return std::min(c.radius, c.half_length); }},
                    shape);
}

}  // namespace auvnav::maps
