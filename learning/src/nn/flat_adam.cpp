#include "nn/flat_adam.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include <auvnav/learning/nn/networks.hpp>
#include <auvnav/sim/files.hpp>

#include "torch_files.hpp"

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

GradientSink::GradientSink(const FlatParameters& owner)
    : owner_(&owner), grads_(torch::zeros({owner.size()})) {}

torch::Tensor GradientSink::slot(const torch::Tensor& param) const {
  const float* base = owner_->grads().data_ptr<float>();
  const long offset = param.grad().data_ptr<float>() - base;
  if (offset < 0 || offset + param.numel() > owner_->size())
    throw std::logic_error("GradientSink: a parameter of another network");
  return grads_.narrow(0, offset, param.numel()).view(param.sizes());
}

void GradientSink::add_to_owner(long first, long count) const {
  owner_->grads().narrow(0, first, count).add_(grads_.narrow(0, first, count));
}

void add_to_grad(const torch::Tensor& param, const torch::Tensor& grad, const GradientSink* sink) {
  if (sink)
    sink->slot(param).add_(grad);
  else
    add_to_grad(param, grad);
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
  begin_step();
  step_elements(0, params_->size());
}

void FlatAdam::step_elements(long first, long count) {
  const double t = static_cast<double>(steps_);
  const float step_size = static_cast<float>(lr_ / (1.0 - std::pow(beta1_, t)));
  const float root_correction = static_cast<float>(std::sqrt(1.0 - std::pow(beta2_, t)));
  const float b1 = static_cast<float>(beta1_), b2 = static_cast<float>(beta2_);
  const float eps = static_cast<float>(eps_);
  float* w = params_->values().data_ptr<float>();
  const float* g = params_->grads().data_ptr<float>();
  float* m = first_.data_ptr<float>();
  float* v = second_.data_ptr<float>();
  for (long i = first; i < first + count; ++i) {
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
  detail::load_torch_file(state, path, "an optimizer state");
  if (state.size() != 3 || state[0].numel() != first_.numel() ||
      state[1].numel() != second_.numel())
    throw std::runtime_error(path + ": not an optimizer state of this network (expected " +
                             std::to_string(first_.numel()) + " moments)");
  first_.copy_(state[0]);
  second_.copy_(state[1]);
  steps_ = state[2].item<std::int64_t>();
}

void polyak_update(FlatParameters& target, const FlatParameters& online, double tau, long first,
                   long count) {
  if (target.size() != online.size())
    throw std::invalid_argument("polyak_update: networks of different sizes");
  torch::NoGradGuard guard;
  if (count < 0) {
    target.values().lerp_(online.values(), tau);
    return;
  }
  target.values().narrow(0, first, count).lerp_(online.values().narrow(0, first, count), tau);
}

}  // namespace auvnav::learning
