// The seabed (maps::Seabed) against numbers computed here: its depth from the Gaussian formula,
// its gradient from finite differences, its distance from a brute-force minimum over a dense
// sampling of the surface; the seabed in the world map (collision, clearance, rays, the OcTree,
// nearest()), in mission files, and the seabed family of the suite generator.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/seabed.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/missions/mission.hpp>
#include <auvnav/missions/scenario.hpp>

#include "mission_problems.hpp"

namespace auvnav::maps {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- independent references ------------------------------------------------------------------

// h exp(-d^2 / (2 w^2)): the rise of a term at horizontal distance d from its centre line.
double gaussian(double h, double w, double d) {
  return h * std::exp(-d * d / (2.0 * w * w));
}

// Horizontal distance from (x, y) to the segment [(ax, ay), (bx, by)], written out.
double segment_distance_2d(double x, double y, double ax, double ay, double bx, double by) {
  const double dx = bx - ax, dy = by - ay;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return std::hypot(x - (ax + t * dx), y - (ay + t * dy));
}

// Distance from q to the 3-D segment [a, b], written out.
double point_segment_distance(const Vec3& q, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  double t = ab.squaredNorm() > 0 ? (q - a).dot(ab) / ab.squaredNorm() : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return (q - (a + t * ab)).norm();
}

// The least distance from p to the surface points (x, y, depth_at(x, y)) on a grid of spacing h
// over the disc of the given radius around p's (x, y). Never less than the true distance.
double brute_distance(const Seabed& bed, const Vec3& p, double radius, double h) {
  const int n = static_cast<int>(std::ceil(radius / h));
  double best = std::numeric_limits<double>::infinity();
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (i * i + j * j > n * n) continue;
      const double x = p.x() + i * h, y = p.y() + j * h;
      best = std::min(best, (p - Vec3(x, y, bed.depth_at(x, y))).norm());
    }
  }
  return best;
}

// The surface's nearest point lies within the vertical gap horizontally (the point straight
// below or above is that far), so a disc of that radius holds it.
double brute_signed_distance(const Seabed& bed, const Vec3& p, double h = 0.02) {
  const double gap = std::abs(bed.depth_at(p.x(), p.y()) - p.z());
  const double d = brute_distance(bed, p, gap + 2 * h, h);
  return p.z() > bed.depth_at(p.x(), p.y()) ? -d : d;
}

// The hull's clearance from the seabed. In the water: the least distance from the capsule's axis
// to the surface samples (a grid of spacing h over the axis' horizontal extent widened by
// `margin`), less the radius. With part of the axis below the bottom: the least brute-force
// signed distance of axis points 1 cm apart (the deepest one's depth), less the radius.
double brute_hull_clearance(const Seabed& bed, const Capsule& c, double margin, double h) {
  const int n = 1 + static_cast<int>((c.b - c.a).norm() / 0.01);
  bool buried = false;
  for (int i = 0; i <= n; ++i) {
    const Vec3 q = c.a + (c.b - c.a) * (static_cast<double>(i) / n);
    buried = buried || q.z() > bed.depth_at(q.x(), q.y());
  }
  double best = std::numeric_limits<double>::infinity();
  if (buried) {
    for (int i = 0; i <= n; ++i)
      best = std::min(best, brute_signed_distance(bed, c.a + (c.b - c.a) * (double(i) / n), h));
    return best - c.radius;
  }
  const double x0 = std::min(c.a.x(), c.b.x()) - margin, x1 = std::max(c.a.x(), c.b.x()) + margin;
  const double y0 = std::min(c.a.y(), c.b.y()) - margin, y1 = std::max(c.a.y(), c.b.y()) + margin;
  for (double x = x0; x <= x1; x += h)
    for (double y = y0; y <= y1; y += h)
      best = std::min(best, point_segment_distance(Vec3(x, y, bed.depth_at(x, y)), c.a, c.b));
  return best - c.radius;
}

Seabed one_mound() {
  Seabed s;
  s.depth = 20.0;
  s.mounds.push_back({Vec2(3, -2), 2.5, 1.5});
  return s;
}

Seabed one_ridge() {
  Seabed s;
  s.depth = 20.0;
  s.ridges.push_back({Vec2(-5, 0), Vec2(5, 2), 3.0, 2.0});
  return s;
}

// A ridge along the north axis and a mound beside it: a crest, flanks and a valley between.
Seabed ridge_and_mound() {
  Seabed s;
  s.depth = 20.0;
  s.ridges.push_back({Vec2(-10, 0), Vec2(10, 0), 4.0, 2.5});
  s.mounds.push_back({Vec2(0, 8), 3.0, 2.0});
  return s;
}

// ---- 1. depth, gradient, slope ---------------------------------------------------------------

