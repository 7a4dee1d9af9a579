#include <cmath>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

EnsembleMlpImpl::EnsembleMlpImpl(int members, int in, int hidden, int layers, int out)
    : members_(members) {
  std::vector<int> sizes{in};
  for (int i = 0; i < layers; ++i)
    sizes.push_back(hidden);
  sizes.push_back(out);
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    // torch.nn.Linear's default initialization: U(-1/sqrt(in), 1/sqrt(in)) for both.
    const double bound = 1.0 / std::sqrt(static_cast<double>(sizes[l]));
    weights_.push_back(register_parameter(
        "w" + std::to_string(l),
        torch::empty({members, sizes[l], sizes[l + 1]}).uniform_(-bound, bound)));
    biases_.push_back(register_parameter(
        "b" + std::to_string(l), torch::empty({members, 1, sizes[l + 1]}).uniform_(-bound, bound)));
  }
}

torch::Tensor EnsembleMlpImpl::forward(torch::Tensor x) {
  if (x.dim() == 2) x = x.unsqueeze(0).expand({members_, x.size(0), x.size(1)});
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    x = torch::baddbmm(biases_[l], x, weights_[l]);
    if (l + 1 < weights_.size()) x = torch::relu(x);
  }
  return x;
}

ActorImpl::ActorImpl(int obs, int act, int hidden, int layers) : act_dim(act) {
  body = torch::nn::Sequential();
  int in = obs;
  for (int i = 0; i < layers; ++i) {
    body->push_back(torch::nn::Linear(in, hidden));
    body->push_back(torch::nn::ReLU());
    in = hidden;
  }
  head = torch::nn::Linear(in, 2 * act);
  register_module("body", body);
  register_module("head", head);
}

std::pair<torch::Tensor, torch::Tensor> ActorImpl::forward(torch::Tensor obs) {
  const torch::Tensor out = head(body->forward(obs));
  const auto parts = out.split(act_dim, 1);
  return {parts[0], parts[1].clamp(kMinLogStd, kMaxLogStd)};
}

torch::Tensor ActorImpl::greedy(torch::Tensor obs) {
  return torch::tanh(forward(obs).first);
}

std::pair<torch::Tensor, torch::Tensor> ActorImpl::sample(torch::Tensor obs, torch::Tensor noise) {
  const auto [mean, log_std] = forward(obs);
  const torch::Tensor pre = mean + log_std.exp() * noise;
  const torch::Tensor action = torch::tanh(pre);
  // log N(pre; mean, std) - sum log(1 - tanh^2), the latter in the stable form
  // 2 (log 2 - pre - softplus(-2 pre)).
  const double log_2pi = std::log(2.0 * M_PI);
  torch::Tensor logp = (-0.5 * noise.pow(2) - log_std - 0.5 * log_2pi).sum(1, true);
  logp -= (2.0 * (std::log(2.0) - pre - torch::softplus(-2.0 * pre))).sum(1, true);
  return {action, logp};
}

torch::Tensor ActorImpl::log_prob(torch::Tensor obs, torch::Tensor action) {
  const auto [mean, log_std] = forward(obs);
  // Logged actions sit on the box's faces (a saturated rate limit is exactly +-1): pull them
  // just inside, where atanh is finite.
  const torch::Tensor a = action.clamp(-1.0 + 1e-4, 1.0 - 1e-4);
  const torch::Tensor pre = torch::atanh(a);
  const torch::Tensor z = (pre - mean) * torch::exp(-log_std);
  const double log_2pi = std::log(2.0 * M_PI);
  return (-0.5 * z.pow(2) - log_std - 0.5 * log_2pi - torch::log1p(-a.pow(2))).sum(1, true);
}

void add_to_grad(const torch::Tensor& param, const torch::Tensor& grad) {
  torch::Tensor& g = param.mutable_grad();
  if (g.defined())
    g.add_(grad);
  else
    g = grad.clone();
}

Critics::Critics(int obs, int act, int hidden, int layers, int members)
    : online(members, obs + act, hidden, layers, 1), target(members, obs + act, hidden, layers, 1) {
  torch::NoGradGuard guard;
  auto src = online->parameters(), dst = target->parameters();
  for (std::size_t i = 0; i < src.size(); ++i)
    dst[i].copy_(src[i]);
  freeze(*target);
}

void freeze(torch::nn::Module& module) {
  for (auto& p : module.parameters())
    p.set_requires_grad(false);
}

}  // namespace auvnav::learning
