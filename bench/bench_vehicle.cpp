// Speed of the vehicle step: one 0.1 s control step (limits + RK4 sub-steps), printed as control
// steps per second and simulated seconds per wall-clock second, beside the Python reference.
//
// Reference: Fossen's PythonVehicleSimulator remus100 (full 6-DOF, Euler at 0.02 s) runs about
// 10,400 of its steps/s on this machine kind with Debian's numpy, i.e. 208 simulated s/s. The
// Python code is not part of auvnav, so its figure is quoted, not rerun.
#include <chrono>
#include <memory>

#include <benchmark/benchmark.h>

#include <auvnav/sim/remus100.hpp>
#include <auvnav/sim/simulator.hpp>

namespace {

using namespace auvnav::sim;
constexpr double kPythonReferenceSimSecondsPerSecond = 10400.0 * 0.02;

// Rates from the wall time of the timed loop, so that the ratio to the reference is a plain number.
void report(benchmark::State& state, double control_step, double wall_seconds) {
  const double steps = static_cast<double>(state.iterations());
  const double sim_per_s = steps * control_step / wall_seconds;
  state.counters["control_steps_per_s"] = steps / wall_seconds;
  state.counters["sim_s_per_s"] = sim_per_s;
  state.counters["x_python_ref"] = sim_per_s / kPythonReferenceSimSecondsPerSecond;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The model alone: a turning, diving vehicle with the default integrator (RK4, 2 sub-steps).
void BM_VehicleStep(benchmark::State& state) {
  IntegratorSettings integ;
  integ.substeps = static_cast<int>(state.range(0));
  const Remus100 model(Remus100Parameters{}, ActuatorLimits{}, integ);
  VehicleState s;
  s.velocity[0] = 1.5;
  const ActuatorCommand cmd{4.0, deg_to_rad(5), deg_to_rad(-20)};
  const StepInputs inputs{Vec3(0.2, 0.1, 0.0), Force5::Zero()};
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    StepResult r = model.step(s, cmd, inputs);
    s = r.state;
    benchmark::DoNotOptimize(s);
  }
  report(state, model.control_step(), seconds_since(t0));
}
BENCHMARK(BM_VehicleStep)->Arg(2)->Arg(1)->Arg(5)->ArgName("substeps");

// Vehicle plus ocean (Gauss-Markov current and disturbances drawn every step).
void BM_SimulatorStepWithOcean(benchmark::State& state) {
  auto model = std::make_shared<const Remus100>();
  OceanParameters ocean;
  ocean.current_mean = Vec3(0.3, 0.0, 0.0);
  ocean.current_sigma = Vec3(0.05, 0.05, 0.01);
  ocean.disturbance_sigma << 1, 1, 1, 0.2, 0.2;
  VehicleState start;
  start.velocity[0] = 1.5;
  Simulator sim(model, Ocean(ocean), start, 1);
  const ActuatorCommand cmd{4.0, deg_to_rad(5), deg_to_rad(-20)};
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (sim.step(cmd) != StepStatus::ok) sim = Simulator(model, Ocean(ocean), start, 1);
    benchmark::DoNotOptimize(sim.state());
  }
  report(state, model->control_step(), seconds_since(t0));
}
BENCHMARK(BM_SimulatorStepWithOcean);

}  // namespace

BENCHMARK_MAIN();
