// The forward-looking sonar and the map's ray casting, against ranges worked out here from the
// geometry and the cells' placement (a cell is occupied when its centre is inside a shape), and
// against OctoMap's own castRay.
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/sonar.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/rng.hpp>

#include "error_of.hpp"

namespace auvnav::maps {
namespace {

namespace fs = std::filesystem;
using sim::kPi;

constexpr double kRes = 0.25;

double deg(double x) {
  return x * kPi / 180;
}

WorldSpec cube_world(double half = 20) {
  WorldSpec spec;
  spec.bounds = {Vec3::Constant(-half), Vec3::Constant(half)};
  spec.resolution = kRes;
  return spec;
}

SonarSpec one_beam() {  // along body x
  SonarSpec s;
  s.horizontal_beams = 1;
  s.vertical_beams = 1;
  s.range_noise = 0;
  return s;
}

// A beam's body direction, as the header defines it.
Vec3 beam(const SonarSpec& s, int row, int col) {
  const double h = s.horizontal_fov_deg * kPi / 180, v = s.vertical_fov_deg * kPi / 180;
  const double az = -h / 2 + (col + 0.5) * h / s.horizontal_beams;
  const double el = v / 2 - (row + 0.5) * v / s.vertical_beams;
  return {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), -std::sin(el)};
}

// Rz(yaw) Ry(pitch), written out (roll zero).
Vec3 to_earth(const Vec3& d, double pitch, double yaw) {
  const double cp = std::cos(pitch), sp = std::sin(pitch), cy = std::cos(yaw), sy = std::sin(yaw);
  const Vec3 pitched(cp * d.x() + sp * d.z(), d.y(), -sp * d.x() + cp * d.z());
  return {cy * pitched.x() - sy * pitched.y(), sy * pitched.x() + cy * pitched.y(), pitched.z()};
}

// The first cell along x at or past `face` whose centre is at or past it: its lower face.
double first_cell_face(double face) {
  return std::ceil(face / kRes - 0.5) * kRes;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "auvnav_test_sonar";
  fs::create_directories(dir);
  return dir / name;
}

using test_support::error_of;

TEST(Sonar, BeamMeetsAWallAtTheFirstCellBoundary) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Box{Vec3(11.1, 0, 0), Vec3(1, 17, 17), 0.0});  // face at x = 10.1
  const WorldMap map(spec);
  const double face = first_cell_face(10.1);
  ASSERT_DOUBLE_EQ(face, 10.0);  // cell [10, 10.25) has its centre 10.125 inside
  const Vec3 at(0, 0.1, 0.1);
  const SonarScan ahead = Sonar(one_beam()).scan(map, at, 0, 0, 0, nullptr);
  ASSERT_EQ(ahead.ranges.size(), 1u);
  EXPECT_EQ(ahead.returned[0], 1);
  EXPECT_NEAR(ahead.ranges[0], face, 1e-9);

  // The whole fan meets the plane x = 10 where each beam crosses it.
  SonarSpec fan;
  fan.range_noise = 0;
  const SonarScan scan = Sonar(fan).scan(map, at, 0, 0, 0, nullptr);
  ASSERT_EQ(scan.ranges.size(), 128u);
  for (int r = 0; r < fan.vertical_beams; ++r) {
    for (int c = 0; c < fan.horizontal_beams; ++c) {
      const int i = r * fan.horizontal_beams + c;
      EXPECT_EQ(scan.returned[i], 1) << "beam " << i;
      EXPECT_NEAR(scan.ranges[i], face / beam(fan, r, c).x(), 1e-9) << "beam " << i;
    }
  }
}