TEST(Seabed, DepthOfAMoundFollowsTheGaussian) {
  const Seabed s = one_mound();
  EXPECT_NEAR(s.depth_at(3, -2), 20.0 - 2.5, 1e-12);  // the summit
  for (const Vec2& q : {Vec2(4, -1), Vec2(3, -0.5), Vec2(1.2, -3.1), Vec2(5.5, 0.7)}) {
    const double r = std::hypot(q.x() - 3, q.y() + 2);
    EXPECT_NEAR(s.depth_at(q.x(), q.y()), 20.0 - gaussian(2.5, 1.5, r), 1e-12) << q.transpose();
  }
  // 4 widths out: the rise is 2.5 e^-8 = 8.4e-4 m.
  EXPECT_NEAR(s.depth_at(3 + 6.0, -2), 20.0 - 2.5 * std::exp(-8.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.depth_at(60, 60), 20.0);  // far away: the flat bottom
}

TEST(Seabed, DepthOfARidgeFollowsTheGaussianOfTheDistanceToItsSegment) {
  const Seabed s = one_ridge();
  // On the crest (the segment itself), beside it, and past either round end.
  for (const Vec2& q : {Vec2(0, 1), Vec2(-5, 0), Vec2(2, 3.5), Vec2(-1, -1.2), Vec2(7, 3.1),
                        Vec2(-6.5, -0.8), Vec2(5.2, 1.0)}) {
    const double d = segment_distance_2d(q.x(), q.y(), -5, 0, 5, 2);
    EXPECT_NEAR(s.depth_at(q.x(), q.y()), 20.0 - gaussian(3.0, 2.0, d), 1e-12) << q.transpose();
  }
  EXPECT_NEAR(s.depth_at(0, 1), 17.0, 1e-12);  // (0, 1) is on the segment: the crest
  // Terms add: a mound on the ridge's flank.
  Seabed both = one_ridge();
  both.mounds.push_back({Vec2(1, 3), 1.5, 1.0});
  const double d = segment_distance_2d(1.5, 2.5, -5, 0, 5, 2);
  EXPECT_NEAR(both.depth_at(1.5, 2.5),
              20.0 - gaussian(3.0, 2.0, d) - gaussian(1.5, 1.0, std::hypot(0.5, 0.5)), 1e-12);
}

TEST(Seabed, GradientMatchesCentralDifferences) {
  Seabed s = ridge_and_mound();
  s.ridges.push_back({Vec2(-4, -6), Vec2(6, -3), 2.0, 1.2});  // oblique, crossing nothing
  const double h = 1e-5;
  int checked = 0;
  for (double x = -13; x <= 13; x += 0.37) {
    for (double y = -10; y <= 12; y += 0.41) {
      Vec2 g;
      const double z = s.depth_at(x, y, g);
      EXPECT_DOUBLE_EQ(z, s.depth_at(x, y));
      const double gx = (s.depth_at(x + h, y) - s.depth_at(x - h, y)) / (2 * h);
      const double gy = (s.depth_at(x, y + h) - s.depth_at(x, y - h)) / (2 * h);
      ASSERT_NEAR(g.x(), gx, 1e-6) << x << ", " << y;
      ASSERT_NEAR(g.y(), gy, 1e-6) << x << ", " << y;
      ++checked;
    }
  }
  EXPECT_GT(checked, 3000);
}

// The steepest finite-difference slope on a dense grid over everything that is not flat.
double steepest_sampled_slope(const Seabed& s, double x0, double x1, double y0, double y1) {
  const double step = 0.02, h = 1e-4;
  double steepest = 0.0;
  for (double x = x0; x <= x1; x += step) {
    for (double y = y0; y <= y1; y += step) {
      const double gx = (s.depth_at(x + h, y) - s.depth_at(x - h, y)) / (2 * h);
      const double gy = (s.depth_at(x, y + h) - s.depth_at(x, y - h)) / (2 * h);
      steepest = std::max(steepest, std::hypot(gx, gy));
    }
  }
  return steepest;
}

TEST(Seabed, MaxSlopeBoundsTheSteepestSampledSlope) {
  // One mound: the Gaussian's steepest flank, h / w e^(-1/2) at r = w, is the bound and is met.
  const Seabed mound = one_mound();
  const double mound_max = 2.5 / 1.5 * std::exp(-0.5);
  EXPECT_NEAR(mound.max_slope(), mound_max, 1e-12);
  const double sampled_mound = steepest_sampled_slope(mound, -6, 12, -11, 7);
  EXPECT_GE(mound.max_slope(), sampled_mound);
  EXPECT_NEAR(sampled_mound, mound_max, 1e-3);  // the grid finds the flank
  // Terms overlapping: their flanks add on a valley's side.
  Seabed s = ridge_and_mound();
  s.mounds.push_back({Vec2(2, 2.5), 2.0, 0.8});  // on the ridge's flank: steeper together
  s.mounds.push_back({Vec2(-3, -4), 2.0, 1.0});
  const double sampled = steepest_sampled_slope(s, -13, 13, -9, 13);
  EXPECT_GE(s.max_slope(), sampled);
  EXPECT_GT(sampled, 2.0 / 0.8 * std::exp(-0.5));  // the steepest term alone is exceeded
  // An empty seabed is flat.
  EXPECT_EQ(Seabed{}.max_slope(), 0.0);
}

// ---- 2. signed distance ----------------------------------------------------------------------

struct DistanceCase {
  const char* what;
  Vec3 p;
};

// Checks the sign, that the nearest point lies on the surface and measures the distance.
void expect_consistent(const Seabed& s, const DistanceCase& c, double d) {
  // The sign is exact: negative exactly where the point is below the bottom.
  const bool below = c.p.z() > s.depth_at(c.p.x(), c.p.y());
  EXPECT_EQ(d < 0, below) << c.what;
  const Vec3 q = nearest_surface_point(s, c.p);
  EXPECT_DOUBLE_EQ(q.z(), s.depth_at(q.x(), q.y())) << c.what << ": on the surface";
  EXPECT_NEAR((c.p - q).norm(), std::abs(d), 1e-12) << c.what;
}

// Points near the bottom (within about its radius of curvature, 1.3-1.6 m at the crests) and
// far above convex ground, where the nearest point is unique: exact. The brute force's minimum
// over a 2 cm grid is no less than the true distance and exceeds it by well under 1 mm.
TEST(Seabed, SignedDistanceMatchesABruteForceMinimumOverTheSurface) {
  const Seabed s = ridge_and_mound();
  const std::vector<DistanceCase> cases = {
      {"above the flat bottom", Vec3(25, 25, 17)},
      {"below the flat bottom", Vec3(25, 25, 21.5)},
      {"just above the flat bottom", Vec3(-25, 30, 19.99)},
      {"above the crest", Vec3(0, 0, 14)},
      {"just above the crest", Vec3(3, 0, 15.9)},
      {"below the crest, inside the ridge", Vec3(0, 0, 17)},
      {"near the ridge's flank, in the water", Vec3(0, 3, 17)},
      {"near the ridge's flank, below the bottom", Vec3(0, 3.5, 19)},
      {"beyond the ridge's end, by its round cap", Vec3(11.5, 1, 17.5)},
      {"near the mound's flank", Vec3(1.5, 9.5, 17)},
      {"in the valley between ridge and mound", Vec3(0, 4.5, 17.5)},
      {"above the mound's summit", Vec3(0, 8, 15)},
      {"far above the crest", Vec3(3, 0, 4)},
      {"far above the mound's summit", Vec3(0, 8.5, 6)},
      {"far above the flat bottom", Vec3(-30, -30, 1)},
      {"far below the flat bottom", Vec3(30, -30, 35)},
  };
  for (const DistanceCase& c : cases) {
    const double truth = brute_signed_distance(s, c.p);
    const double d = signed_distance(s, c.p);
    EXPECT_NEAR(d, truth, 1e-3) << c.what << ": " << c.p.transpose();
    EXPECT_LE(std::abs(d), std::abs(truth) + 1e-6) << c.what;
    expect_consistent(s, c, d);
  }
  // Exact cases: the flat bottom is a plane; above the crest the nearest point is straight
  // below, raised by the mound's tail (3 e^-8 at 4 widths).
  EXPECT_NEAR(signed_distance(s, Vec3(25, 25, 17)), 3.0, 1e-12);
  EXPECT_NEAR(signed_distance(s, Vec3(25, 25, 21.5)), -1.5, 1e-12);
  EXPECT_NEAR(signed_distance(s, Vec3(0, 0, 14)), 2.0 - 3.0 * std::exp(-8.0), 1e-5);
}

// Far from the bottom over a valley or a flank the foot-point search may stop at a local
// minimum or before it converges: seabed.hpp promises only the distance to a surface point, never
// less than the true distance. Checked against a lower bound on the truth: the grid's minimum
// less how far the nearest sample can lie from the true nearest point (h / sqrt 2 horizontally,
// times sqrt(1 + slope^2) along the surface).
const std::vector<DistanceCase> kFarOverValleysAndFlanks = {
    {"2 m above the valley, beyond its 1.6 m radius of curvature", Vec3(0, 4.5, 16.5)},
    {"far above, over the valley", Vec3(2, 5, 2)},
    {"far above the flank", Vec3(-4, 3, 5)},
    {"deep below the ridge", Vec3(-2, 1, 26)},
};

TEST(Seabed, FarFromTheBottomTheDistanceIsNeverLessThanTheTruth) {
  const Seabed s = ridge_and_mound();
  const double h = 0.02, slack = h / std::sqrt(2.0) * std::sqrt(1.0 + std::pow(s.max_slope(), 2));
  for (const DistanceCase& c : kFarOverValleysAndFlanks) {
    const double truth = brute_signed_distance(s, c.p, h);
    const double d = signed_distance(s, c.p);
    EXPECT_GE(std::abs(d), std::abs(truth) - slack) << c.what << ": " << c.p.transpose();
    expect_consistent(s, c, d);
  }
}

// Beyond the bottom's radius of curvature the search still finds the nearest point of the term
// below: (0, 4.5, 16.5), 2 m over the valley (radius of curvature 1.6 m), is 2.024 m from the
// ridge's flank. Where another term's surface is nearer ((2, 5, 2): the ridge's crest 14.779 m
// away, the mound's summit below it 15.360 m) it reads the local one, as seabed.hpp says: within
// 4 % of the truth there.
TEST(Seabed, FarFromTheBottomTheSearchFindsTheNearestPointOfTheTermBelow) {
  const Seabed s = ridge_and_mound();
  for (const DistanceCase& c : kFarOverValleysAndFlanks) {
    const double truth = brute_signed_distance(s, c.p), d = signed_distance(s, c.p);
    if (c.p == Vec3(2, 5, 2)) {
      EXPECT_GE(d, truth - 1e-3) << c.what;
      EXPECT_LE(d, 1.04 * truth) << c.what;
    } else {
      EXPECT_NEAR(d, truth, 1e-3) << c.what;
    }
  }
}

TEST(Seabed, TheSignFlipsAtTheSurface) {
  const Seabed s = ridge_and_mound();
  for (const Vec2& q : {Vec2(0, 0), Vec2(0, 3), Vec2(1.5, 9.5), Vec2(30, 30)}) {
    const double z = s.depth_at(q.x(), q.y());
    EXPECT_GT(signed_distance(s, Vec3(q.x(), q.y(), z - 1e-6)), 0.0) << q.transpose();
    EXPECT_LT(signed_distance(s, Vec3(q.x(), q.y(), z + 1e-6)), 0.0) << q.transpose();
    EXPECT_NEAR(signed_distance(s, Vec3(q.x(), q.y(), z)), 0.0, 1e-9) << q.transpose();
  }
}

// ---- 3. validation ---------------------------------------------------------------------------

std::string refusal(const Seabed& s) {
  try {
    validate_seabed(s, "seabed");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Seabed, ValidationNamesTheTermAndTheValue) {
  EXPECT_EQ(refusal(ridge_and_mound()), "");
  auto ridge_with = [](double height, double width) {
    Seabed s = ridge_and_mound();
    s.ridges[0].height = height;
    s.ridges[0].width = width;
    return refusal(s);
  };
  EXPECT_NE(ridge_with(4, 0).find("ridges[0].width"), std::string::npos) << ridge_with(4, 0);
  EXPECT_NE(ridge_with(4, -1).find("ridges[0].width"), std::string::npos);
  EXPECT_NE(ridge_with(4, -1).find("-1"), std::string::npos) << ridge_with(4, -1);
  EXPECT_NE(ridge_with(-2, 1).find("ridges[0].height"), std::string::npos) << ridge_with(-2, 1);
  EXPECT_NE(ridge_with(kNaN, 1).find("ridges[0].height"), std::string::npos);
  EXPECT_NE(ridge_with(4, kNaN).find("ridges[0].width"), std::string::npos);
  EXPECT_EQ(ridge_with(0, 1), "");  // a flat ridge is allowed

  Seabed s = ridge_and_mound();
  s.mounds.push_back({Vec2(5, 5), 1.0, 0.0});
  EXPECT_NE(refusal(s).find("mounds[1].width"), std::string::npos) << refusal(s);
  s.mounds[1].width = 1.0;
  s.mounds[1].height = -0.5;
  EXPECT_NE(refusal(s).find("mounds[1].height"), std::string::npos) << refusal(s);
  s.mounds[1].height = 1.0;
  s.mounds[1].at.x() = kNaN;
  EXPECT_NE(refusal(s).find("mounds[1].at"), std::string::npos) << refusal(s);
  s.mounds[1].at.x() = 5;
  s.ridges[0].to.y() = kNaN;
  EXPECT_NE(refusal(s).find("ridges[0].from/to"), std::string::npos) << refusal(s);
  s.ridges[0].to.y() = 0;
  s.depth = kNaN;
  EXPECT_NE(refusal(s).find("depth"), std::string::npos) << refusal(s);

  // The world map checks its seabed.
  WorldSpec spec;
  spec.bounds = {Vec3(-5, -5, -5), Vec3(5, 5, 5)};
  spec.seabed = ridge_and_mound();
  spec.seabed->ridges[0].width = 0;
  try {
    WorldMap map(spec);
    ADD_FAILURE() << "a ridge of zero width was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("seabed: ridges[0].width"), std::string::npos) << e.what();
  }
}

// ---- 4. the seabed in the world map ----------------------------------------------------------

// A flat bottom at 15.1 m with one mound at the origin, in a 40 m box: (15, 15) is beyond the
// mound's 6-width reach (the bottom there is exactly flat).
WorldSpec seabed_world() {
  WorldSpec spec;
  spec.bounds = {Vec3(-20, -20, 0), Vec3(20, 20, 20)};
  spec.resolution = 0.25;
  Seabed bed;
  bed.depth = 15.1;
  bed.mounds.push_back({Vec2(0, 0), 3.0, 2.0});
  spec.seabed = bed;
  return spec;
}

Capsule level_hull(const Vec3& centre, double radius = 0.1) {
  return {centre - Vec3(0.8, 0, 0), centre + Vec3(0.8, 0, 0), radius};
}

class SeabedWorld : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { map_ = new WorldMap(seabed_world()); }
  static void TearDownTestSuite() {
    delete map_;
    map_ = nullptr;
  }
  static WorldMap* map_;
  const Seabed& bed() const { return *map_->seabed(); }
};
WorldMap* SeabedWorld::map_ = nullptr;

TEST_F(SeabedWorld, AHullBelowTheBottomCollidesAndOneAboveDoesNot) {
  ASSERT_TRUE(map_->seabed().has_value());
  EXPECT_DOUBLE_EQ(bed().depth, 15.1);
  // Flat bottom: a hull 0.5 m into it (axis 0.5 m below, radius 0.1).
  const Capsule buried = level_hull(Vec3(15, 15, 15.6));
  EXPECT_TRUE(map_->in_collision(buried));
  EXPECT_NEAR(map_->clearance(buried), -0.6, 0.01);
  // Its lowest point 1 m above the bottom.
  const Capsule above = level_hull(Vec3(15, 15, 15.1 - 1.0 - 0.1));
  EXPECT_FALSE(map_->in_collision(above));
  EXPECT_NEAR(map_->clearance(above), 1.0, 0.01);
  // Touching by 2 cm.
  EXPECT_TRUE(map_->in_collision(level_hull(Vec3(15, 15, 15.1 - 0.08))));
}

TEST_F(SeabedWorld, ClearanceOverTheMoundMatchesABruteForceDistance) {
  // Tilted hulls over the mound's flank and its summit, 1 m above: the distance from the axis
  // to a 2 cm sampling of the surface, less the radius.
  const std::vector<Capsule> hulls = {
      {Vec3(1.0, -0.5, 11.0), Vec3(2.4, 0.3, 11.8), 0.1},
      {Vec3(-0.8, 0.0, 10.9), Vec3(0.8, 0.0, 10.9), 0.1},
      {Vec3(-3.5, 1.0, 12.6), Vec3(-2.3, 1.9, 12.2), 0.095},
      {Vec3(2.0, 2.0, 12.0), Vec3(3.0, 2.5, 13.0), 0.2},  // axis end in the water, hull 0.5 m off
  };
  for (const Capsule& c : hulls) {
    const double truth = brute_hull_clearance(bed(), c, 3.0, 0.02);
    EXPECT_NEAR(map_->clearance(c), truth, 0.01) << c.a.transpose() << " - " << c.b.transpose();
    EXPECT_EQ(map_->in_collision(c), truth <= 0) << c.a.transpose();
  }
  // Below the summit by 0.3 m: in contact.
  const Capsule into = level_hull(Vec3(0, 0, 12.1 + 0.3));
  EXPECT_TRUE(map_->in_collision(into));
  EXPECT_NEAR(map_->clearance(into), brute_hull_clearance(bed(), into, 2.0, 0.02), 0.01);
}

// The origins lie off the cells' faces (ARayFromACellFaceHitsTheBottom starts on them).
TEST_F(SeabedWorld, ARayStraightDownHitsTheBottomWithinOneCell) {
  const double res = map_->resolution();
  const Vec3 down(0, 0, 1);
  // Over the flat bottom: the true range is 15.1 - 5 = 10.1.
  const Vec3 o(15.1, 14.9, 5);
  const auto flat = map_->cast_ray(o, down, 30);
  ASSERT_TRUE(flat.has_value());
  EXPECT_NEAR(*flat, 10.1, res);
  EXPECT_LE(*flat, 10.1 + 1e-9);  // the ray enters the cell the bottom lies in
  // Over the summit and the flank: the Gaussian's depth there, less 5.
  for (const Vec2& q : {Vec2(0.1, 0.1), Vec2(2.03, 0.07), Vec2(-1.1, 3.3), Vec2(4.4, -4.6)}) {
    const double bottom = 15.1 - gaussian(3.0, 2.0, q.norm());
    const auto hit = map_->cast_ray(Vec3(q.x(), q.y(), 5), down, 30);
    ASSERT_TRUE(hit.has_value()) << q.transpose();
    EXPECT_NEAR(*hit, bottom - 5.0, res) << q.transpose();
  }
  // Out of range, and upward: no return.
  EXPECT_FALSE(map_->cast_ray(o, down, 9.0).has_value());
  EXPECT_FALSE(map_->cast_ray(o, Vec3(0, 0, -1), 30).has_value());
  // The sonar's fan through the bitmap agrees with cast_ray.
  const std::vector<Vec3> dirs = {down, Vec3(0.3, 0, 1).normalized(), Vec3(0, -0.4, 1).normalized(),
                                  Vec3(0, 0, -1)};
  std::vector<double> ranges;
  map_->cast_rays(o, dirs, 30, ranges);
  ASSERT_EQ(ranges.size(), dirs.size());
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const auto one = map_->cast_ray(o, dirs[i], 30);
    if (one) {
      EXPECT_NEAR(ranges[i], *one, 1e-6) << i;
    } else {
      EXPECT_TRUE(std::isinf(ranges[i])) << i;
    }
  }
  EXPECT_NEAR(ranges[0], 10.1, res);
  // Slanted rays over the flat bottom: the range to the plane is the vertical gap / cos.
  EXPECT_NEAR(ranges[1], 10.1 * Vec3(0.3, 0, 1).norm(), res * Vec3(0.3, 0, 1).norm());
  EXPECT_NEAR(ranges[2], 10.1 * Vec3(0, 0.4, 1).norm(), res * Vec3(0, 0.4, 1).norm());
  EXPECT_TRUE(std::isinf(ranges[3]));
}

