// The ocean's statistics, and one seed giving one trajectory, bit for bit.
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <auvnav/sim/ocean.hpp>
#include <auvnav/sim/simulator.hpp>

namespace auvnav::sim {
namespace {

OceanParameters rough_sea() {
  OceanParameters p;
  p.current_mean = Vec3(0.4, -0.3, 0.0);
  p.current_sigma = Vec3(0.1, 0.1, 0.02);
  p.current_time_constant = 20.0;
  p.disturbance_sigma << 2.0, 2.0, 2.0, 0.5, 0.5;
  return p;
}

std::vector<VehicleState> run(std::uint64_t seed, int steps) {
  auto model = std::make_shared<const Remus100>();
  VehicleState start;
  start.actuators.thrust = 4.0;
  Simulator sim(model, Ocean(rough_sea()), start, seed);
  std::vector<VehicleState> out;
  for (int i = 0; i < steps; ++i) {
    sim.step({4.5, deg_to_rad(std::sin(0.01 * i) * 10), deg_to_rad(-15)});
    out.push_back(sim.state());
  }
  return out;
}

bool bit_identical(const VehicleState& a, const VehicleState& b) {
  return a.position == b.position && a.velocity == b.velocity && a.pitch == b.pitch &&
         a.yaw == b.yaw && a.time == b.time;
}

TEST(Determinism, SameSeedSameTrajectoryBitForBit) {
  const auto a = run(42, 2000), b = run(42, 2000);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    ASSERT_TRUE(bit_identical(a[i], b[i])) << "step " << i;
  const auto c = run(43, 2000);
  EXPECT_FALSE(bit_identical(a.back(), c.back()));
}

TEST(Determinism, ParallelRunsEqualSerialRuns) {
  const auto serial_a = run(1, 500), serial_b = run(2, 500);
  std::vector<VehicleState> par_a, par_b;
  std::thread ta([&] { par_a = run(1, 500); });
  std::thread tb([&] { par_b = run(2, 500); });
  ta.join();
  tb.join();
  EXPECT_TRUE(bit_identical(serial_a.back(), par_a.back()));
  EXPECT_TRUE(bit_identical(serial_b.back(), par_b.back()));
}

TEST(Rng, StreamsAreReproducibleAndDistinct) {
  Rng a(mix_seed(5, 0)), b(mix_seed(5, 0)), c(mix_seed(5, 1));
  const double xa = a.uniform(), xb = b.uniform(), xc = c.uniform();
  EXPECT_EQ(xa, xb);
  EXPECT_NE(xa, xc);
  EXPECT_GE(xa, 0.0);
  EXPECT_LT(xa, 1.0);
}

TEST(Rng, NormalHasUnitMomentsOverManyDraws) {
  Rng rng(11);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x, sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);   // standard error 0.0022
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);  // standard error 0.0032
}

TEST(Ocean, GaussMarkovCurrentHasItsStationarySpreadAndCorrelation) {
  OceanParameters p;
  p.current_mean = Vec3(0.5, 0, 0);
  p.current_sigma = Vec3(0.2, 0, 0);
  p.current_time_constant = 10.0;
  const Ocean ocean(p);
  Rng rng(3);
  OceanState s = ocean.initial_state(rng);
  const double dt = 0.1;
  const int n = 400000;  // 40,000 s = 4,000 correlation times
  double sum = 0, sum2 = 0, lag = 0, prev = s.current.x() - 0.5;
  for (int i = 0; i < n; ++i) {
    s = ocean.next(s, dt, rng);
    const double x = s.current.x() - 0.5;
    sum += x, sum2 += x * x, lag += x * prev;
    prev = x;
    ASSERT_EQ(s.current.y(), 0.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.2, 0.01);
  // One-step autocorrelation of an exactly discretized first-order process: exp(-dt / tau).
  EXPECT_NEAR(lag / sum2, std::exp(-dt / 10.0), 0.002);
}

TEST(Ocean, DisturbancesHaveTheirConfiguredSpread) {
  OceanParameters p;
  p.disturbance_sigma << 0, 3.0, 0, 0, 0.5;
  const Ocean ocean(p);
  Rng rng(9);
  OceanState s = ocean.initial_state(rng);
  double y2 = 0, n2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    s = ocean.next(s, 0.1, rng);
    y2 += s.disturbance[1] * s.disturbance[1];
    n2 += s.disturbance[4] * s.disturbance[4];
    ASSERT_EQ(s.disturbance[0], 0.0);
  }
  EXPECT_NEAR(std::sqrt(y2 / n), 3.0, 0.03);
  EXPECT_NEAR(std::sqrt(n2 / n), 0.5, 0.005);
}

TEST(Ocean, BadParametersAreRefusedWithTheirName) {
  OceanParameters p;
  p.disturbance_sigma[3] = -1.0;
  try {
    Ocean ocean(p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("disturbance_sigma[3] = -1"), std::string::npos)
        << e.what();
  }
  OceanParameters q;
  q.current_time_constant = 0.0;
  EXPECT_THROW(Ocean{q}, std::invalid_argument);
  OceanParameters r;
  r.current_mean.x() = NAN;
  EXPECT_THROW(Ocean{r}, std::invalid_argument);
}

}  // namespace
}  // namespace auvnav::sim
