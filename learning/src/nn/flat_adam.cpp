#include "nn/flat_adam.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <auvnav/sim/files.hpp>

namespace auvnav::learning {

FlatParameters::FlatParameters(std::vector<torch::Tensor> params) : params_(std::move(params)) {
  long total = 0;
  for (const torch::Tensor& p : params_) {
    if (p.scalar_type() != torch::kFloat || !p.is_contiguous())
      throw std::invalid_argument("FlatParameters: parameters must be contiguous float32");
    total += p.numel();
  }
  values_ = torch::empty({total});
  grads_ = torch::zeros({total});
  rebind();
}

void FlatParameters::rebind() {
  torch::NoGradGuard guard;
  long offset = 0;
  for (torch::Tensor& p : params_) {
    const long n = p.numel();
    torch::Tensor slot = values_.narrow(0, offset, n).view(p.sizes());
    if (p.data_ptr() != slot.data_ptr()) slot.copy_(p);
    p.set_data(slot);
    p.mutable_grad() = grads_.narrow(0, offset, n).view(p.sizes());
    offset += n;
  }
}

FlatAdam::FlatAdam(FlatParameters& params, double lr, double beta1, double beta2, double eps)
    : params_(&params),
      lr_(lr),
      beta1_(beta1),
      beta2_(beta2),
      eps_(eps),
      first_(torch::zeros({params.size()})),
      second_(torch::zeros({params.size()})) {}

void FlatAdam::step() {
  ++steps_;
  const double t = static_cast<double>(steps_);
  const float step_size = static_cast<float>(lr_ / (1.0 - std::pow(beta1_, t)));
  const float root_correction = static_cast<float>(std::sqrt(1.0 - std::pow(beta2_, t)));
  const float b1 = static_cast<float>(beta1_), b2 = static_cast<float>(beta2_);
  const float eps = static_cast<float>(eps_);
  float* w = params_->values().data_ptr<float>();
  const float* g = params_->grads().data_ptr<float>();
  float* m = first_.data_ptr<float>();
  float* v = second_.data_ptr<float>();
  const long n = params_->size();
  for (long i = 0; i < n; ++i) {
    m[i] = b1 * m[i] + (1.0f - b1) * g[i];
    v[i] = b2 * v[i] + (1.0f - b2) * g[i] * g[i];
    w[i] -= step_size * m[i] / (std::sqrt(v[i]) / root_correction + eps);
  }
}

void FlatAdam::save(const std::string& path) const {
  std::ostringstream out(std::ios::binary);
  torch::save(std::vector<torch::Tensor>{first_, second_, torch::full({1}, steps_, torch::kInt64)},
              out);
  sim::write_file_atomically(path, out.str());
}

void FlatAdam::load(const std::string& path) {
  std::vector<torch::Tensor> state;
  torch::load(state, path);
  if (state.size() != 3 || state[0].numel() != first_.numel() ||
      state[1].numel() != second_.numel())
    throw std::runtime_error(path + ": not an optimizer state of this network (expected " +
                             std::to_string(first_.numel()) + " moments)");
  first_.copy_(state[0]);
  second_.copy_(state[1]);
  steps_ = state[2].item<std::int64_t>();
}

void polyak_update(FlatParameters& target, const FlatParameters& online, double tau) {
  if (target.size() != online.size())
    throw std::invalid_argument("polyak_update: networks of different sizes");
  torch::NoGradGuard guard;
  target.values().lerp_(online.values(), tau);
}

}  // namespace auvnav::learning