// A ray with a zero component from an origin exactly on a cell face along that axis (every other
// block face at 0.25 m): the walk must not lose the bottom to the rounding of its face distances,
// and finds what the OcTree's castRay finds.
TEST_F(SeabedWorld, ARayFromACellFaceHitsTheBottom) {
  const octomap::OcTree& tree = map_->octree();
  for (int i = -68; i <= 68; ++i) {
    const Vec3 o(0.25 * i, 15.1, 5);
    const auto hit = map_->cast_ray(o, Vec3(0, 0, 1), 30);
    octomap::point3d end;
    EXPECT_TRUE(tree.castRay(octomap::point3d(static_cast<float>(o.x()), 15.1f, 5.0f),
                             octomap::point3d(0, 0, 1), end, true, 30.0));
    ASSERT_TRUE(hit.has_value()) << "straight down from x = " << o.x();
    EXPECT_NEAR(*hit, bed().depth_at(o.x(), o.y()) - 5.0, map_->resolution()) << o.x();
  }
}

TEST_F(SeabedWorld, TheOcTreeHoldsTheBottomsShell) {
  const octomap::OcTree& tree = map_->octree();
  auto occupied = [&](double x, double y, double z) {
    const octomap::OcTreeNode* node =
        tree.search(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z));
    return node != nullptr && tree.isNodeOccupied(node);
  };
  // Flat bottom at 15.1: the cell [15.0, 15.25] has its centre below the bottom.
  EXPECT_FALSE(occupied(15.1, 15.1, 14.6));
  EXPECT_TRUE(occupied(15.1, 15.1, 15.2));
  EXPECT_TRUE(occupied(15.1, 15.1, 16.5));   // within the 2 m shell
  EXPECT_FALSE(occupied(15.1, 15.1, 17.6));  // below it
  EXPECT_TRUE(occupied(-18.9, 7.3, 15.2));   // everywhere over the workspace
  // The summit at 12.1.
  EXPECT_FALSE(occupied(0.1, 0.1, 11.6));
  EXPECT_TRUE(occupied(0.1, 0.1, 12.3));
  // Under every column of a line across the mound, the first occupied cell is within a cell of
  // the bottom.
  const double res = map_->resolution();
  for (double y = -6.0; y <= 6.0; y += 0.5) {
    const double x = 0.1, bottom = bed().depth_at(x, y);
    double first = -1;
    for (double z = 10.0; z < 18.0; z += res / 5) {
      if (occupied(x, y, z)) {
        first = z;
        break;
      }
    }
    EXPECT_NEAR(first, bottom, 1.5 * res) << "column at y = " << y;
  }
}

