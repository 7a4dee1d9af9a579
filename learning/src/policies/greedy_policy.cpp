#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <auvnav/learning/policies/greedy_policy.hpp>

namespace auvnav::learning {
namespace {

void copy_linear(const torch::nn::Linear& linear, long rows, std::vector<Eigen::MatrixXf>& w,
                 std::vector<Eigen::VectorXf>& b) {
  const torch::Tensor weight = linear->weight.detach().narrow(0, 0, rows).contiguous();
  const torch::Tensor bias = linear->bias.detach().narrow(0, 0, rows).contiguous();
  const long in = weight.size(1);
  // Row-major [out, in] from LibTorch into Eigen's column-major matrix.
  w.push_back(
      Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
          weight.data_ptr<float>(), rows, in));
  b.push_back(Eigen::Map<const Eigen::VectorXf>(bias.data_ptr<float>(), rows));
}

}  // namespace

GreedyPolicy::GreedyPolicy(Actor& actor) {
  torch::NoGradGuard guard;
  for (const auto& module : actor->body->children())
    if (const auto linear = std::dynamic_pointer_cast<torch::nn::LinearImpl>(module))
      copy_linear(torch::nn::Linear(linear), linear->weight.size(0), weights_, biases_);
  copy_linear(actor->head, 2 * actor->act_dim, weights_, biases_);  // means and log stds
}

void GreedyPolicy::forward(const Observation& observation) {
  const long width = weights_.front().cols();
  if (static_cast<long>(observation.size()) != width)
    throw std::logic_error("GreedyPolicy: an observation of " + std::to_string(observation.size()) +
                           " numbers for an actor that reads " + std::to_string(width));
  x_ = Eigen::Map<const Eigen::VectorXf>(observation.data(), width);
  for (std::size_t l = 0; l < weights_.size(); ++l) {
    y_.noalias() = weights_[l] * x_;
    y_ += biases_[l];
    if (l + 1 < weights_.size()) y_ = y_.cwiseMax(0.0f);
    x_.swap(y_);
  }
}

Action GreedyPolicy::mean() const {
  Action a;
  for (int i = 0; i < kActionWidth; ++i)
    a[static_cast<std::size_t>(i)] = std::tanh(x_[i]);
  return a;
}

Action GreedyPolicy::act(const Observation& observation) {
  forward(observation);
  return mean();
}

Action GreedyPolicy::draw(sim::Rng& rng) const {
  Action a;
  for (int i = 0; i < kActionWidth; ++i) {
    const double log_std = std::clamp(static_cast<double>(x_[kActionWidth + i]),
                                      ActorImpl::kMinLogStd, ActorImpl::kMaxLogStd);
    a[static_cast<std::size_t>(i)] =
        static_cast<float>(std::tanh(x_[i] + std::exp(log_std) * rng.normal()));
  }
  return a;
}

Action GreedyPolicy::sample(const Observation& observation, sim::Rng& rng) {
  forward(observation);
  return draw(rng);
}

std::vector<Action> GreedyPolicy::candidates(const Observation& observation, int count,
                                             sim::Rng& rng) {
  forward(observation);
  std::vector<Action> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 1)));
  out.push_back(mean());
  for (int k = 1; k < count; ++k)
    out.push_back(draw(rng));
  return out;
}

}  // namespace auvnav::learning
