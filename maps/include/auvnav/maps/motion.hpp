// Moving obstacles. A motion is a pure function of time: the world keeps no motion state, any time
// can be asked for (replay, prediction), and one seed fixes everything through the initial phase.
#pragma once

#include <memory>

#include <auvnav/maps/geometry.hpp>

namespace auvnav::maps {

class Motion {
 public:
  virtual ~Motion() = default;
  virtual Vec3 position(double t) const = 0;
  virtual Vec3 velocity(double t) const = 0;
};

// Back and forth between two points at constant speed, turning around instantly at each end (the
// paper's dynamic obstacles). `phase` in [0, 1) is the fraction of one round trip done at t = 0.
class BackAndForth final : public Motion {
 public:
  // Throws std::invalid_argument for a non-finite point, a non-positive speed, a phase outside
  // [0, 1) or coincident end points.
  BackAndForth(const Vec3& a, const Vec3& b, double speed, double phase = 0.0);

  Vec3 position(double t) const override;
  Vec3 velocity(double t) const override;

  const Vec3& a() const { return a_; }
  const Vec3& b() const { return b_; }
  double speed() const { return speed_; }

 private:
  double leg_time(double t) const;  // time into the current round trip

  Vec3 a_, b_, direction_;
  double speed_, length_, period_, offset_;
};

// The segment through `start` along `direction` that keeps a sphere of `radius` inside `bounds`:
// the track of an obstacle that turns around where it would touch the workspace's walls.
// Throws std::invalid_argument when the sphere does not fit inside the bounds at `start`.
BackAndForth back_and_forth_within(const Bounds& bounds, const Vec3& start, const Vec3& direction,
                                   double radius, double speed, double phase);

struct MovingSphere {
  double radius = 0.0;
  std::shared_ptr<const Motion> motion;

  Sphere at(double t) const { return {motion->position(t), radius}; }
};

}  // namespace auvnav::maps
