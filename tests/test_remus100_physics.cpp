// Physics of the REMUS 100 model against numbers computed apart from the simulator: closed-form
// solutions and the steady states of tests/physics/steady_turn.py (numpy, no shared code).
#include <algorithm>
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include <auvnav/sim/remus100.hpp>
#include <auvnav/sim/simulator.hpp>

namespace auvnav::sim {
namespace {

// Flies a constant command from `start` for `seconds`; returns the final state.
VehicleState fly(const Remus100& model, VehicleState s, const ActuatorCommand& cmd, double seconds,
                 const StepInputs& inputs = {}) {
  const int steps = static_cast<int>(std::lround(seconds / model.control_step()));
  for (int i = 0; i < steps; ++i) {
    StepResult r = model.step(s, cmd, inputs);
    EXPECT_EQ(r.status, StepStatus::ok) << "at t = " << s.time;
    s = r.state;
  }
  return s;
}

// W = B and z_g = 0: the vertical plane has no forcing at all, so horizontal manoeuvres stay
// exactly horizontal and can be compared with planar solutions.
Remus100Parameters planar() {
  Remus100Parameters p = Remus100Parameters{}.neutrally_buoyant();
  p.z_g = 0.0;
  return p;
}

VehicleState start_with(double thrust, double rudder = 0.0) {
  VehicleState s;
  s.position = Vec3(0, 0, 50);
  s.actuators = {thrust, 0.0, rudder};  // held from the start, so the rate limits do not matter
  return s;
}

TEST(Remus100Physics, SteadySurgeMatchesThrustBalance) {
  const Remus100 model(planar());
  for (double thrust : {3.0, 3.86, 6.0}) {
    const VehicleState s = fly(model, start_with(thrust), {thrust, 0, 0}, 150.0);
    // X_uu u|u| + T = 0 by hand: 1.360828, 1.543605, 1.924501 m/s.
    EXPECT_NEAR(s.u(), std::sqrt(thrust / 1.62), 1e-6) << "thrust " << thrust;
    EXPECT_EQ(s.v(), 0.0);
    EXPECT_EQ(s.w(), 0.0);
    EXPECT_EQ(s.pitch, 0.0);
  }
}

TEST(Remus100Physics, StraightFlightDepartsAtTheLinearizedRate) {
  // The paper's coefficients make straight flight unstable in sway-yaw: the linearization at
  // u0 = 1.543605 m/s has an eigenvalue of +1.02420 1/s (tests/physics/steady_turn.py). A tiny
  // sideslip must grow at that rate while it is still small enough to be linear.
  const Remus100 model(Remus100Parameters{}.neutrally_buoyant());
  VehicleState s = start_with(3.86);
  s.velocity[0] = std::sqrt(3.86 / 1.62);
  s.velocity[1] = 1e-12;
  s = fly(model, s, {3.86, 0, 0}, 5.0);
  const double v5 = std::abs(s.v());
  s = fly(model, s, {3.86, 0, 0}, 5.0);
  EXPECT_NEAR(std::log(std::abs(s.v()) / v5) / 5.0, 1.02420, 0.005);
}

TEST(Remus100Physics, NeutralRudderSettlesIntoTheSpiralOfTheSteadyEquations) {
  // With the rudder at zero the surge-sway-yaw equations have a second solution besides straight
  // flight: u = 1.474282, r = +-0.112081 rad/s, a 26.32 m circle (tests/physics/steady_turn.py).
  const Remus100 model(planar());
  VehicleState s = start_with(3.86);
  s.velocity[0] = 1.5;
  s.velocity[1] = -1e-6;
  s = fly(model, s, {3.86, 0, 0}, 300.0);
  EXPECT_NEAR(s.u(), 1.474282, 1e-5);
  EXPECT_NEAR(std::abs(s.r()), 0.112081, 1e-5);
}

struct TurnCase {
  double thrust, rudder_deg, u, v, r, diameter;
};

// From tests/physics/steady_turn.py.
constexpr TurnCase kTurns[] = {
    {3.86, -30.0, 1.153981, -0.092317, 0.258385, 8.9608},
    {3.86, -15.0, 1.273184, -0.079160, 0.218604, 11.6708},
    {6.0, -30.0, 1.438734, -0.115097, 0.322143, 8.9608},
};

TEST(Remus100Physics, SteadyTurnMatchesIndependentSolution) {
  const Remus100 model(planar());
  for (const TurnCase& c : kTurns) {
    const double rudder = deg_to_rad(c.rudder_deg);
    VehicleState s = fly(model, start_with(c.thrust, rudder), {c.thrust, 0, rudder}, 200.0);
    EXPECT_NEAR(s.u(), c.u, 2e-6) << "rudder " << c.rudder_deg;
    EXPECT_NEAR(s.v(), c.v, 2e-6);
    EXPECT_NEAR(s.r(), c.r, 2e-6);
    EXPECT_EQ(s.pitch, 0.0);
    // Diameter measured on the track: the extent of one more full circle.
    double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
    const double period = 2.0 * kPi / c.r;
    for (double t = 0; t < period; t += model.control_step()) {
      s = model.step(s, {c.thrust, 0, rudder}).state;
      xmin = std::min(xmin, s.position.x()), xmax = std::max(xmax, s.position.x());
      ymin = std::min(ymin, s.position.y()), ymax = std::max(ymax, s.position.y());
    }
    // The track is sampled at 0.1 s, so the extremes miss the true circle by at most
    // R (1 - cos(r dt / 2)) ~ 1e-4 m.
    EXPECT_NEAR(xmax - xmin, c.diameter, 2e-3);
    EXPECT_NEAR(ymax - ymin, c.diameter, 2e-3);
  }
}

TEST(Remus100Physics, NegativeRudderTurnsToStarboard) {
  const Remus100 model(Remus100Parameters{}.neutrally_buoyant());
  const VehicleState s = fly(model, start_with(3.86), {3.86, 0, deg_to_rad(-10)}, 5.0);
  EXPECT_GT(s.r(), 0.0);
  EXPECT_GT(s.yaw, 0.0);
}

TEST(Remus100Physics, PositiveSternPlanePitchesNoseDownAndDives) {
  const Remus100 model(Remus100Parameters{}.neutrally_buoyant());
  const VehicleState s = fly(model, start_with(3.86), {3.86, deg_to_rad(10), 0}, 5.0);
  EXPECT_LT(s.pitch, 0.0);
  EXPECT_GT(s.position.z(), 50.0);
}

TEST(Remus100Physics, PositivelyBuoyantVehicleRisesAtItsTerminalSpeed) {
  // At rest with no thrust: (W - B) + Z_ww w|w| = 0 gives w = -sqrt(7 / 1310) = -0.073099 m/s.
  ActuatorLimits no_thrust;
  no_thrust.thrust_min = 0.0;
  const Remus100 model(Remus100Parameters{}, no_thrust);
  VehicleState s = fly(model, start_with(0.0), {0, 0, 0}, 120.0);
  const double z0 = s.position.z();
  s = fly(model, s, {0, 0, 0}, 10.0);
  EXPECT_NEAR((s.position.z() - z0) / 10.0, -0.073099, 0.002);
  EXPECT_NEAR(s.w(), -0.073099, 0.002);
}

TEST(Remus100Physics, ZeroThrustDecaysLikeQuadraticDrag) {
  // (m - X_udot) u_dot = X_uu u^2 integrates to u(t) = u0 / (1 + k u0 t), k = 1.62 / 31.41.
  ActuatorLimits no_thrust;
  no_thrust.thrust_min = 0.0;
  const Remus100 model(planar(), no_thrust);
  VehicleState s = start_with(0.0);
  s.velocity[0] = 1.5;
  const double k = 1.62 / (30.48 + 0.93);
  double t = 0;
  for (double until : {10.0, 30.0, 300.0}) {
    s = fly(model, s, {0, 0, 0}, until - t);
    t = until;
    EXPECT_NEAR(s.u(), 1.5 / (1.0 + k * 1.5 * t), 1e-7) << "t = " << t;
  }
  EXPECT_LT(s.u(), 0.07);
}

TEST(Remus100Physics, GroundVelocityIsWaterVelocityPlusCurrent) {
  const Remus100 model;
  const Vec3 current(0.3, -0.2, 0.05);
  const ActuatorCommand cmd{4.0, deg_to_rad(3), deg_to_rad(-12)};
  const VehicleState still = fly(model, start_with(4.0), cmd, 60.0);
  const VehicleState drift = fly(model, start_with(4.0), cmd, 60.0, {current, Force5::Zero()});
  EXPECT_TRUE(still.velocity == drift.velocity);  // the water-relative motion is unchanged
  EXPECT_LT((drift.position - still.position - current * 60.0).norm(), 1e-9);
  const Vec3 ground = ground_velocity(drift, current);
  const Vec3 water = body_to_earth(drift.pitch, drift.yaw) * drift.velocity.head<3>();
  EXPECT_LT((ground - water - current).norm(), 1e-15);
}

TEST(Remus100Physics, DefaultIntegrationAgreesWithFineIntegration) {
  IntegratorSettings fine;
  fine.substeps = 100;
  const Remus100 coarse_model, fine_model(Remus100Parameters{}, ActuatorLimits{}, fine);
  const ActuatorCommand cmd{5.0, deg_to_rad(-8), deg_to_rad(-25)};
  const VehicleState a = fly(coarse_model, start_with(5.0), cmd, 60.0);
  const VehicleState b = fly(fine_model, start_with(5.0), cmd, 60.0);
  EXPECT_LT((a.position - b.position).norm(), 1e-3);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-5);
}

TEST(Remus100Limits, RatesAndRangesApplyToEveryRequest) {
  const Remus100 model;
  const ActuatorCommand held{3.0, 0.0, deg_to_rad(29.5)};
  const ActuatorCommand out = model.apply_limits(held, {10.0, deg_to_rad(-30), deg_to_rad(40)});
  EXPECT_DOUBLE_EQ(out.thrust, 4.0);                    // +1 N per step
  EXPECT_DOUBLE_EQ(out.stern_plane, deg_to_rad(-1.0));  // -1 deg per step
  EXPECT_DOUBLE_EQ(out.rudder, deg_to_rad(30.0));       // saturated at 30 deg
  const ActuatorCommand low = model.apply_limits({3.2, 0, 0}, {0.0, 0, 0});
  EXPECT_DOUBLE_EQ(low.thrust, 3.0);  // never below the minimum thrust
}

TEST(Remus100Limits, NonFiniteRequestsHoldTheActuator) {
  const Remus100 model;
  const ActuatorCommand held{4.0, 0.1, -0.1};
  const ActuatorCommand out = model.apply_limits(held, {NAN, INFINITY, -INFINITY});
  EXPECT_DOUBLE_EQ(out.thrust, 4.0);
  EXPECT_DOUBLE_EQ(out.stern_plane, 0.1);
  EXPECT_DOUBLE_EQ(out.rudder, -0.1);
}

TEST(Remus100Divergence, NonFiniteInputEndsWithStatusInsteadOfAborting) {
  const Remus100 model;
  Force5 bad = Force5::Zero();
  bad[1] = NAN;
  const StepResult r = model.step(start_with(3.0), {3, 0, 0}, {Vec3::Zero(), bad});
  EXPECT_EQ(r.status, StepStatus::non_finite);
}

TEST(Remus100Divergence, RunawayStateIsReportedAndTheSimulatorStops) {
  auto model = std::make_shared<const Remus100>();
  OceanParameters storm;
  storm.disturbance_sigma << 0, 0, 0, 0, 5000;  // absurd yaw moments spin the hull up
  VehicleState start = start_with(3.0);
  Simulator sim(model, Ocean(storm), start, 7);
  StepStatus status = StepStatus::ok;
  int steps = 0;
  while (status == StepStatus::ok && steps < 1000)
    status = sim.step({3, 0, 0}), ++steps;
  EXPECT_EQ(status, StepStatus::runaway);
  EXPECT_TRUE(sim.state().velocity.allFinite());
  const VehicleState last = sim.state();
  EXPECT_EQ(sim.step({3, 0, 0}), StepStatus::runaway);  // stays ended, state kept
  EXPECT_EQ(sim.state().time, last.time);
}

TEST(Remus100Construction, BadSettingsAreRefusedWithTheirName) {
  Remus100Parameters p;
  p.mass = -1.0;
  try {
    Remus100 model(p);
    FAIL() << "negative mass accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass = -1"), std::string::npos) << e.what();
  }
  Remus100Parameters nan_coefficient;
  nan_coefficient.n_uv = NAN;
  try {
    Remus100 model(nan_coefficient);
    FAIL() << "NaN coefficient accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("Remus100Parameters.n_uv"), std::string::npos) << e.what();
  }
  IntegratorSettings zero;
  zero.substeps = 0;
  EXPECT_THROW(Remus100(Remus100Parameters{}, ActuatorLimits{}, zero), std::invalid_argument);
  Remus100Parameters wrong_sign;
  wrong_sign.y_v_dot = +100.0;  // added mass with the wrong sign makes the mass matrix indefinite
  EXPECT_THROW(Remus100{wrong_sign}, std::invalid_argument);
  ActuatorLimits limits;
  limits.thrust_max = 1.0;  // below thrust_min
  EXPECT_THROW(Remus100(Remus100Parameters{}, limits), std::invalid_argument);
}

}  // namespace
}  // namespace auvnav::sim
