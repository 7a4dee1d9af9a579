// A program outside the auvnav tree, built against the installed package.
#include <cstdio>

#include <auvnav/sim/remus100.hpp>

int main() {
  const auvnav::sim::Remus100 model;
  auvnav::sim::StepResult r;
  for (int i = 0; i < 600 && r.status == auvnav::sim::StepStatus::ok; ++i) {
    r = model.step(r.state, {3.86, 0.0, auvnav::sim::deg_to_rad(-20)});
  }
  std::printf("after %.0f s at 3.86 N and 20 deg rudder: yaw rate %.2f deg/s, status %s\n",
              r.state.time, auvnav::sim::rad_to_deg(r.state.r()), auvnav::sim::to_string(r.status));
  return r.status == auvnav::sim::StepStatus::ok && r.state.r() > 0.1 ? 0 : 1;
}
