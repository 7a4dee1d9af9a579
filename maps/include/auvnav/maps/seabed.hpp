// A seabed under the workspace: a flat bottom raised by ridges and mounds of Gaussian profile,
// solid from the bottom down. Given by a few numbers (a mission file states them), it is exact
// like the shapes: its depth and slope in closed form, its distance by a foot-point search.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <auvnav/maps/geometry.hpp>

namespace auvnav::maps {

using Vec2 = Eigen::Vector2d;

// A ridge along the segment [from, to] (north, east, m): the bottom rises by
// height * exp(-d^2 / (2 width^2)) at horizontal distance d from the segment (round at its ends).
struct SeabedRidge {
  Vec2 from = Vec2::Zero(), to = Vec2::Zero();
  double height = 0.0;  // m above the flat bottom at the crest
  double width = 1.0;   // m, the cross-section's standard deviation
};

// A mound (a rock outcrop): height * exp(-r^2 / (2 width^2)) at horizontal distance r from `at`.
struct SeabedMound {
  Vec2 at = Vec2::Zero();
  double height = 0.0;  // m
  double width = 1.0;   // m
};

struct Seabed {
  double depth = 30.0;  // m (NED z) of the flat bottom
  std::vector<SeabedRidge> ridges;
  std::vector<SeabedMound> mounds;

  // NED z of the bottom below (x, y), and its gradient (d depth / dx, d depth / dy).
  double depth_at(double x, double y) const;
  double depth_at(double x, double y, Vec2& gradient) const;
  // An upper bound on the bottom's slope |gradient| anywhere (the terms' steepest flanks added).
  double max_slope() const;
};

// Checks the numbers (finite, widths > 0, heights >= 0); std::invalid_argument naming `what`,
// the ridge or mound and the value.
void validate_seabed(const Seabed& s, const std::string& what);

// Distance from p to the bottom's surface: positive in the water, negative below the bottom.
// The sign is exact; the magnitude comes from a foot-point search on the surface from the point
// below p, exact to about 1e-6 m where p is nearer the bottom than its radius of curvature there,
// and otherwise the distance to the local nearest point it found (never less than the truth;
// 14.78 m read as 15.36 m over a mound beside a ridge, tests/test_seabed.cpp).
double signed_distance(const Seabed& s, const Vec3& p);
// The surface point that signed_distance() measured to.
Vec3 nearest_surface_point(const Seabed& s, const Vec3& p);

}  // namespace auvnav::maps