TEST_F(SeabedWorld, NearestReportsTheSeabedAsASurface) {
  // 3 m above the flat bottom: straight down, the equivalent sphere below.
  const Vec3 p(15, 15, 12.1);
  const auto flat = map_->nearest(p, 4);
  ASSERT_EQ(flat.size(), 1u);
  EXPECT_EQ(flat[0].source, NearbyObstacle::Source::seabed);
  EXPECT_EQ(flat[0].index, -1);
  EXPECT_NEAR(flat[0].distance, 3.0, 1e-9);
  EXPECT_NEAR(flat[0].elevation, -sim::kPi / 2, 1e-9);  // below
  EXPECT_NEAR((flat[0].center - p).norm() - flat[0].radius, 3.0, 1e-9);
  EXPECT_NEAR(flat[0].center.x(), 15.0, 1e-9);
  EXPECT_NEAR(flat[0].center.y(), 15.0, 1e-9);
  // Beside the mound: the distance against the brute force, the sphere tangent to the bottom.
  for (const Vec3& q : {Vec3(2.5, 0.5, 12.0), Vec3(-1.0, -2.0, 11.0), Vec3(1.5, 0.0, 13.8)}) {
    const auto near = map_->nearest(q, 1);
    ASSERT_EQ(near.size(), 1u);
    EXPECT_EQ(near[0].source, NearbyObstacle::Source::seabed);
    const double truth = brute_signed_distance(bed(), q);
    EXPECT_NEAR(near[0].distance, truth, 1e-3) << q.transpose();
    EXPECT_NEAR((near[0].center - q).norm() - near[0].radius, near[0].distance, 1e-9);
    EXPECT_LT(near[0].elevation, 0.0);  // the bottom is below
    EXPECT_NEAR(map_->static_clearance(q), truth, 1e-3);
    EXPECT_NEAR(map_->structure_clearance(q), truth, 1e-3);
  }
}

