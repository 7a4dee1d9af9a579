#include <cmath>
#include <sstream>
#include <stdexcept>

#include <auvnav/sim/ocean.hpp>

namespace auvnav::sim {
namespace {

void require_nonnegative(const Eigen::Ref<const Eigen::VectorXd>& v, const char* field) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i]) || v[i] < 0) {
      std::ostringstream msg;
      msg << field << "[" << i << "] = " << v[i] << ": expected a finite value >= 0";
      throw std::invalid_argument(msg.str());
    }
  }
}

Force5 draw_disturbance(const Force5& sigma, Rng& rng) {
  Force5 f;
  for (int i = 0; i < 5; ++i)
    f[i] = sigma[i] > 0 ? sigma[i] * rng.normal() : 0.0;
  return f;
}

}  // namespace

Ocean::Ocean(const OceanParameters& params) : params_(params) {
  if (!params_.current_mean.allFinite()) {
    throw std::invalid_argument("OceanParameters.current_mean: expected finite values (m/s)");
  }
  require_nonnegative(params_.current_sigma, "OceanParameters.current_sigma");
  require_nonnegative(params_.disturbance_sigma, "OceanParameters.disturbance_sigma");
  if (!std::isfinite(params_.current_time_constant) || params_.current_time_constant <= 0) {
    std::ostringstream msg;
    msg << "OceanParameters.current_time_constant = " << params_.current_time_constant
        << ": expected > 0 s";
    throw std::invalid_argument(msg.str());
  }
}

OceanState Ocean::initial_state(Rng& rng) const {
  OceanState s;
  s.current = params_.current_mean;
  for (int i = 0; i < 3; ++i) {
    if (params_.current_sigma[i] > 0) s.current[i] += params_.current_sigma[i] * rng.normal();
  }
  s.disturbance = draw_disturbance(params_.disturbance_sigma, rng);
  return s;
}

OceanState Ocean::next(const OceanState& state, double dt, Rng& rng) const {
  OceanState s;
  const double decay = std::exp(-dt / params_.current_time_constant);
  const double spread = std::sqrt(1.0 - decay * decay);
  for (int i = 0; i < 3; ++i) {
    const double mean = params_.current_mean[i];
    s.current[i] = mean + decay * (state.current[i] - mean);
    if (params_.current_sigma[i] > 0)
      s.current[i] += params_.current_sigma[i] * spread * rng.normal();
  }
  s.disturbance = draw_disturbance(params_.disturbance_sigma, rng);
  return s;
}

}  // namespace auvnav::sim