TEST(Sonar, YawedBoxAndPileAtTheirDistances) {
  // Heading 30 deg, a box yawed the same, its near face 11 m ahead: the cells' surface is within
  // half a cell diagonal of the face.
  WorldSpec spec = cube_world();
  const double yaw = kPi / 6;
  const Vec3 heading(std::cos(yaw), std::sin(yaw), 0);
  spec.shapes.push_back(Box{12 * heading, Vec3(1, 3, 3), yaw});
  const Sonar sonar(one_beam());
  const SonarScan box = sonar.scan(WorldMap(spec), Vec3::Zero(), 0, 0, yaw, nullptr);
  EXPECT_EQ(box.returned[0], 1);
  EXPECT_NEAR(box.ranges[0], 11.0, std::sqrt(3.0) / 2 * kRes);

  // A vertical pile of radius 0.5 at x = 8: in the row of cells y, z in [0, 0.25) (centres
  // 0.125), the cells whose centres are within the chord are occupied.
  WorldSpec piles = cube_world();
  piles.shapes.push_back(Cylinder{Vec3(8, 0, 0), Vec3::UnitZ(), 0.5, 5});
  const double half_chord = std::sqrt(0.5 * 0.5 - 0.125 * 0.125);
  const double expected = first_cell_face(8 - half_chord);
  ASSERT_DOUBLE_EQ(expected, 7.5);
  const SonarScan pile = sonar.scan(WorldMap(piles), Vec3(0, 0.1, 0.1), 0, 0, 0, nullptr);
  EXPECT_EQ(pile.returned[0], 1);
  EXPECT_NEAR(pile.ranges[0], expected, 1e-9);
}

TEST(Sonar, SeesAMapCellLoadedFromABtFile) {
  octomap::OcTree cells(kRes);
  cells.updateNode(octomap::point3d(5.125f, 0.125f, 0.125f), true);  // cell [5, 5.25) on x
  ASSERT_TRUE(cells.writeBinary(scratch("one_cell.bt").string()));
  WorldSpec spec = cube_world(8);  // small: map files bring a distance field over the workspace
  spec.map_files.push_back(scratch("one_cell.bt"));
  const WorldMap map(spec);
  const Sonar sonar(one_beam());
  const SonarScan hit = sonar.scan(map, Vec3(0, 0.1, 0.1), 0, 0, 0, nullptr);
  EXPECT_EQ(hit.returned[0], 1);
  EXPECT_NEAR(hit.ranges[0], 5.0, 1e-9);
  const SonarScan beside = sonar.scan(map, Vec3(0, 0.3, 0.1), 0, 0, 0, nullptr);  // next row
  EXPECT_EQ(beside.returned[0], 0);
}

TEST(Sonar, MovingSphereAtItsClosedFormRange) {
  WorldSpec spec = cube_world();
  spec.moving.push_back(
      {2.0, std::make_shared<BackAndForth>(Vec3(10, -5, 0.5), Vec3(10, 5, 0.5), 1.0, 0.0)});
  WorldMap map(spec);
  map.set_time(6.0);  // at (10, 1, 0.5)
  const Vec3 at(0, 0, 0);
  const double expected = 10 - std::sqrt(2.0 * 2.0 - 1.0 * 1.0 - 0.5 * 0.5);
  const SonarScan scan = Sonar(one_beam()).scan(map, at, 0, 0, 0, nullptr);
  EXPECT_EQ(scan.returned[0], 1);
  EXPECT_NEAR(scan.ranges[0], expected, 1e-12);
  map.set_time(0.0);  // at (10, -5, 0.5): the beam passes 5 m from its centre
  EXPECT_EQ(Sonar(one_beam()).scan(map, at, 0, 0, 0, nullptr).returned[0], 0);
}

TEST(Sonar, NoReturnReadsMaxRangeAndCastRaysInfinity) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Sphere{Vec3(15, 0, 0), 1.0});
  const WorldMap map(spec);
  SonarSpec s = one_beam();
  s.max_range = 10;  // the sphere is 14 m away
  s.range_noise = 0.5;
  sim::Rng noise(1);
  const SonarScan scan = Sonar(s).scan(map, Vec3::Zero(), 0, 0, 0, &noise);
  EXPECT_EQ(scan.returned[0], 0);
  EXPECT_EQ(scan.ranges[0], 10.0);  // no noise on no return
  EXPECT_EQ(noise, sim::Rng(1));    // and no draw
  std::vector<double> ranges;
  map.cast_rays(Vec3::Zero(), {Vec3::UnitX(), Vec3::UnitY()}, 10.0, ranges);
  EXPECT_TRUE(std::isinf(ranges[0]));
  EXPECT_TRUE(std::isinf(ranges[1]));
  // Just in range: the row of cells y, z in [0, 0.25) meets the sphere's chord at 14.0.
  map.cast_rays(Vec3::Zero(), {Vec3::UnitX()}, 14.0, ranges);
  const double face = first_cell_face(15 - std::sqrt(1 - 2 * 0.125 * 0.125));
  ASSERT_DOUBLE_EQ(face, 14.0);
  EXPECT_EQ(ranges[0], face);
  // A ray starting inside an obstacle hits at 0; bad input is refused.
  EXPECT_EQ(map.cast_ray(Vec3(15, 0, 0), Vec3::UnitX(), 5.0), 0.0);
  EXPECT_NE(error_of([&] {
              map.cast_rays(Vec3::Zero(), {Vec3(1, 1, 0)}, 5.0, ranges);
            }).find("cast_rays: direction 0 (1, 1, 0), expected a unit vector"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              map.cast_ray(Vec3(NAN, 0, 0), Vec3::UnitX(), 5.0);
            }).find("expected finite coordinates"),
            std::string::npos);
}