TEST(SeabedWorldWithShapes, NearestOrdersTheSeabedAmongTheShapes) {
  WorldSpec spec = seabed_world();
  spec.shapes.push_back(Sphere{Vec3(15, 10, 12.1), 1.0});  // 4 m from p's surface
  const WorldMap map(spec);
  const Vec3 p(15, 15, 13.1);  // 2 m above the flat bottom
  const auto near = map.nearest(p, 2);
  ASSERT_EQ(near.size(), 2u);
  EXPECT_EQ(near[0].source, NearbyObstacle::Source::seabed);
  EXPECT_NEAR(near[0].distance, 2.0, 1e-9);
  EXPECT_EQ(near[1].source, NearbyObstacle::Source::shape);
  EXPECT_NEAR(near[1].distance, std::hypot(5.0, 1.0) - 1.0, 1e-9);
  // structure_clearance leaves spheres out, static_clearance does not.
  const Vec3 q(15, 11.5, 12.1);  // 0.5 m off the sphere, 3 m above the bottom
  EXPECT_NEAR(map.static_clearance(q), 0.5, 1e-9);
  EXPECT_NEAR(map.structure_clearance(q), 3.0, 1e-9);
}

// Distance from p to an axis-aligned box of centre c and half extents e, written out.
double box_distance(const Vec3& p, const Vec3& c, const Vec3& e) {
  const Vec3 d = ((p - c).cwiseAbs() - e).cwiseMax(0.0);
  return d.norm();
}

