// A network's parameters in one contiguous buffer, and Adam and the target networks' Polyak
// update as single passes over it. The SAC update is small (about 0.2 GFLOP): LibTorch's Adam,
// a dozen tensor operations per parameter tensor, cost about as much as the arithmetic
// (docs/learning.md, "Speed").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <torch/torch.h>

namespace auvnav::learning {

// Rebinds each parameter's data, and its gradient, to a slice of two flat float32 buffers. The
// tensors stay the module's own parameters (autograd, torch::save, the critics' pass see no
// difference); what is written into their gradients lands in grads().
class FlatParameters {
 public:
  FlatParameters() = default;
  explicit FlatParameters(std::vector<torch::Tensor> params);

  // Again after something replaced the parameters' storage (torch::load does): copies their
  // current values into the buffer and rebinds them.
  void rebind();
  void zero_grad() { grads_.zero_(); }

  torch::Tensor& values() { return values_; }
  const torch::Tensor& values() const { return values_; }
  const torch::Tensor& grads() const { return grads_; }
  long size() const { return values_.defined() ? values_.numel() : 0; }

 private:
  std::vector<torch::Tensor> params_;
  torch::Tensor values_, grads_;
};

// A batch shard's private gradients (nn/batch_shards.hpp): a buffer of `owner`'s layout that the
// hand-written backward passes add into instead of the parameters' own grads, summed into
// those afterwards.
class GradientSink {
 public:
  explicit GradientSink(const FlatParameters& owner);
  // Where the gradient of `param`, one of the owner's parameters, goes.
  torch::Tensor slot(const torch::Tensor& param) const;
  void zero() { grads_.zero_(); }
  // The owner's grads += this buffer, at elements [first, first + count).
  void add_to_owner(long first, long count) const;

 private:
  const FlatParameters* owner_;
  torch::Tensor grads_;
};

// param.grad += grad, or into the sink's slot of param when there is a sink.
void add_to_grad(const torch::Tensor& param, const torch::Tensor& grad, const GradientSink* sink);

// Adam (Kingma & Ba 2015, torch.optim.Adam's form: no weight decay, bias-corrected steps, eps
// added to the corrected root of the second moment) over one FlatParameters.
class FlatAdam {
 public:
  FlatAdam(FlatParameters& params, double lr, double beta1 = 0.9, double beta2 = 0.999,
           double eps = 1e-8);
  void step();
  // The same step in parts, which may run on different threads: begin_step() once, then
  // step_elements over ranges that cover every element once (elementwise: any split gives the
  // bits of step()).
  void begin_step() { ++steps_; }
  void step_elements(long first, long count);
  std::int64_t steps() const { return steps_; }
  // A learning-rate schedule's step: the next steps use `lr`.
  void set_learning_rate(double lr) { lr_ = lr; }

  // The moments and the step count, atomically into one file / back (sizes checked).
  void save(const std::string& path) const;
  void load(const std::string& path);

 private:
  FlatParameters* params_;
  double lr_, beta1_, beta2_, eps_;
  std::int64_t steps_ = 0;
  torch::Tensor first_, second_;
};

// Parameters in one buffer with their Adam, boxed so that Adam's pointer to them stays valid.
struct FlatOptimizer {
  FlatParameters params;
  FlatAdam adam;
  FlatOptimizer(std::vector<torch::Tensor> p, double lr) : params(std::move(p)), adam(params, lr) {}
};

// target <- (1 - tau) target + tau online, over two buffers of the same layout (elements
// [first, first + count) only when count >= 0).
void polyak_update(FlatParameters& target, const FlatParameters& online, double tau, long first = 0,
                   long count = -1);

}  // namespace auvnav::learning
