#include "nn/actor_pass.hpp"

#include <cmath>
#include <stdexcept>

#include "nn/flat_adam.hpp"

namespace auvnav::learning {
namespace {

constexpr double kMinLogStd = ActorImpl::kMinLogStd, kMaxLogStd = ActorImpl::kMaxLogStd;

// The body's linear layers, then the head.
std::vector<torch::nn::LinearImpl*> linear_layers(ActorImpl& actor) {
  std::vector<torch::nn::LinearImpl*> layers;
  for (const auto& module : actor.body->children())
    if (auto* linear = dynamic_cast<torch::nn::LinearImpl*>(module.get())) layers.push_back(linear);
  layers.push_back(actor.head.get());
  return layers;
}

// From the gradients with respect to the head's mean and (clamped) log std to the parameters.
void head_and_body_backward(ActorImpl& actor, const ActorTape& tape, const torch::Tensor& g_mean,
                            torch::Tensor g_log_std, const GradientSink* sink = nullptr) {
  g_log_std.mul_((tape.log_std_raw >= kMinLogStd).logical_and_(tape.log_std_raw <= kMaxLogStd));
  torch::Tensor g = torch::cat({g_mean, g_log_std}, 1);
  const auto layers = linear_layers(actor);
  for (std::size_t l = layers.size(); l-- > 0;) {
    const torch::Tensor& input = l == 0 ? tape.input : tape.hidden[l - 1];
    add_to_grad(layers[l]->weight, g.t().mm(input), sink);
    add_to_grad(layers[l]->bias, g.sum(0), sink);
    // Through the layer, then the ReLU that made its input (zero where it cut).
    if (l > 0) g = torch::threshold_backward(g.mm(layers[l]->weight), input, 0);
  }
}

}  // namespace

ActorSample actor_forward(ActorImpl& actor, const torch::Tensor& obs, const torch::Tensor& noise,
                          const torch::Tensor& data_actions, ActorTape* tape) {
  torch::NoGradGuard guard;
  const bool one_draw = noise.size(0) == obs.size(0);
  if (noise.size(0) % obs.size(0) != 0 || (!one_draw && (tape || data_actions.defined())))
    throw std::invalid_argument(
        "actor_forward: noise rows must be a multiple of the states' (several draws only "
        "without a tape or logged actions)");
  const auto layers = linear_layers(actor);
  if (tape) {
    tape->input = obs;
    tape->hidden.clear();
  }
  torch::Tensor x = obs;
  for (std::size_t l = 0; l + 1 < layers.size(); ++l) {
    x = torch::addmm(layers[l]->bias, x, layers[l]->weight.t()).relu_();
    if (tape) tape->hidden.push_back(x);
  }
  const torch::Tensor out = torch::addmm(layers.back()->bias, x, layers.back()->weight.t());
  const long a_dim = actor.act_dim;
  torch::Tensor mean = out.narrow(1, 0, a_dim), raw = out.narrow(1, a_dim, a_dim);
  if (const long draws = noise.size(0) / obs.size(0); draws > 1) {
    // Several draws per state (CQL's proposals): the network once, the Gaussian repeated.
    mean = mean.repeat_interleave(draws, 0);
    raw = raw.repeat_interleave(draws, 0);
  }
  const torch::Tensor log_std = raw.clamp(kMinLogStd, kMaxLogStd);
  const torch::Tensor std = log_std.exp();
  const torch::Tensor pre = mean + std * noise;
  const double log_2pi = std::log(2.0 * M_PI);
  ActorSample s;
  s.action = pre.tanh();
  // As ActorImpl::sample: the Gaussian's density, then the tanh's change of variables.
  s.log_prob = (-0.5 * noise.pow(2) - log_std - 0.5 * log_2pi).sum(1, true) -
               (2.0 * (std::log(2.0) - pre - torch::softplus(-2.0 * pre))).sum(1, true);
  if (data_actions.defined()) {
    // As ActorImpl::log_prob.
    const torch::Tensor a = data_actions.clamp(-1.0 + 1e-4, 1.0 - 1e-4);
    const torch::Tensor z = (torch::atanh(a) - mean) / std;
    s.data_log_prob =
        (-0.5 * z.pow(2) - log_std - 0.5 * log_2pi - torch::log1p(-a.pow(2))).sum(1, true);
    if (tape) tape->data_z = z;
  }
  if (tape) {
    tape->log_std_raw = raw;
    tape->std = std;
    tape->noise = noise;
    tape->action = s.action;
  }
  return s;
}

void actor_backward(ActorImpl& actor, const ActorTape& tape, const torch::Tensor& grad_action,
                    double grad_log_prob, double grad_data_log_prob, const torch::Tensor& data_rows,
                    const GradientSink* sink) {
  torch::NoGradGuard guard;
  const torch::Tensor& a = tape.action;
  // d log_prob / d pre = 2 tanh(pre) (the change of variables' derivative; the Gaussian term
  // depends on the noise only), d action / d pre = 1 - action^2.
  torch::Tensor g_pre = a * (2.0 * grad_log_prob);
  if (grad_action.defined()) g_pre.addcmul_(grad_action, 1.0 - a * a);
  // pre = mean + exp(log_std) noise; log_prob also holds -log_std directly.
  torch::Tensor g_mean = g_pre;
  torch::Tensor g_log_std = g_pre * tape.std * tape.noise - grad_log_prob;
  if (grad_data_log_prob != 0.0) {
    // data_log_prob = sum(-z^2 / 2 - log_std) + const, z = (atanh(a_data) - mean) / std.
    const torch::Tensor& z = tape.data_z;
    if (data_rows.defined()) {
      const torch::Tensor g = data_rows * grad_data_log_prob;  // [B, 1]
      g_mean = g_mean + (g * z) / tape.std;
      g_log_std.add_((z * z - 1.0) * g);
    } else {
      g_mean = g_mean + (grad_data_log_prob * z) / tape.std;
      g_log_std.add_(z * z - 1.0, grad_data_log_prob);
    }
  }
  head_and_body_backward(actor, tape, g_mean, g_log_std, sink);
}

void actor_backward_weighted(ActorImpl& actor, const ActorTape& tape,
                             const torch::Tensor& grad_data_log_prob) {
  torch::NoGradGuard guard;
  const torch::Tensor& z = tape.data_z;
  const torch::Tensor g_mean = grad_data_log_prob * z / tape.std;
  torch::Tensor g_log_std = grad_data_log_prob * (z * z - 1.0);
  head_and_body_backward(actor, tape, g_mean, g_log_std);
}

}  // namespace auvnav::learning