// structure_clearance_bound (what pid_apf's opening search skips ahead by): below the true
// distance to the structures and changing by at most the way moved, over a ridge, a mound and a
// box, at points from 0.2 to 12 m above the bottom.
TEST(SeabedWorldWithShapes, TheClearanceBoundIsBelowTheDistanceAndMovesByAtMostTheWayMoved) {
  WorldSpec spec;
  spec.bounds = {Vec3(-15, -15, 0), Vec3(15, 15, 25)};
  spec.seabed = ridge_and_mound();
  spec.shapes.push_back(Box{Vec3(6, -6, 14), Vec3(2, 1.5, 3), 0.0});
  const WorldMap map(spec);
  const Vec3 box_c(6, -6, 14), box_e(2, 1.5, 3);
  std::uint64_t state = 12345;
  const auto uniform = [&](double lo, double hi) {  // a small LCG: the test's own numbers
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  int checked = 0;
  for (int k = 0; k < 60; ++k) {
    const double x = uniform(-10, 10), y = uniform(-10, 10);
    const Vec3 p(x, y, ridge_and_mound().depth_at(x, y) - uniform(0.2, 12.0));
    if (box_distance(p, box_c, box_e) == 0.0) continue;
    const double truth =
        std::min(brute_signed_distance(*map.seabed(), p, 0.05), box_distance(p, box_c, box_e));
    const double bound = map.structure_clearance_bound(p);
    EXPECT_GE(bound, 0.0) << p.transpose();
    EXPECT_LE(bound, truth + 1e-9) << p.transpose();
    const Vec3 q = p + Vec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    EXPECT_LE(std::abs(map.structure_clearance_bound(q) - bound), (q - p).norm() + 1e-9)
        << p.transpose() << " -> " << q.transpose();
    ++checked;
  }
  EXPECT_GE(checked, 50);
  // Far above a flat bottom the bound is the height times 1 / sqrt(1 + steepest slope^2).
  const double slope = ridge_and_mound().max_slope();
  EXPECT_NEAR(map.structure_clearance_bound(Vec3(-14, 14, 5)), 15.0 / std::hypot(1.0, slope),
              1e-6);  // the ridge's tail reaches there at 2e-7 m
}

}  // namespace
}  // namespace auvnav::maps

// ---- 5. mission files ------------------------------------------------------------------------

