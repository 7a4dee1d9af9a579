#include <cmath>
#include <filesystem>
#include <optional>

#include <torch/script.h>

#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/critic_choice.hpp>
#include <auvnav/learning/policies/greedy_policy.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/policies/selector_controller.hpp>
#include <auvnav/sim/data_files.hpp>

namespace auvnav::learning {
namespace {

// What every learned controller does: encode the observation in the policy's layout, ask the
// policy for an action every `repeat` steps (holding it in between, as in training), add the
// increments.
class LearnedController : public controllers::Controller {
 public:
  controllers::Capabilities capabilities() const override { return layout_capabilities(*layout_); }

  void reset(const controllers::MissionContext& context) override {
    steps_ = 0;
    require_readable_sonar(*layout_, context);
  }

  sim::ActuatorCommand act(const controllers::Perception& p) override {
    // apply_action clips to [-1, 1] and zeroes non-finite actions.
    if (steps_++ % repeat_ == 0) held_ = decide(encode_observation(*layout_, p));
    return apply_action(p.vehicle->actuators, held_);
  }

 protected:
  virtual Action decide(const Observation& observation) = 0;

  int repeat_ = 1;
  const ObservationLayout* layout_ = &kPaperLayout;

 private:
  long steps_ = 0;
  Action held_{};
};

// `explore`: draw each action from the actor's distribution rather than take its mean, from a
// generator seeded by the mission's seed and `seed`, so that logged flights vary around the
// policy's choices (offline data with more than one action per situation) and stay
// reproducible whatever the thread or order they are flown in.
// `proposals` > 1 (experimental: it flew worse with every count measured, docs/learning.md):
// each decision is the best, by the policy folder's critics, of the mean action and
// proposals - 1 draws from the actor (critic_choice.hpp), drawn from the same generator.
struct PolicyOptions {
  bool explore = false;
  std::uint64_t seed = 0;
  int proposals = 1;
};

class PolicyController final : public LearnedController {
 public:
  PolicyController(const std::string& dir, const PolicyOptions& options)
      : policy_([&] {
          Actor actor = load_actor(dir);
          return GreedyPolicy(actor);
        }()),
        options_(options) {
    repeat_ = load_action_repeat(dir);
    layout_ = &policy_layout(dir);
    if (options_.proposals > 1) choice_.emplace(dir);
  }

  void reset(const controllers::MissionContext& context) override {
    LearnedController::reset(context);
    rng_ =
        sim::Rng(sim::stream_seed(context.seed, sim::RngStream::kPolicyExploration, options_.seed));
  }

 protected:
  Action decide(const Observation& observation) override {
    if (choice_)
      return choice_->choose(observation,
                             policy_.candidates(observation, options_.proposals, rng_));
    return options_.explore ? policy_.sample(observation, rng_) : policy_.act(observation);
  }

 private:
  GreedyPolicy policy_;
  PolicyOptions options_;
  std::optional<CriticChoice> choice_;
  sim::Rng rng_;
};

// A TorchScript policy from anywhere: observation [1, W] -> action [1, 3]. Checked when built:
// a module that says which layout it expects must expect one this build encodes (W is its
// width); a module that does not is fed auvnav-paper. Any module must map W numbers to 3 (a
// trial forward pass), so a policy of another width is refused with its sizes.
class TorchScriptController final : public LearnedController {
 public:
  explicit TorchScriptController(const std::string& path) {
    try {
      module_ = torch::jit::load(path);
    } catch (const c10::Error& e) {
      throw controllers::ConfigError("model " + path + ": not a TorchScript module (" +
                                     e.what_without_backtrace() + ")");
    }
    module_.eval();
    if (module_.hasattr("observation_layout"))
      layout_ = &require_layout(module_.attr("observation_layout").toStringRef(),
                                static_cast<int>(module_.attr("observation_version").toInt()),
                                static_cast<int>(module_.attr("observation_width").toInt()), path);
    input_ = torch::zeros({1, layout_->width});
    if (module_.hasattr("action_repeat")) {
      const c10::IValue r = module_.attr("action_repeat");
      if (!r.isInt() || r.toInt() < 1 || r.toInt() > 1000)
        throw controllers::ConfigError("model " + path + ": attribute action_repeat " +
                                       c10::str(r) + ", expected a whole number 1 to 1000");
      repeat_ = static_cast<int>(r.toInt());
    }
    if (module_.hasattr("margin")) {
      const c10::IValue m = module_.attr("margin");
      if (!m.isDouble() || !(m.toDouble() >= 0) || !std::isfinite(m.toDouble()))
        throw controllers::ConfigError("model " + path + ": attribute margin " + c10::str(m) +
                                       ", expected a finite number >= 0");
    }
    torch::Tensor out;
    try {
      torch::NoGradGuard guard;
      out = module_.forward({input_}).toTensor();
    } catch (const std::exception& e) {
      throw controllers::ConfigError("model " + path + ": does not map an observation of " +
                                     std::to_string(layout_->width) + " numbers (" + layout_->name +
                                     " v" + std::to_string(layout_->version) +
                                     ") to an action: " + first_line(e.what()));
    }
    if (out.dim() != 2 || out.size(0) != 1 || out.size(1) != kActionWidth)
      throw controllers::ConfigError(
          "model " + path + ": maps [1, " + std::to_string(layout_->width) + "] to " +
          c10::str(out.sizes()) + ", expected [1, " + std::to_string(kActionWidth) + "]");
  }

