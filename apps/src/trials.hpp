// Manoeuvring trials of the simulated vehicle (turning circle, zig-zag, dive): the standard way
// naval architects characterize a hull, and the first thing to look at after a model change.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/sim/ocean.hpp>
#include <auvnav/sim/remus100.hpp>

namespace auvnav::apps {

enum class TrialKind { turn, zigzag, dive };

struct TrialOptions {
  TrialKind kind = TrialKind::turn;
  double thrust = 3.86;             // N (Prestero's nominal, about 1.5 m/s)
  double fin_angle_deg = 30.0;      // rudder for turn/zigzag, stern plane for dive
  double zigzag_switch_deg = 20.0;  // heading change that flips the rudder (IMO 20/20 style)
  double run_in = 20.0;             // s of straight running before the manoeuvre
  double duration = 120.0;          // s of manoeuvre after the run-in
  double start_depth = 20.0;        // m
  bool hold_depth = true;           // a PD loop on the stern plane keeps depth (turn, zigzag)
  bool neutrally_buoyant = false;
  sim::OceanParameters ocean;
  std::uint64_t seed = 1;
};

struct TrialSample {
  sim::VehicleState state;
  sim::Vec3 current;
};

struct TrialResult {
  std::vector<TrialSample> samples;
  sim::StepStatus status = sim::StepStatus::ok;
  nlohmann::json summary;  // the trial's figures, with units in the key names
};

TrialResult run_trial(const TrialOptions& options);

}  // namespace auvnav::apps