namespace auvnav::missions {
namespace {

using test_support::mentions;
using test_support::problems_of;

const char* kSeabedMission = R"(name: bed
start: {position: [0, 0, 5], heading_deg: 0}
targets:
  - {position: [30, 0, 10]}
world:
  bounds: {min: [-20, -20, -5], max: [40, 20, 30]}
  seabed:
    depth: 25
    ridges:
      - {from: [10, -15], to: [12, 15], height: 6, width: 3}
    mounds:
      - {at: [20, 5], height: 2, width: 1.5}
      - {at: [-5, -5], height: 1, width: 2}
)";

TEST(SeabedMissionFile, ReadsTheSeabed) {
  const Mission m = parse_mission(kSeabedMission, "bed.yaml");
  ASSERT_TRUE(m.world.seabed.has_value());
  const maps::Seabed& s = *m.world.seabed;
  EXPECT_DOUBLE_EQ(s.depth, 25.0);
  ASSERT_EQ(s.ridges.size(), 1u);
  EXPECT_EQ(s.ridges[0].from, maps::Vec2(10, -15));
  EXPECT_EQ(s.ridges[0].to, maps::Vec2(12, 15));
  EXPECT_DOUBLE_EQ(s.ridges[0].height, 6.0);
  EXPECT_DOUBLE_EQ(s.ridges[0].width, 3.0);
  ASSERT_EQ(s.mounds.size(), 2u);
  EXPECT_EQ(s.mounds[0].at, maps::Vec2(20, 5));
  EXPECT_DOUBLE_EQ(s.mounds[0].height, 2.0);
  EXPECT_DOUBLE_EQ(s.mounds[0].width, 1.5);
  EXPECT_EQ(s.mounds[1].at, maps::Vec2(-5, -5));
  EXPECT_DOUBLE_EQ(s.mounds[1].height, 1.0);
  EXPECT_DOUBLE_EQ(s.mounds[1].width, 2.0);
  // A world without `seabed` has none.
  const Mission plain = parse_mission("targets: [{position: [0, 30, 5]}]\n", "plain.yaml");
  EXPECT_FALSE(plain.world.seabed.has_value());
}

TEST(SeabedMissionFile, ATargetInTheBottomIsRefused) {
  Mission m = parse_mission(kSeabedMission, "bed.yaml");
  const maps::WorldMap ok(m.world);
  EXPECT_NO_THROW(check_mission_geometry(m, ok, sim::Remus100Parameters{}));
  m.targets[0].target.position = Vec3(11, 0, 20.5);  // the crest is at 19; 1.5 m into the ridge
  EXPECT_THROW(check_mission_geometry(m, ok, sim::Remus100Parameters{}), MissionError);
  m.targets[0].target.position = Vec3(30, 0, 10);
  m.start.position = Vec3(0, 0, 24.95);  // the hull touches the flat bottom at 25
  EXPECT_THROW(check_mission_geometry(m, ok, sim::Remus100Parameters{}), MissionError);
}

TEST(SeabedMissionFile, AMisspelledAndAMissingKeyAreRefusedWithTheirLine) {
  const auto misspelled = problems_of(R"(name: bed
targets: [{position: [30, 0, 10]}]
world:
  seabed:
    depth: 25
    ridges:
      - {from: [10, -15], to: [12, 15], height: 6, widht: 3}
)");
  EXPECT_TRUE(mentions(misspelled, "bad.yaml:7:") &&
              mentions(misspelled, "world.seabed.ridges[0].widht: unknown key"))
      << ::testing::PrintToString(misspelled);
  EXPECT_TRUE(mentions(misspelled, "world.seabed.ridges[0].width: missing"))
      << ::testing::PrintToString(misspelled);

  const auto missing = problems_of(R"(name: bed
targets: [{position: [30, 0, 10]}]
world:
  seabed:
    depth: 25
    mounds:
      - {at: [1, 2], height: 1, width: 1}
    ridges:
      - {from: [10, -15], to: [12, 15], width: 3}
)");
  ASSERT_EQ(missing.size(), 1u) << ::testing::PrintToString(missing);
  EXPECT_NE(missing[0].find("bad.yaml:9:"), std::string::npos) << missing[0];
  EXPECT_NE(missing[0].find("world.seabed.ridges[0].height: missing"), std::string::npos)
      << missing[0];

  // A width of zero and a negative height are refused by the reader too.
  const auto zero = problems_of(R"(targets: [{position: [30, 0, 10]}]
world:
  seabed: {depth: 25, mounds: [{at: [1, 2], height: -1, width: 0}]}
)");
  EXPECT_TRUE(mentions(zero, "world.seabed.mounds[0].width")) << ::testing::PrintToString(zero);
  EXPECT_TRUE(mentions(zero, "world.seabed.mounds[0].height")) << ::testing::PrintToString(zero);
  EXPECT_TRUE(mentions(problems_of("targets: [{position: [30, 0, 10]}]\n"
                                   "world: {seabed: {depth: 25, ridges: {from: [0, 0]}}}\n"),
                       "world.seabed.ridges: expected a list"));
}

// ---- 6. the seabed family --------------------------------------------------------------------

const std::string kSeabedSuite = AUVNAV_EXAMPLES_DIR "/suites/seabed100.yaml";

bool same_seabed(const maps::Seabed& a, const maps::Seabed& b) {
  if (a.depth != b.depth || a.ridges.size() != b.ridges.size() ||
      a.mounds.size() != b.mounds.size())
    return false;
  for (std::size_t i = 0; i < a.ridges.size(); ++i) {
    const maps::SeabedRidge &x = a.ridges[i], &y = b.ridges[i];
    if (x.from != y.from || x.to != y.to || x.height != y.height || x.width != y.width)
      return false;
  }
  for (std::size_t i = 0; i < a.mounds.size(); ++i) {
    const maps::SeabedMound &x = a.mounds[i], &y = b.mounds[i];
    if (x.at != y.at || x.height != y.height || x.width != y.width) return false;
  }
  return true;
}

// The deepest the straight segment [a, b] goes into the bottom (m below it; negative if never).
double deepest_dip(const maps::Seabed& bed, const Vec3& a, const Vec3& b) {
  double deepest = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 2000; ++i) {
    const Vec3 q = a + (b - a) * (i / 2000.0);
    deepest = std::max(deepest, q.z() - bed.depth_at(q.x(), q.y()));
  }
  return deepest;
}