TEST(Sonar, BeamsRunTopPortFirstAndTurnWithThePose) {
  const SonarSpec fan;
  const Sonar sonar(fan);
  const std::vector<Vec3>& body = sonar.body_directions();
  ASSERT_EQ(body.size(), 128u);
  EXPECT_LT(body[0].y(), 0);   // port
  EXPECT_LT(body[0].z(), 0);   // up
  EXPECT_GT(body[15].y(), 0);  // the last of the top row: starboard
  EXPECT_LT(body[15].z(), 0);
  EXPECT_GT(body[127].z(), 0);  // the bottom row: down
  EXPECT_NEAR(std::atan2(-body[0].z(), std::hypot(body[0].x(), body[0].y())), deg(15 - 1.875),
              1e-12);
  EXPECT_NEAR(std::atan2(body[0].y(), body[0].x()), deg(-60 + 3.75), 1e-12);
  for (int i = 0; i < 128; ++i)
    EXPECT_NEAR((body[i] - beam(fan, i / 16, i % 16)).norm(), 0.0, 1e-12) << "beam " << i;

  // Heading east, nose 10 deg up: beam 0 points north (port) and up.
  const double pitch = deg(10), yaw = kPi / 2;
  const WorldMap empty(cube_world());
  const SonarScan scan = sonar.scan(empty, Vec3::Zero(), 0, pitch, yaw, nullptr);
  for (int i = 0; i < 128; ++i) {
    EXPECT_NEAR((scan.directions[i] - to_earth(body[i], pitch, yaw)).norm(), 0.0, 1e-12)
        << "beam " << i;
  }
  EXPECT_GT(scan.directions[0].x(), 0);
  EXPECT_LT(scan.directions[0].z(), 0);

  // A ball 15 m along beam 0 and another along beam 127: only those beams return.
  WorldSpec spec = cube_world();
  const double r = 0.5;
  spec.shapes.push_back(Sphere{15 * scan.directions[0], r});
  spec.shapes.push_back(Sphere{15 * scan.directions[127], r});
  const SonarScan balls = sonar.scan(WorldMap(spec), Vec3::Zero(), 0, pitch, yaw, nullptr);
  for (int i = 0; i < 128; ++i) {
    if (i == 0 || i == 127) {
      EXPECT_EQ(balls.returned[i], 1);
      EXPECT_NEAR(balls.ranges[i], 15 - r, std::sqrt(3.0) / 2 * kRes);
    } else {
      EXPECT_EQ(balls.returned[i], 0) << "beam " << i;
    }
  }
}

