#include <filesystem>

#include <auvnav/learning/environment.hpp>
#include <auvnav/learning/policy_controller.hpp>
#include <auvnav/learning/sac.hpp>

namespace auvnav::learning {
namespace {

class PolicyController final : public controllers::Controller {
 public:
  explicit PolicyController(const std::string& dir)
      : actor_(load_actor(dir)), repeat_(load_action_repeat(dir)) {
    torch::NoGradGuard guard;
    input_ = torch::zeros({1, kObservationWidth});
  }

  controllers::Capabilities capabilities() const override {
    controllers::Capabilities c;
    c.observation = true;
    c.nearest_obstacles = 2;
    return c;
  }

  void reset(const controllers::MissionContext&) override { steps_ = 0; }

  sim::ActuatorCommand act(const controllers::Perception& p) override {
    if (steps_++ % repeat_ == 0) {  // decide; in between, hold the increment as in training
      const Observation o = encode_observation(p);
      torch::NoGradGuard guard;
      std::copy(o.begin(), o.end(), input_.data_ptr<float>());
      const torch::Tensor a = actor_->greedy(input_);
      const float* v = a.data_ptr<float>();
      held_ = {v[0], v[1], v[2]};
    }
    return apply_action(p.vehicle->actuators, held_);
  }

 private:
  Actor actor_;
  int repeat_ = 1;
  long steps_ = 0;
  Action held_{};
  torch::Tensor input_;
};

std::string resolve_model(const controllers::Parameters& p, const std::string& fallback) {
  const std::string dir = p.text("model", fallback);
  if (std::filesystem::exists(std::filesystem::path(dir) / "actor.json")) return dir;
  const std::filesystem::path installed = std::filesystem::path(AUVNAV_DATA_DIR) / dir;
  if (std::filesystem::exists(installed / "actor.json")) return installed.string();
  throw controllers::ConfigError("parameter 'model' = \"" + dir +
                                 "\": no actor.json there (expected a policy folder, e.g. "
                                 "models/sac, written by auvnav train-sac or auvnav export)");
}

controllers::Factory policy_factory(const std::string& fallback) {
  return [fallback](const controllers::Parameters& p) -> std::unique_ptr<controllers::Controller> {
    const std::string dir = resolve_model(p, fallback);
    try {
      return std::make_unique<PolicyController>(dir);
    } catch (const std::exception& e) {
      throw controllers::ConfigError(std::string("model ") + dir + ": " + e.what());
    }
  };
}

}  // namespace

void register_learning_controllers(controllers::Registry& registry) {
  registry.add("sac", "the shipped SAC policy (online RL, the paper's sec. 4.1)",
               policy_factory("models/sac"));
  registry.add("cql", "the shipped CQL policy (offline RL from logged data, the paper's method)",
               policy_factory("models/cql"));
  registry.add("policy", "any trained actor folder (parameter model)",
               policy_factory("models/sac"));
}

}  // namespace auvnav::learning
