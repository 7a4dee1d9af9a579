// Fly the REMUS 100 in a full-rudder turn at constant depth with the simulator API alone, and
// print the turning rate: the smallest program that uses auvnav.
#include <cstdio>
#include <memory>

#include <auvnav/sim/simulator.hpp>

int main() {
  using namespace auvnav::sim;
  auto model = std::make_shared<const Remus100>(Remus100Parameters{}.neutrally_buoyant());
  OceanParameters ocean;
  ocean.current_mean = Vec3(0.2, 0.0, 0.0);  // a 0.2 m/s current to the north
  VehicleState start;
  start.position = Vec3(0, 0, 10);
  start.actuators.thrust = 3.86;
  Simulator sim(model, Ocean(ocean), start, /*seed=*/1);
  const ActuatorCommand full_starboard{3.86, 0.0, deg_to_rad(-30)};
  for (int step = 0; step < 1200 && sim.status() == StepStatus::ok; ++step)
    sim.step(full_starboard);
  const VehicleState& s = sim.state();
  std::printf("after %.0f s: yaw rate %.2f deg/s, surge %.3f m/s, drifted to (%.1f, %.1f) m\n",
              s.time, rad_to_deg(s.r()), s.u(), s.position.x(), s.position.y());
  return sim.status() == StepStatus::ok ? 0 : 1;
}