TEST(SeabedFamily, TheShippedSuiteIsDeterministicBlockedAndFloatsItsTargets) {
  const ScenarioFamily f = load_suite(kSeabedSuite);
  EXPECT_EQ(f.name, "seabed100");
  EXPECT_EQ(f.episodes, 100);
  const SeabedFamily& sf = f.families.seabed;
  ASSERT_TRUE(sf.enabled);
  EXPECT_DOUBLE_EQ(sf.target_altitude.lo, 4.0);
  EXPECT_DOUBLE_EQ(sf.target_altitude.hi, 7.0);
  EXPECT_DOUBLE_EQ(sf.depth.lo, 24.0);
  EXPECT_DOUBLE_EQ(sf.depth.hi, 30.0);
  for (int k = 0; k < 20; ++k) {
    const Mission m = generate_mission(f, k), again = generate_mission(f, k);
    ASSERT_TRUE(m.world.seabed.has_value()) << "task " << k;
    ASSERT_TRUE(again.world.seabed.has_value());
    const maps::Seabed& bed = *m.world.seabed;
    EXPECT_TRUE(same_seabed(bed, *again.world.seabed)) << "task " << k;
    ASSERT_EQ(m.targets.size(), again.targets.size());
    for (std::size_t i = 0; i < m.targets.size(); ++i)
      EXPECT_EQ(m.targets[i].target.position, again.targets[i].target.position) << "task " << k;
    EXPECT_EQ(m.start.position, again.start.position);
    EXPECT_EQ(m.start.heading, again.start.heading);

    EXPECT_GE(bed.depth, sf.depth.lo);
    EXPECT_LE(bed.depth, sf.depth.hi);
    ASSERT_EQ(m.targets.size(), 2u);
    EXPECT_EQ(bed.ridges.size(), m.targets.size()) << "a ridge across every leg";
    EXPECT_EQ(bed.mounds.size(), 6u);
    EXPECT_NO_THROW(maps::validate_seabed(bed, "task"));
    // The targets' altitude above the bottom below them.
    for (const MissionTarget& t : m.targets) {
      const Vec3& p = t.target.position;
      const double altitude = bed.depth_at(p.x(), p.y()) - p.z();
      EXPECT_GE(altitude, 4.0 - 1e-9) << "task " << k;
      EXPECT_LE(altitude, 7.0 + 1e-9) << "task " << k;
      EXPECT_TRUE(m.world.bounds.contains(p)) << "task " << k;
    }
    // The start: keep_clear + 1 m off the bottom, its distance between a 5 cm sampling's minimum
    // (never less than the truth) and that less how far the nearest sample can be from the true
    // nearest point (never more).
    const Vec3& s = m.start.position;
    const double vertical = bed.depth_at(s.x(), s.y()) - s.z();
    const double sampled = maps::brute_distance(bed, s, vertical, 0.05);
    const double lower =
        sampled - 0.05 / std::sqrt(2.0) * std::sqrt(1.0 + std::pow(bed.max_slope(), 2));
    EXPECT_GE(maps::signed_distance(bed, s), f.keep_clear + 1.0) << "task " << k;
    EXPECT_GE(maps::signed_distance(bed, s), lower) << "task " << k;
    EXPECT_LE(maps::signed_distance(bed, s), sampled + 1e-9) << "task " << k;
    // Every straight leg is blocked, and by the bottom itself: the line goes into it.
    for (std::size_t leg = 0; leg < m.targets.size(); ++leg) {
      const Vec3 a = leg == 0 ? m.start.position : m.targets[leg - 1].target.position;
      const Vec3 b = m.targets[leg].target.position;
      Mission one = m;
      one.start.position = a;
      one.targets = {m.targets[leg]};
      EXPECT_TRUE(straight_line_blocked(one)) << "task " << k << " leg " << leg;
      one.world.shapes.clear();  // the rocks left out: the seabed alone blocks it
      EXPECT_TRUE(straight_line_blocked(one)) << "task " << k << " leg " << leg;
      EXPECT_GT(deepest_dip(bed, a, b), 0.0) << "task " << k << " leg " << leg;
    }
  }
}

std::string seabed_suite(const std::string& seabed) {
  return "suite: t\nepisodes: 3\ntemplate:\n  world: {bounds: {min: [-36, -36, -36], max: [36, "
         "36, 36]}}\ngenerate:\n  start: {position: [0, 0, 8]}\n  targets: {count: 2, min: [-30, "
         "-30, 0], max: [30, 30, 0], min_leg_length: 30, capture_radius: 2}\n  seabed: " +
         seabed + "\n";
}

std::string suite_refusal(const std::string& seabed) {
  try {
    parse_suite(seabed_suite(seabed), "bad.yaml");
  } catch (const MissionError& e) {
    return e.what();
  }
  return "";
}

TEST(SeabedFamily, ImpossibleSettingsAreRefusedByKey) {
  // A suite like the shipped one parses and generates.
  const ScenarioFamily ok = parse_suite(seabed_suite("{depth: [24, 30]}"), "ok.yaml");
  EXPECT_TRUE(ok.families.seabed.enabled);
  EXPECT_TRUE(generate_mission(ok, 0).world.seabed.has_value());
  // Targets whose capture sphere (2 m) would reach within 0.5 m of the bottom.
  const std::string low = suite_refusal("{target_altitude: [2, 3]}");
  EXPECT_NE(low.find("bad.yaml:"), std::string::npos) << low;
  EXPECT_NE(low.find("generate.seabed.target_altitude"), std::string::npos) << low;
  EXPECT_EQ(suite_refusal("{target_altitude: [2.5, 3]}"), "");  // 2 + 0.5 is enough
  // A bottom below the workspace (z up to 36), and one too shallow for the targets above it.
  const std::string deep = suite_refusal("{depth: [30, 40]}");
  EXPECT_NE(deep.find("generate.seabed.depth"), std::string::npos) << deep;
  const std::string shallow = suite_refusal("{depth: [-32, -30], target_altitude: [4, 7]}");
  EXPECT_NE(shallow.find("generate.seabed.depth"), std::string::npos) << shallow;
  // A misspelled key.
  const std::string key = suite_refusal("{depht: [24, 30]}");
  EXPECT_NE(key.find("generate.seabed.depht: unknown key"), std::string::npos) << key;
}

}  // namespace
}  // namespace auvnav::missions
