// World-map queries in a paper scene (30 m cube, 6 spheres of radius 2-4 m of which 3 move,
// 0.25 m cells), each beside the same query done the general way through FCL on the OcTree.
#include <memory>

#include <benchmark/benchmark.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/rng.hpp>

namespace {

using namespace auvnav::maps;

WorldSpec paper_scene(std::uint64_t seed) {
  auvnav::sim::Rng rng(seed);
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(30, 30, 30)};
  spec.resolution = 0.25;
  for (int i = 0; i < 3; ++i) {
    spec.shapes.push_back(Sphere{Vec3(rng.uniform(6, 24), rng.uniform(6, 24), rng.uniform(6, 24)),
                                 rng.uniform(2, 4)});
  }
  for (int i = 0; i < 3; ++i) {
    const double r = rng.uniform(2, 4);
    const Vec3 start(rng.uniform(6, 24), rng.uniform(6, 24), rng.uniform(6, 24));
    const Vec3 dir(rng.normal(), rng.normal(), rng.normal());
    spec.moving.push_back(
        {r, std::make_shared<BackAndForth>(back_and_forth_within(
                spec.bounds, start, dir, r, rng.uniform(0.3, 1.2), rng.uniform()))});
  }
  return spec;
}

// Hull poses spread over the cube, cycled through by every benchmark.
std::vector<Capsule> hull_poses() {
  auvnav::sim::Rng rng(7);
  std::vector<Capsule> out;
  for (int i = 0; i < 64; ++i) {
    out.push_back(hull_capsule(Vec3(rng.uniform(2, 28), rng.uniform(2, 28), rng.uniform(2, 28)),
                               rng.uniform(-0.5, 0.5), rng.uniform(-3, 3), 1.6, 0.19));
  }
  return out;
}

struct Scene {
  WorldMap map{paper_scene(1)};
  std::vector<Capsule> hulls = hull_poses();
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  Scene() {
    map.set_time(12.3);
    fcl_tree =
        std::make_shared<fcl::OcTreed>(std::make_shared<const octomap::OcTree>(map.octree()));
  }
};
Scene& scene() {
  static Scene s;
  return s;
}

fcl::Transform3d capsule_pose(const Capsule& c) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = 0.5 * (c.a + c.b);
  tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), (c.b - c.a).normalized())
                    .toRotationMatrix();
  return tf;
}

void BM_Collision(benchmark::State& state) {
  Scene& s = scene();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(s.map.in_collision(s.hulls[i++ % s.hulls.size()]));
}
BENCHMARK(BM_Collision);

void BM_Clearance(benchmark::State& state) {
  Scene& s = scene();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(s.map.clearance(s.hulls[i++ % s.hulls.size()]));
}
BENCHMARK(BM_Clearance);

void BM_Nearest2(benchmark::State& state) {
  Scene& s = scene();
  std::size_t i = 0;
  for (auto _ : state) {
    const Capsule& c = s.hulls[i++ % s.hulls.size()];
    benchmark::DoNotOptimize(s.map.nearest(0.5 * (c.a + c.b), 2));
  }
}
BENCHMARK(BM_Nearest2);

void BM_BuildScene(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state)
    benchmark::DoNotOptimize(WorldMap(paper_scene(seed++)));
}
BENCHMARK(BM_BuildScene)->Unit(benchmark::kMillisecond);

// The references: the static part only (the moving spheres are not in the tree), so they do
// less than the queries above.
void BM_Reference_FclCollideCapsuleOcTree(benchmark::State& state) {
  Scene& s = scene();
  std::size_t i = 0;
  for (auto _ : state) {
    const Capsule& c = s.hulls[i++ % s.hulls.size()];
    fcl::Capsuled cap(c.radius, (c.b - c.a).norm());
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    fcl::collide(&cap, capsule_pose(c), s.fcl_tree.get(), fcl::Transform3d::Identity(), request,
                 result);
    benchmark::DoNotOptimize(result.isCollision());
  }
}
BENCHMARK(BM_Reference_FclCollideCapsuleOcTree);

void BM_Reference_FclDistanceCapsuleOcTree(benchmark::State& state) {
  Scene& s = scene();
  std::size_t i = 0;
  for (auto _ : state) {
    const Capsule& c = s.hulls[i++ % s.hulls.size()];
    fcl::Capsuled cap(c.radius, (c.b - c.a).norm());
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&cap, capsule_pose(c), s.fcl_tree.get(), fcl::Transform3d::Identity(), request,
                  result);
    benchmark::DoNotOptimize(result.min_distance);
  }
}
BENCHMARK(BM_Reference_FclDistanceCapsuleOcTree)->Unit(benchmark::kMicrosecond);