  // A module that keeps state between decisions and says how to forget it (an exported
  // switching policy keeps the head flying) starts each mission afresh, the trial pass forgotten.
  void reset(const controllers::MissionContext& context) override {
    LearnedController::reset(context);
    if (module_.find_method("reset")) module_.run_method("reset");
  }

 protected:
  Action decide(const Observation& observation) override {
    torch::NoGradGuard guard;
    std::copy(observation.begin(), observation.end(), input_.data_ptr<float>());
    const torch::Tensor a = module_.forward({input_}).toTensor().to(torch::kFloat).contiguous();
    const float* v = a.data_ptr<float>();
    return {v[0], v[1], v[2]};
  }

 private:
  static std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

  torch::jit::Module module_;
  torch::Tensor input_;
};

controllers::Factory policy_factory(const std::string& fallback) {
  return [fallback](const controllers::Parameters& p) -> std::unique_ptr<controllers::Controller> {
    const std::string dir = resolve_policy_folder(p, fallback);
    PolicyOptions options;
    options.explore = p.flag("explore", false);
    options.seed = static_cast<std::uint64_t>(p.whole_in("seed", 0, 0, 1e15));
    options.proposals = static_cast<int>(p.whole_in("proposals", 1, 1, 1024));
    p.require_all_used();
    if (options.explore && options.proposals > 1)
      throw controllers::ConfigError(
          "parameters 'explore' and 'proposals': choose one (explore draws one action from the "
          "actor, proposals > 1 lets the critics choose among several)");
    try {
      return std::make_unique<PolicyController>(dir, options);
    } catch (const std::exception& e) {
      throw controllers::ConfigError(std::string("model ") + dir + ": " + e.what());
    }
  };
}

}  // namespace

controllers::Capabilities layout_capabilities(const ObservationLayout& layout) {
  controllers::Capabilities c;
  c.observation = true;
  c.nearest_obstacles = 2;
  if (layout.needs_sonar) {
    c.sonar = maps::SonarSpec{};
    c.map_access = true;  // the moving obstacles a tracker reports are read from the map
  }
  return c;
}

void require_readable_sonar(const ObservationLayout& layout,
                            const controllers::MissionContext& context) {
  fit_sonar(layout, context.sonar ? std::optional<maps::SonarSpec>(*context.sonar) : std::nullopt,
            "the vehicle's sonar");
}

std::string resolve_policy_folder(const controllers::Parameters& p, const std::string& fallback) {
  const std::string dir = p.text("model", fallback);
  if (dir.empty())
    throw controllers::ConfigError(
        "parameter 'model': expected a policy folder (actor.json and actor.pt) written by auvnav "
        "train-sac, train-offline or export, or a shipped model's name (models/README.md)");
  std::string looked;
  for (const std::filesystem::path& place : sim::model_candidates(dir)) {
    if (std::filesystem::exists(place / "actor.json")) return place.string();
    looked += (looked.empty() ? "" : ", ") + place.string();
  }
  throw controllers::ConfigError(
      "parameter 'model' = \"" + dir + "\": no policy folder (actor.json) found" +
      (looked.empty() ? std::string() : " in " + looked) +
      "; expected a folder written by auvnav train-sac, train-offline or export, or a shipped "
      "model's name (models/README.md); the search order is in docs/controllers.md");
}

const std::vector<ShippedPolicy>& shipped_policies() {
  static const std::vector<ShippedPolicy> policies = {
      {"cql", "cql_heads", true,
       "the paper's method as auvnav ships it: CQL offline from pid_apf's and sac's logged "
       "flights, one actor head per source, the critics choosing the head (seed 1)"},
      {"cql_seed2", "cql_heads_seed2", true, "the same recipe as cql, training seed 2"},
      {"cql_single", "cql", false,
       "CQL with one Gaussian actor, offline on sac's flights (one Gaussian averages two ways "
       "of flying: weaker than cql)"},
      {"sac", "sac", false, "the paper's SAC: online RL on the paper's MDP (its sec. 4.1)"},
      {"iql", "iql", false,
       "IQL's actor, offline on pid_apf's and sac's flights; its critics drive select"},
      {"offline_select", "offline_select", true,
       "IQL's critics choosing, every decision, between behaviour clones of pid_apf and sac"},
  };
  return policies;
}

void register_learning_controllers(controllers::Registry& registry) {
  for (const ShippedPolicy& s : shipped_policies()) {
    const std::string folder = std::string("models/") + s.folder;
    registry.add(s.name, std::string(s.description) + " (" + folder + ")",
                 s.switching ? selector_factory(folder) : policy_factory(folder));
  }
  registry.add("policy", "any trained actor folder (parameter model, required)",
               policy_factory(""));
  registry.add("torchscript",
               "a TorchScript policy from anywhere, observation -> action in [-1, 1]^3 "
               "(parameter model: the .pt file)",
               [](const controllers::Parameters& p) -> std::unique_ptr<controllers::Controller> {
                 const std::string given = p.text("model", "");
                 p.require_all_used();
                 if (given.empty())
                   throw controllers::ConfigError(
                       "parameter 'model': expected the TorchScript file (.pt) to fly, e.g. "
                       "written by auvnav export");
                 if (!std::filesystem::exists(given))
                   throw controllers::ConfigError("parameter 'model' = \"" + given +
                                                  "\": no such file (expected a TorchScript "
                                                  "policy, e.g. written by auvnav export)");
                 return std::make_unique<TorchScriptController>(given);
               });
  register_selector_controller(registry);
}

}  // namespace auvnav::learning
