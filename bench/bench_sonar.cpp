// The forward-looking sonar in a harbour: a quay wall, two breakwater arms with a 10 m entrance,
// a row of pier piles and two moored hulls in a 100 x 100 x 50 m workspace at 0.25 m cells. A
// 16 x 8 fan over 120 x 30 deg to 40 m from poses inside the basin, through the map's ray grid,
// beside the same beams cast with OctoMap's castRay; and the time to build the harbour's map.
// The last line gives each figure beside its goal.
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <unistd.h>
#include <vector>

#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <auvnav/maps/sonar.hpp>
#include <auvnav/maps/world_map.hpp>
#include <auvnav/sim/rng.hpp>

namespace {

using namespace auvnav::maps;

constexpr double kScanGoalUs = 20.0;
constexpr double kBuildGoalMs = 50.0;

// North is x, east y, down z; the water from z = 0 down to the foot of the walls at 30 m.
WorldSpec harbour() {
  WorldSpec spec;
  spec.bounds = {Vec3(-50, -50, -10), Vec3(50, 50, 40)};
  spec.resolution = 0.25;
  spec.shapes.push_back(Box{Vec3(45, 0, 15), Vec3(2, 50, 15), 0.0});           // quay wall
  spec.shapes.push_back(Box{Vec3(-20, -27.5, 15), Vec3(1.5, 22.5, 15), 0.0});  // breakwater, west
  spec.shapes.push_back(Box{Vec3(-20, 27.5, 15), Vec3(1.5, 22.5, 15), 0.0});   // and east arm
  for (int i = 0; i < 8; ++i)                                                  // pier piles
    spec.shapes.push_back(Cylinder{Vec3(30, -35 + 5.0 * i, 15), Vec3::UnitZ(), 0.4, 15});
  spec.shapes.push_back(Box{Vec3(40, 10, 2), Vec3(2.5, 12, 2), 0.02});  // hull at the quay
  spec.shapes.push_back(Box{Vec3(26, -20, 2), Vec3(2, 10, 2), -0.05});  // hull at the pier
  return spec;
}

struct Pose {
  Vec3 position;
  double roll, pitch, yaw;
};

std::vector<Pose> poses() {
  return {{Vec3(0, 0, 5), 0, 0, 0},          {Vec3(10, -15, 4), 0, 0.05, 0.6},
          {Vec3(30, 5, 6), 0, -0.1, -1.2},   {Vec3(-10, 0, 5), 0, 0, 3.1},
          {Vec3(15, 30, 8), 0.05, 0.1, 2.5}, {Vec3(5, -40, 3), 0, 0, 1.0},
          {Vec3(36, -5, 3), 0, 0, 0.3},      {Vec3(20, 0, 10), 0, -0.2, -0.4}};
}

struct Scene {
  WorldMap map{harbour()};
  Sonar sonar{SonarSpec{}};
  std::vector<Pose> at = poses();
  // The beams of each pose in the earth frame, for the castRay reference.
  std::vector<std::vector<Vec3>> beams;
  Scene() {
    for (const Pose& p : at) {
      beams.push_back(sonar.scan(map, p.position, p.roll, p.pitch, p.yaw, nullptr).directions);
    }
  }
};
Scene& scene() {
  static Scene s;
  return s;
}

void BM_SonarScan(benchmark::State& state) {
  Scene& s = scene();
  auvnav::sim::Rng noise(3);
  SonarScan scan;
  std::size_t i = 0;
  for (auto _ : state) {
    const Pose& p = s.at[i++ % s.at.size()];
    s.sonar.scan(s.map, p.position, p.roll, p.pitch, p.yaw, &noise, scan);
    benchmark::DoNotOptimize(scan.ranges.data());
  }
  state.counters["goal_us"] = kScanGoalUs;
  state.counters["beams"] = s.sonar.beam_count();
}
BENCHMARK(BM_SonarScan)->Unit(benchmark::kMicrosecond);

// The casting alone, without the rotation and the noise.
void BM_CastRays(benchmark::State& state) {
  Scene& s = scene();
  std::vector<double> ranges;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % s.at.size();
    s.map.cast_rays(s.at[k].position, s.beams[k], 40.0, ranges);
    benchmark::DoNotOptimize(ranges.data());
  }
}
BENCHMARK(BM_CastRays)->Unit(benchmark::kMicrosecond);

// The reference: the same beams through OcTree::castRay and getRayIntersection (the surface
// point), as WorldMap::cast_ray did before the grid.
void BM_Reference_OctomapCastRay(benchmark::State& state) {
  Scene& s = scene();
  const octomap::OcTree& tree = s.map.octree();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % s.at.size();
    const Vec3& o = s.at[k].position;
    const octomap::point3d origin(static_cast<float>(o.x()), static_cast<float>(o.y()),
                                  static_cast<float>(o.z()));
    double sum = 0;
    for (const Vec3& d : s.beams[k]) {
      const octomap::point3d dir(static_cast<float>(d.x()), static_cast<float>(d.y()),
                                 static_cast<float>(d.z()));
      octomap::point3d end, hit;
      if (tree.castRay(origin, dir, end, true, 40.0)) {
        sum += tree.getRayIntersection(origin, dir, end, hit) ? (hit - origin).norm()
                                                              : (end - origin).norm();
      }
    }
    benchmark::DoNotOptimize(sum);
  }
}
BENCHMARK(BM_Reference_OctomapCastRay)->Unit(benchmark::kMicrosecond);

void BM_BuildHarbour(benchmark::State& state) {
  const WorldSpec spec = harbour();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const WorldMap map(spec);
    bytes = map.ray_grid_bytes();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["goal_ms"] = kBuildGoalMs;
  state.counters["ray_grid_kB"] = static_cast<double>(bytes) / 1024.0;
}
BENCHMARK(BM_BuildHarbour)->Unit(benchmark::kMillisecond);

// The console's report, keeping each benchmark's real time per iteration (s) for the last line.
class Recorder : public benchmark::ConsoleReporter {
 public:
  // Coloured on a terminal only.
  Recorder() : ConsoleReporter(::isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}
  std::map<std::string, double> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        seconds[r.run_name.function_name] =
            r.real_accumulated_time / static_cast<double>(r.iterations);
      }
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Recorder recorder;
  benchmark::RunSpecifiedBenchmarks(&recorder);
  benchmark::Shutdown();
  auto figure = [&](const char* name, double scale) {
    const auto it = recorder.seconds.find(name);
    return it == recorder.seconds.end() ? std::nan("") : it->second * scale;
  };
  std::printf(
      "scan: %.1f us (goal <= %.0f us); cast only: %.1f us; octomap castRay: %.1f us; world "
      "build: %.1f ms (goal <= %.0f ms)\n",
      figure("BM_SonarScan", 1e6), kScanGoalUs, figure("BM_CastRays", 1e6),
      figure("BM_Reference_OctomapCastRay", 1e6), figure("BM_BuildHarbour", 1e3), kBuildGoalMs);
  return 0;
}