void BM_Reference_RasterizeByUpdateNode(benchmark::State& state) {
  std::uint64_t seed = 1;
  for (auto _ : state) {
    const WorldSpec spec = paper_scene(seed++);
    octomap::OcTree tree(spec.resolution);
    for (const Shape& shape : spec.shapes) {
      const Sphere& sp = std::get<Sphere>(shape);
      for (double x = sp.center.x() - sp.radius; x <= sp.center.x() + sp.radius; x += 0.25)
        for (double y = sp.center.y() - sp.radius; y <= sp.center.y() + sp.radius; y += 0.25)
          for (double z = sp.center.z() - sp.radius; z <= sp.center.z() + sp.radius; z += 0.25)
            if ((Vec3(x, y, z) - sp.center).norm() <= sp.radius) tree.updateNode(x, y, z, true);
    }
    benchmark::DoNotOptimize(tree.size());
  }
}
BENCHMARK(BM_Reference_RasterizeByUpdateNode)->Unit(benchmark::kMillisecond);

// A seabed like seabed100's (a bottom at 27 m, two ridges, six mounds) under a 72 m workspace:
// the hull's clearance through the foot-point search, beside FCL's distance from the same hull
// to the seabed's cells in the OcTree (the general route, accurate to a cell).
struct SeabedScene {
  WorldMap map{spec()};
  std::vector<Capsule> hulls;
  std::shared_ptr<fcl::OcTreed> fcl_tree;
  static WorldSpec spec() {
    WorldSpec w;
    w.bounds = {Vec3(-36, -36, -36), Vec3(36, 36, 36)};
    Seabed bed;
    bed.depth = 27;
    bed.ridges = {{{-10, -30}, {-14, 30}, 13, 9}, {{8, -34}, {20, 20}, 10, 7}};
    auvnav::sim::Rng rng(3);
    for (int i = 0; i < 6; ++i)
      bed.mounds.push_back(
          {{rng.uniform(-30, 30), rng.uniform(-30, 30)}, rng.uniform(1, 3), rng.uniform(1.5, 3)});
    w.seabed = bed;
    return w;
  }
  SeabedScene() {
    auvnav::sim::Rng rng(7);
    for (int i = 0; i < 64; ++i) {  // 1-8 m above the bottom
      const double x = rng.uniform(-30, 30), y = rng.uniform(-30, 30);
      const Vec3 p(x, y, map.seabed()->depth_at(x, y) - rng.uniform(1, 8));
      hulls.push_back(hull_capsule(p, rng.uniform(-0.5, 0.5), rng.uniform(-3, 3), 1.6, 0.19));
    }
    fcl_tree =
        std::make_shared<fcl::OcTreed>(std::make_shared<const octomap::OcTree>(map.octree()));
  }
};
SeabedScene& seabed_scene() {
  static SeabedScene s;
  return s;
}

void BM_SeabedClearance(benchmark::State& state) {
  SeabedScene& s = seabed_scene();
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(s.map.clearance(s.hulls[i++ % s.hulls.size()]));
}
BENCHMARK(BM_SeabedClearance)->Unit(benchmark::kMicrosecond);

void BM_SeabedPointDistance(benchmark::State& state) {
  SeabedScene& s = seabed_scene();
  std::size_t i = 0;
  for (auto _ : state) {
    const Capsule& c = s.hulls[i++ % s.hulls.size()];
    benchmark::DoNotOptimize(s.map.static_clearance(0.5 * (c.a + c.b)));
  }
}
BENCHMARK(BM_SeabedPointDistance)->Unit(benchmark::kMicrosecond);

void BM_Reference_FclDistanceCapsuleSeabedCells(benchmark::State& state) {
  SeabedScene& s = seabed_scene();
  std::size_t i = 0;
  for (auto _ : state) {
    const Capsule& c = s.hulls[i++ % s.hulls.size()];
    fcl::Capsuled cap(c.radius, (c.b - c.a).norm());
    fcl::DistanceRequestd request;
    fcl::DistanceResultd result;
    fcl::distance(&cap, capsule_pose(c), s.fcl_tree.get(), fcl::Transform3d::Identity(), request,
                  result);
    benchmark::DoNotOptimize(result.min_distance);
  }
}
BENCHMARK(BM_Reference_FclDistanceCapsuleSeabedCells)->Unit(benchmark::kMicrosecond);

void BM_BuildSeabedWorld(benchmark::State& state) {
  for (auto _ : state)
    benchmark::DoNotOptimize(WorldMap(SeabedScene::spec()));
}
BENCHMARK(BM_BuildSeabedWorld)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
