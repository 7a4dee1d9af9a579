#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <auvnav/maps/seabed.hpp>

namespace auvnav::maps {
namespace {

// A Gaussian term beyond six widths is below 2e-8 of its height: left out.
constexpr double kCutoffWidths = 6.0;

// Adds a term of height h, width w at horizontal offset `offset` from its centre line: the
// bottom rises by the term (depth falls), the gradient by its derivative.
void add_term(const Vec2& offset, double h, double w, double& depth, Vec2& gradient) {
  const double d2 = offset.squaredNorm();
  if (d2 > kCutoffWidths * kCutoffWidths * w * w) return;
  const double e = h * std::exp(-0.5 * d2 / (w * w));
  depth -= e;
  gradient += e / (w * w) * offset;
}

Vec2 offset_from_segment(const Vec2& q, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return q - (a + t * ab);
}

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check(bool ok, const std::string& what, const std::string& key, double value,
           const char* expected) {
  if (!ok) {
    throw std::invalid_argument(what + ": " + key + " = " + number(value) + ", expected " +
                                expected);
  }
}

}  // namespace

double Seabed::depth_at(double x, double y, Vec2& gradient) const {
  const Vec2 q(x, y);
  double z = depth;
  gradient = Vec2::Zero();
  for (const SeabedRidge& r : ridges)
    add_term(offset_from_segment(q, r.from, r.to), r.height, r.width, z, gradient);
  for (const SeabedMound& m : mounds)
    add_term(q - m.at, m.height, m.width, z, gradient);
  return z;
}

double Seabed::depth_at(double x, double y) const {
  Vec2 unused;
  return depth_at(x, y, unused);
}

double Seabed::max_slope() const {
  // A term's steepest flank, at one width from its centre line: height / width * e^(-1/2).
  double slope = 0.0;
  for (const SeabedRidge& r : ridges)
    slope += r.height / r.width * std::exp(-0.5);
  for (const SeabedMound& m : mounds)
    slope += m.height / m.width * std::exp(-0.5);
  return slope;
}

void validate_seabed(const Seabed& s, const std::string& what) {
  check(std::isfinite(s.depth), what, "depth", s.depth, "a finite depth in m");
  auto term = [&](const std::string& name, double height, double width) {
    check(std::isfinite(height) && height >= 0, what, name + ".height", height,
          "a finite height >= 0 m");
    check(std::isfinite(width) && width > 0, what, name + ".width", width, "a finite width > 0 m");
  };
  for (std::size_t i = 0; i < s.ridges.size(); ++i) {
    const std::string name = "ridges[" + std::to_string(i) + "]";
    const SeabedRidge& r = s.ridges[i];
    for (const double c : {r.from.x(), r.from.y(), r.to.x(), r.to.y()})
      check(std::isfinite(c), what, name + ".from/to", c, "finite coordinates");
    term(name, r.height, r.width);
  }
  for (std::size_t i = 0; i < s.mounds.size(); ++i) {
    const std::string name = "mounds[" + std::to_string(i) + "]";
    for (const double c : {s.mounds[i].at.x(), s.mounds[i].at.y()})
      check(std::isfinite(c), what, name + ".at", c, "finite coordinates");
    term(name, s.mounds[i].height, s.mounds[i].width);
  }
}

namespace {

struct Foot {
  Vec2 u;
  double z = 0.0;
  double squared = 0.0;  // squared distance from the point
};

// Gauss-Newton on |p - S(u)|^2 over the surface S(u) = (u, depth_at(u)) from `u`, halving a step
// that does not bring the surface nearer: a local minimum, or the best point on the way.
Foot descend(const Seabed& s, const Vec3& p, Vec2 u) {
  const Vec2 pxy = p.head<2>();
  Vec2 grad;
  double z = s.depth_at(u.x(), u.y(), grad);
  double best = (p - Vec3(u.x(), u.y(), z)).squaredNorm();
  for (int iteration = 0; iteration < 40; ++iteration) {
    const Vec2 f = (u - pxy) - (p.z() - z) * grad;  // half the gradient of the squared distance
    const Vec2 step = -(f - grad * (grad.dot(f) / (1.0 + grad.squaredNorm())));
    if (step.norm() < 1e-6) break;  // the distance is then within about 1e-12 m
    bool improved = false;
    for (double scale = 1.0; scale > 1e-3 && !improved; scale *= 0.5) {
      const Vec2 v = u + scale * step;
      Vec2 g;
      const double zv = s.depth_at(v.x(), v.y(), g);
      const double d = (p - Vec3(v.x(), v.y(), zv)).squaredNorm();
      if (d < best) best = d, u = v, z = zv, grad = g, improved = true;
    }
    if (!improved) break;
  }
  return {u, z, best};
}

}  // namespace

Vec3 nearest_surface_point(const Seabed& s, const Vec3& p) {
  // One search, from the point below (or above) p. Starting it again from every crest within
  // reach finds the global minimum where p is farther than a radius of curvature, but costs a
  // search per ridge and mound: nine times the time in seabed100, where the controllers ask
  // thousands a step.
  const Foot f = descend(s, p, p.head<2>());
  return {f.u.x(), f.u.y(), f.z};
}

double signed_distance(const Seabed& s, const Vec3& p) {
  const double d = (p - nearest_surface_point(s, p)).norm();
  return p.z() > s.depth_at(p.x(), p.y()) ? -d : d;
}

}  // namespace auvnav::maps
