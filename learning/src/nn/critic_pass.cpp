#include "nn/critic_pass.hpp"

#include <cpuid.h>

#include "nn/flat_adam.hpp"

namespace auvnav::learning {
namespace {

// The weights as the pass multiplies them.
std::vector<torch::Tensor> cast(const std::vector<torch::Tensor>& ts, bool bf16) {
  if (!bf16) return ts;
  std::vector<torch::Tensor> out;
  for (const torch::Tensor& t : ts)
    out.push_back(t.to(torch::kBFloat16));
  return out;
}

}  // namespace

bool cpu_has_bf16_matmul() {
  unsigned eax = 0, ebx = 0, ecx = 0, edx = 0;
  if (!__get_cpuid_count(7, 0, &eax, &ebx, &ecx, &edx)) return false;
  const bool amx_bf16 = (edx >> 22) & 1u;
  if (!__get_cpuid_count(7, 1, &eax, &ebx, &ecx, &edx)) return amx_bf16;
  const bool avx512_bf16 = (eax >> 5) & 1u;
  return amx_bf16 || avx512_bf16;
}

torch::Tensor critic_forward(EnsembleMlpImpl& net, const torch::Tensor& states,
                             const torch::Tensor& actions, CriticTape* tape, bool bf16) {
  torch::NoGradGuard guard;
  const auto w = cast(net.weights(), bf16);
  const auto b = cast(net.biases(), bf16);
  const auto dtype = bf16 ? torch::kBFloat16 : torch::kFloat;
  const long e = net.members(), n = states.size(0), m = actions.size(1);
  const long s_dim = states.size(1), a_dim = actions.size(2), h = w[0].size(2);
  // First layer: [s, a] W = s W_s + a W_a; the state half once per state.
  // Materialized per member (a few kB): LibTorch's bmm takes a slow generic kernel for a
  // batch stride of 0, about ten times slower here.
  const torch::Tensor s = states.to(dtype).unsqueeze(0).expand({e, n, s_dim}).contiguous();
  const torch::Tensor a =
      actions.to(dtype).reshape({1, n * m, a_dim}).expand({e, n * m, a_dim}).contiguous();
  const torch::Tensor state_part = torch::baddbmm(b[0], s, w[0].narrow(1, 0, s_dim));  // [E,B,H]
  torch::Tensor x = torch::bmm(a, w[0].narrow(1, s_dim, a_dim));                       // [E,BM,H]
  x.view({e, n, m, h}).add_(state_part.unsqueeze(2));
  x.relu_();
  if (tape) {
    tape->states = s;
    tape->actions = a;
    tape->bf16 = bf16;
    tape->hidden.assign(1, x);
    tape->batch = n;
    tape->per_state = m;
  }
  for (std::size_t l = 1; l < w.size(); ++l) {
    x = torch::baddbmm(b[l], x, w[l]);
    if (l + 1 < w.size()) {
      x.relu_();
      if (tape) tape->hidden.push_back(x);
    }
  }
  return x.view({e, n, m}).to(torch::kFloat);
}

torch::Tensor critic_backward(EnsembleMlpImpl& net, const CriticTape& tape,
                              const torch::Tensor& grad_q, CriticGradients wanted,
                              const GradientSink* sink) {
  const bool params = wanted != CriticGradients::kActions;
  const bool action_grad = wanted != CriticGradients::kParameters;
  torch::NoGradGuard guard;
  const auto w = cast(net.weights(), tape.bf16);
  const auto& params_w = net.weights();
  const auto& params_b = net.biases();
  const long e = net.members(), n = tape.batch, m = tape.per_state;
  const long s_dim = tape.states.size(2), a_dim = tape.actions.size(2);
  // dL/d(output of the last layer), in the pass's precision; gradients accumulate in float32.
  torch::Tensor g = grad_q.reshape({e, n * m, 1}).to(tape.bf16 ? torch::kBFloat16 : torch::kFloat);
  for (std::size_t l = w.size() - 1; l >= 1; --l) {
    const torch::Tensor& input = tape.hidden[l - 1];
    if (params) {
      add_to_grad(params_w[l], torch::bmm(input.transpose(1, 2), g).to(torch::kFloat), sink);
      add_to_grad(params_b[l], g.sum(1, true, torch::kFloat), sink);
    }
    // Through the layer, then through the ReLU that made its input (zero where it was cut).
    g = torch::threshold_backward(torch::bmm(g, w[l].transpose(1, 2)), input, 0);
  }
  if (params) {
    const long h = g.size(2);
    const torch::Tensor per_state = g.view({e, n, m, h}).sum(2);  // the shared state half
    add_to_grad(params_w[0],
                torch::cat({torch::bmm(tape.states.transpose(1, 2), per_state),
                            torch::bmm(tape.actions.transpose(1, 2), g)},
                           1)
                    .to(torch::kFloat),
                sink);
    add_to_grad(params_b[0], per_state.sum(1, true, torch::kFloat), sink);
  }
  if (!action_grad) return {};
  return torch::bmm(g, w[0].narrow(1, s_dim, a_dim).transpose(1, 2))
      .view({e, n, m, a_dim})
      .to(torch::kFloat);
}

}  // namespace auvnav::learning
