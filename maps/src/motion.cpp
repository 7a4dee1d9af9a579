#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <auvnav/maps/motion.hpp>

namespace auvnav::maps {
namespace {

std::string describe(const Vec3& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

}  // namespace

BackAndForth::BackAndForth(const Vec3& a, const Vec3& b, double speed, double phase)
    : a_(a), b_(b), speed_(speed) {
  if (!a.allFinite() || !b.allFinite()) {
    throw std::invalid_argument("BackAndForth: end points " + describe(a) + " and " + describe(b) +
                                ": expected finite coordinates");
  }
  if (!std::isfinite(speed) || speed <= 0) {
    throw std::invalid_argument("BackAndForth: speed = " + std::to_string(speed) +
                                ": expected a finite value > 0 m/s");
  }
  if (!(phase >= 0.0 && phase < 1.0)) {
    throw std::invalid_argument("BackAndForth: phase = " + std::to_string(phase) +
                                ": expected a fraction in [0, 1)");
  }
  length_ = (b - a).norm();
  if (length_ < 1e-9) {
    throw std::invalid_argument("BackAndForth: end points " + describe(a) +
                                " coincide: expected a track of positive length");
  }
  direction_ = (b - a) / length_;
  period_ = 2.0 * length_ / speed_;
  offset_ = phase * period_;
}

double BackAndForth::leg_time(double t) const {
  const double s = std::fmod(t + offset_, period_);
  return s < 0 ? s + period_ : s;
}

Vec3 BackAndForth::position(double t) const {
  const double travelled = speed_ * leg_time(t);  // in [0, 2 length)
  return travelled <= length_ ? Vec3(a_ + travelled * direction_)
                              : Vec3(b_ - (travelled - length_) * direction_);
}

Vec3 BackAndForth::velocity(double t) const {
  return speed_ * leg_time(t) < length_ ? Vec3(speed_ * direction_) : Vec3(-speed_ * direction_);
}

BackAndForth back_and_forth_within(const Bounds& bounds, const Vec3& start, const Vec3& direction,
                                   double radius, double speed, double phase) {
  const Vec3 lo = bounds.min.array() + radius, hi = bounds.max.array() - radius;
  if (!(start.array() >= lo.array()).all() || !(start.array() <= hi.array()).all()) {
    throw std::invalid_argument("moving obstacle at " + describe(start) + " with radius " +
                                std::to_string(radius) +
                                " m does not fit inside the workspace bounds");
  }
  if (!direction.allFinite() || direction.norm() < 1e-12) {
    throw std::invalid_argument("moving obstacle direction " + describe(direction) +
                                ": expected a non-zero vector");
  }
  const Vec3 d = direction.normalized();
  // Distances along +d and -d to the shrunk box's faces (slab method).
  double forward = std::numeric_limits<double>::infinity(), backward = forward;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-12) continue;
    const double to_hi = (hi[i] - start[i]) / d[i], to_lo = (lo[i] - start[i]) / d[i];
    forward = std::min(forward, std::max(to_hi, to_lo));
    backward = std::min(backward, -std::min(to_hi, to_lo));
  }
  return BackAndForth(start - backward * d, start + forward * d, speed, phase);
}

}  // namespace auvnav::maps
