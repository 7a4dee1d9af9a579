// Exploration noise on any controller's commands, checked on a controller that asks for no change
// (so every applied increment is the noise itself) and one that asks for far more than the rate.
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include <auvnav/controllers/registry.hpp>

namespace auvnav::controllers {
namespace {

// Requests the held command plus a fixed number of rate limits on every channel.
class AskFor final : public Controller {
 public:
  explicit AskFor(double increments) : increments_(increments) {}
  void reset(const MissionContext&) override {}
  sim::ActuatorCommand act(const Perception& p) override {
    const sim::ActuatorLimits limits;
    sim::ActuatorCommand c = p.vehicle->actuators;
    c.thrust += increments_ * limits.thrust_rate;
    c.stern_plane += increments_ * limits.fin_rate;
    c.rudder += increments_ * limits.fin_rate;
    return c;
  }

 private:
  double increments_;
};

class ActionNoiseTest : public ::testing::Test {
 protected:
  ActionNoiseTest() {
    registry_.add(
        "hold", "asks for no change, or for `increments` rate limits more",
        [](const Parameters& p) { return std::make_unique<AskFor>(p.number("increments", 0.0)); });
    state_.actuators = {20.0, 0.05, -0.1};
  }

  // The applied increments (in rate limits) of `steps` commands, channel by channel.
  std::vector<std::array<double, 3>> fly(const std::string& spec, int steps, std::uint64_t seed) {
    std::unique_ptr<Controller> c = registry_.create_from_spec(spec);
    MissionContext context;
    context.vehicle = &vehicle_;
    context.seed = seed;
    c->reset(context);
    Perception p;
    p.vehicle = &state_;
    const sim::ActuatorLimits& l = vehicle_.limits();
    std::vector<std::array<double, 3>> out;
    for (int i = 0; i < steps; ++i) {
      p.step = i;
      const sim::ActuatorCommand a = c->act(p);
      out.push_back({(a.thrust - state_.actuators.thrust) / l.thrust_rate,
                     (a.stern_plane - state_.actuators.stern_plane) / l.fin_rate,
                     (a.rudder - state_.actuators.rudder) / l.fin_rate});
    }
    return out;
  }

  Registry registry_;
  sim::Remus100 vehicle_;
  sim::VehicleState state_;
};

TEST_F(ActionNoiseTest, NoNoiseLeavesTheCommandAlone) {
  for (const auto& a : fly("hold", 20, 1))
    for (double x : a)
      EXPECT_EQ(x, 0.0);
}

TEST_F(ActionNoiseTest, IncrementsGetZeroMeanNoiseOfTheGivenSpreadHeldForItsSteps) {
  const auto a = fly("hold:action_noise=0.3:noise_hold=4", 8000, 7);
  for (int ch = 0; ch < 3; ++ch) {
    double sum = 0, squares = 0;
    for (std::size_t i = 0; i < a.size(); i += 4) {
      for (std::size_t j = 1; j < 4; ++j)
        EXPECT_EQ(a[i + j][ch], a[i][ch]) << "step " << i + j;
      sum += a[i][ch];
      squares += a[i][ch] * a[i][ch];
    }
    const double n = static_cast<double>(a.size() / 4);
    const double mean = sum / n, spread = std::sqrt(squares / n - mean * mean);
    // 2000 draws: the mean's standard error is 0.3 / sqrt(2000) = 0.0067, the spread's 0.0047.
    EXPECT_NEAR(mean, 0.0, 0.03) << "channel " << ch;
    EXPECT_NEAR(spread, 0.3, 0.02) << "channel " << ch;
  }
  // Channels draw independently.
  EXPECT_NE(a[0][0], a[0][1]);
}

TEST_F(ActionNoiseTest, NoisyIncrementsStayWithinTheRateLimit) {
  // Asking for 5 rate limits saturates at 1; noise only ever takes some of it away.
  for (const auto& a : fly("hold:increments=5:action_noise=0.5", 500, 3))
    for (double x : a) {
      EXPECT_LE(x, 1.0 + 1e-12);
      EXPECT_GE(x, -1.0 - 1e-12);
    }
}

TEST_F(ActionNoiseTest, TheDrawsFollowTheMissionsSeedAndTheNoiseSeed) {
  const std::string spec = "hold:action_noise=0.3";
  EXPECT_EQ(fly(spec, 50, 1), fly(spec, 50, 1));
  EXPECT_NE(fly(spec, 50, 1), fly(spec, 50, 2));
  EXPECT_NE(fly(spec, 50, 1), fly(spec + ":noise_seed=1", 50, 1));
}

TEST_F(ActionNoiseTest, BadSettingsAreRefusedNamingTheKey) {
  for (const std::string spec : {"hold:action_noise=-0.1", "hold:noise_hold=2.5",
                                 "hold:noise_hold=0", "hold:noise_seed=x"}) {
    try {
      registry_.create_from_spec(spec);
      ADD_FAILURE() << spec << " was accepted";
    } catch (const ConfigError& e) {
      const std::string key = spec.substr(5, spec.find('=') - 5);
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace auvnav::controllers