TEST(Sonar, RollTurnsTheFanAboutTheNose) {
  // Rolled 90 deg to starboard, the body's starboard axis points down: the port column's beams
  // (body y < 0) point up.
  const Eigen::Matrix3d r = body_to_earth_rpy(kPi / 2, 0, 0);
  EXPECT_NEAR((r * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((body_to_earth_rpy(0, 0.3, -1.1) - sim::body_to_earth(0.3, -1.1)).norm(), 0, 1e-15);
}

// Same cells as OctoMap's castRay on random rays through a random world, and the distance is the
// entry into that cell's box.
TEST(Sonar, FastCastMeetsTheSameFirstCellAsOctomapCastRay) {
  sim::Rng rng(42);
  WorldSpec spec = cube_world(15);
  for (int i = 0; i < 45; ++i) {
    const Vec3 c(rng.uniform(-12, 12), rng.uniform(-12, 12), rng.uniform(-12, 12));
    switch (i % 3) {
      case 0:
        spec.shapes.push_back(Sphere{c, rng.uniform(0.5, 2.5)});
        break;
      case 1:
        spec.shapes.push_back(
            Box{c, Vec3(rng.uniform(0.2, 3), rng.uniform(0.2, 3), rng.uniform(0.2, 3)),
                rng.uniform(-kPi, kPi)});
        break;
      default:
        spec.shapes.push_back(Cylinder{c,
                                       Vec3(rng.normal(), rng.normal(), rng.normal()).normalized(),
                                       rng.uniform(0.2, 1.5), rng.uniform(1, 6)});
    }
  }
  const WorldMap map(spec);
  const octomap::OcTree& tree = map.octree();
  int hits = 0, misses = 0;
  for (int k = 0; k < 1000; ++k) {
    // Float coordinates and a float unit direction: what castRay computes with.
    const octomap::point3d of(static_cast<float>(rng.uniform(-14, 14)),
                              static_cast<float>(rng.uniform(-14, 14)),
                              static_cast<float>(rng.uniform(-14, 14)));
    // Every fourth ray along an axis, every fourth in a coordinate plane (zero components).
    octomap::point3d raw(static_cast<float>(rng.normal()), static_cast<float>(rng.normal()),
                         static_cast<float>(rng.normal()));
    if (k % 4 == 0) {
      const int axis = k / 4 % 3;
      for (int a = 0; a < 3; ++a)
        if (a != axis) raw(static_cast<unsigned>(a)) = 0.0f;
    } else if (k % 4 == 1) {
      raw(static_cast<unsigned>(k / 4 % 3)) = 0.0f;
    }
    const octomap::point3d df = raw.normalized();
    const Vec3 o(of.x(), of.y(), of.z());
    const Vec3 d = Vec3(df.x(), df.y(), df.z()).normalized();
    octomap::point3d end;
    const bool octomap_hit = tree.castRay(of, df, end, true, 100.0);
    const std::optional<double> t = map.cast_ray(o, d, 100.0);
    ASSERT_EQ(t.has_value(), octomap_hit) << "ray " << k;
    if (!t) {
      ++misses;
      continue;
    }
    ++hits;
    const Vec3 inside = o + (*t + 1e-6) * d;
    const octomap::OcTreeKey key = tree.coordToKey(inside.x(), inside.y(), inside.z());
    EXPECT_EQ(key, tree.coordToKey(end)) << "ray " << k;
    // The entry into the box of octomap's cell, by slabs.
    double t_in = 0, t_out = 1e9;
    for (int a = 0; a < 3; ++a) {
      const double lo = (static_cast<int>(key[static_cast<unsigned>(a)]) - 32768) * kRes;
      double t0 = (lo - o[a]) / d[a], t1 = (lo + kRes - o[a]) / d[a];
      if (t0 > t1) std::swap(t0, t1);
      t_in = std::max(t_in, t0);
      t_out = std::min(t_out, t1);
    }
    EXPECT_LE(t_in, t_out + 1e-9) << "ray " << k;
    EXPECT_NEAR(*t, t_in, 1e-9) << "ray " << k;
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
}

// Occupied cells spread over more than the grid may cover: the rays go through castRay.
TEST(Sonar, WorldTooLargeForTheGridCastsThroughOctomap) {
  WorldSpec spec = cube_world(1000);
  spec.shapes.push_back(Sphere{Vec3(-900, -900, -900), 2.0});
  spec.shapes.push_back(Sphere{Vec3(900, 900, 900), 2.0});
  const WorldMap map(spec);
  EXPECT_EQ(map.ray_grid_bytes(), 0u);
  const std::optional<double> t = map.cast_ray(Vec3(-890, -900.1, -900.1), -Vec3::UnitX(), 40.0);
  ASSERT_TRUE(t.has_value());
  EXPECT_NEAR(*t, 8.0, kRes);
  EXPECT_EQ(map.cast_ray(Vec3(-900, -900, -900), Vec3::UnitY(), 1.0), 0.0);  // inside
  spec.shapes.pop_back();  // one sphere: a grid of a few blocks
  EXPECT_GT(WorldMap(spec).ray_grid_bytes(), 0u);
}

TEST(Sonar, BadSpecIsRefusedNamingTheField) {
  SonarSpec s;
  EXPECT_NO_THROW(validate_sonar(s, "front sonar"));
  s.horizontal_beams = 0;
  EXPECT_EQ(error_of([&] { validate_sonar(s, "front sonar"); }),
            "front sonar: horizontal_beams = 0, expected an integer in [1, 4096]");
  s = SonarSpec{};
  s.horizontal_beams = 100;
  s.vertical_beams = 100;
  EXPECT_NE(error_of([&] {
              Sonar x(s);
            }).find("sonar: horizontal_beams * vertical_beams = 10000, expected at most 4096"),
            std::string::npos);
  auto field = [](void (*edit)(SonarSpec&)) {
    SonarSpec bad;
    edit(bad);
    return error_of([&] { Sonar x(bad); });
  };
  EXPECT_NE(field([](SonarSpec& x) {
              x.horizontal_fov_deg = 400;
            }).find("horizontal_fov_deg = 400, expected an angle in (0, 360] deg"),
            std::string::npos);
  EXPECT_NE(field([](SonarSpec& x) { x.vertical_fov_deg = 180; }).find("vertical_fov_deg = 180"),
            std::string::npos);
  EXPECT_NE(field([](SonarSpec& x) {
              x.max_range = std::numeric_limits<double>::infinity();
            }).find("max_range = inf, expected a finite range > 0 m"),
            std::string::npos);
  EXPECT_NE(field([](SonarSpec& x) { x.range_noise = -0.1; }).find("range_noise = -0.1"),
            std::string::npos);
  EXPECT_NE(field([](SonarSpec& x) {
              x.update_rate = 0;
            }).find("update_rate = 0, expected a finite rate > 0 Hz"),
            std::string::npos);
}

TEST(Sonar, NoiseIsSeededAndClamped) {
  WorldSpec spec = cube_world();
  spec.shapes.push_back(Box{Vec3(11, 0, 0), Vec3(1, 19, 19), 0.0});  // the whole fan returns
  const WorldMap map(spec);
  SonarSpec s;
  s.range_noise = 0.05;
  const Sonar sonar(s);
  const SonarScan exact = sonar.scan(map, Vec3::Zero(), 0, 0, 0, nullptr);
  sim::Rng a(7), b(7), c(8);
  const SonarScan first = sonar.scan(map, Vec3::Zero(), 0, 0, 0, &a);
  const SonarScan again = sonar.scan(map, Vec3::Zero(), 0, 0, 0, &b);
  const SonarScan other = sonar.scan(map, Vec3::Zero(), 0, 0, 0, &c);
  EXPECT_EQ(first.ranges, again.ranges);
  EXPECT_NE(first.ranges, other.ranges);
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < exact.ranges.size(); ++i) {
    const double e = first.ranges[i] - exact.ranges[i];
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(exact.ranges.size());
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.05 / std::sqrt(n));  // mean within 4 sigma
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.05, 0.2 * 0.05);  // spread about sigma
  s.range_noise = 100;                                 // clamped to [0, 40]
  const SonarScan wild = Sonar(s).scan(map, Vec3::Zero(), 0, 0, 0, &a);
  for (double r : wild.ranges) {
    EXPECT_GE(r, 0.0);
    EXPECT_LE(r, 40.0);
  }
}

TEST(Sonar, ScansFollowTheUpdateRate) {
  const WorldMap map(cube_world());
  const Sonar sonar(SonarSpec{});  // 10 Hz
  SonarState state;
  int scans = 0;
  double t = 0;
  for (int step = 0; step < 100; ++step, t += 0.01) {  // 1 s in steps of 10 ms
    if (sonar.update(state, t, map, Vec3::Zero(), 0, 0, 0, nullptr)) ++scans;
  }
  EXPECT_EQ(scans, 10);
  EXPECT_TRUE(state.has_scan);
  EXPECT_NEAR(state.last.time, 0.9, 1e-9);
  // A late call scans once and waits for the next slot of the schedule.
  EXPECT_TRUE(sonar.update(state, 1.35, map, Vec3::Zero(), 0, 0, 0, nullptr));
  EXPECT_NEAR(state.next_due, 1.4, 1e-9);
  EXPECT_FALSE(sonar.due(state, 1.39));
  EXPECT_TRUE(sonar.due(state, 1.4));
}

}  // namespace
}  // namespace auvnav::maps
