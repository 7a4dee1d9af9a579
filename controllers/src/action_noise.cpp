#include <algorithm>
#include <array>
#include <cmath>

#include <auvnav/controllers/action_noise.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::controllers {
namespace {

class NoisyController final : public Controller {
 public:
  NoisyController(std::unique_ptr<Controller> inner, const ActionNoise& noise)
      : inner_(std::move(inner)), noise_(noise) {}

  Capabilities capabilities() const override { return inner_->capabilities(); }

  void reset(const MissionContext& context) override {
    rng_ = sim::Rng(sim::stream_seed(context.seed, sim::RngStream::kActionNoise, noise_.seed));
    limits_ = context.vehicle ? context.vehicle->limits() : sim::ActuatorLimits{};
    steps_ = 0;
    inner_->reset(context);
  }

  void on_target(int index) override { inner_->on_target(index); }

  sim::ActuatorCommand act(const Perception& p) override {
    const sim::ActuatorCommand request = inner_->act(p);
    if (steps_++ % noise_.hold == 0) {
      for (double& d : draw_)
        d = noise_.sigma * rng_.normal();
    }
    const sim::ActuatorCommand& held = p.vehicle->actuators;
    return {perturb(held.thrust, request.thrust, limits_.thrust_rate, draw_[0]),
            perturb(held.stern_plane, request.stern_plane, limits_.fin_rate, draw_[1]),
            perturb(held.rudder, request.rudder, limits_.fin_rate, draw_[2])};
  }

 private:
  // A non-finite request passes unchanged: the vehicle holds such a channel.
  static double perturb(double held, double request, double rate, double draw) {
    if (!std::isfinite(request)) return request;
    const double increment = std::clamp((request - held) / rate, -1.0, 1.0);
    return held + rate * std::clamp(increment + draw, -1.0, 1.0);
  }

  std::unique_ptr<Controller> inner_;
  ActionNoise noise_;
  sim::Rng rng_;
  sim::ActuatorLimits limits_;
  std::array<double, 3> draw_{};
  long steps_ = 0;
};

}  // namespace

ActionNoise ActionNoise::from(const Parameters& p) {
  ActionNoise n;
  n.sigma = p.number_in("action_noise", 0.0, 0.0, 10.0);
  n.hold = static_cast<int>(p.whole_in("noise_hold", 1, 1, 1000));
  n.seed = static_cast<std::uint64_t>(p.whole_in("noise_seed", 0, 0, 1e15));
  return n;
}

std::unique_ptr<Controller> with_action_noise(std::unique_ptr<Controller> controller,
                                              const ActionNoise& noise) {
  if (noise.sigma == 0.0) return controller;
  return std::make_unique<NoisyController>(std::move(controller), noise);
}

}  // namespace auvnav::controllers
