// The switching policy's decisions as `select` flies them, for the test of its TorchScript export
// (tests/cli/check_export_switching.sh):
//
//   select_decisions MODEL MISSION OUT.csv [EXPORTED.pt]
//
// flies MISSION once with select:model=MODEL and writes a row per decision: the step, the head
// that flew (from select's own count of each member's decisions), its action (the increment of
// the command select returned), each head's value as select computes it (the head's action
// after the vehicle's limits, the min over the folder's critics) and the observation. With
// EXPORTED.pt (auvnav export MODEL), it also runs the module over the decisions in order, with
// LibTorch: forward with its kept head, decide without state, then again after reset(), and
// exits 1 unless every action is select's to 1e-5, every head select's and every value within
// 1e-4 of select's, relative above 1 (the float32 rounding of LibTorch's products against the
// Eigen ones select's heads run, about 3e-6 in an action, times the critics' slope).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <torch/script.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/critic_choice.hpp>
#include <auvnav/learning/policies/greedy_policy.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/mission.hpp>

namespace {

using namespace auvnav;

struct Decision {
  long step = 0;
  int head = 0;
  learning::Action action{};
  std::vector<float> values;  // one per head
  learning::Observation observation = learning::Observation(learning::kPaperObservationWidth);
};

// The decisions each member has flown, from select's note "head-0=N head-1=M switches=S".
std::vector<long> flown(const std::string& note) {
  std::vector<long> counts;
  std::istringstream in(note);
  for (std::string word; in >> word;)
    if (word.rfind("switches=", 0) != 0)
      counts.push_back(std::stol(word.substr(word.find('=') + 1)));
  return counts;
}

// Flies `select` and records each decision; values the heads' proposals as select does, with
// the heads' own actors and the folder's critics.
class Recorder final : public controllers::Controller {
 public:
  Recorder(std::unique_ptr<controllers::Controller> select, const std::string& model, int heads)
      : select_(std::move(select)), critics_(model) {
    for (int k = 0; k < heads; ++k) {
      learning::Actor actor = learning::load_actor(model + "/head-" + std::to_string(k));
      heads_.emplace_back(actor);
    }
  }

  controllers::Capabilities capabilities() const override { return select_->capabilities(); }
  void reset(const controllers::MissionContext& context) override {
    select_->reset(context);
    vehicle_ = context.vehicle;
    steps_ = 0;
    before_.assign(heads_.size(), 0);
  }
  void on_target(int index) override { select_->on_target(index); }
  std::string episode_note() const override { return select_->episode_note(); }

  sim::ActuatorCommand act(const controllers::Perception& p) override {
    const learning::Observation o = learning::encode_observation(p);
    const sim::ActuatorCommand& held = p.vehicle->actuators;
    const sim::ActuatorCommand command = select_->act(p);
    const std::vector<long> now = flown(select_->episode_note());
    if (now.size() != heads_.size())
      throw std::runtime_error("select's note: " + select_->episode_note());
    for (std::size_t k = 0; k < now.size(); ++k)
      if (now[k] != before_[k]) {
        Decision d;
        d.step = steps_;
        d.head = static_cast<int>(k);
        const learning::ActionScale scale;
        d.action = {
            static_cast<float>((command.thrust - held.thrust) / scale.thrust),
            static_cast<float>((command.stern_plane - held.stern_plane) / scale.stern_plane),
            static_cast<float>((command.rudder - held.rudder) / scale.rudder)};
        std::vector<learning::Action> proposals;
        for (learning::GreedyPolicy& head : heads_)
          proposals.push_back(learning::action_between(
              held, vehicle_->apply_limits(held, learning::apply_action(held, head.act(o)))));
        d.values = critics_.values(o, proposals);
        d.observation = o;
        decisions.push_back(d);
      }
    before_ = now;
    ++steps_;
    return command;
  }

  std::vector<Decision> decisions;

 private:
  std::unique_ptr<controllers::Controller> select_;
  learning::CriticChoice critics_;
  std::vector<learning::GreedyPolicy> heads_;
  const sim::Remus100* vehicle_ = nullptr;
  std::vector<long> before_;
  long steps_ = 0;
};

void write_csv(const std::vector<Decision>& decisions, std::size_t heads, const std::string& path) {
  std::ofstream out(path);
  out << "step,head,a0,a1,a2";
  for (std::size_t k = 0; k < heads; ++k)
    out << ",q" << k;
  for (int i = 0; i < learning::kPaperObservationWidth; ++i)
    out << ",o" << i;
  out << "\n";
  char buf[32];
  auto put = [&](float x) {
    std::snprintf(buf, sizeof buf, ",%.9g", static_cast<double>(x));
    out << buf;
  };
  for (const Decision& d : decisions) {
    out << d.step << "," << d.head;
    for (float a : d.action)
      put(a);
    for (float q : d.values)
      put(q);
    for (float x : d.observation)
      put(x);
    out << "\n";
  }
  if (!out) throw std::runtime_error(path + ": cannot write");
}

struct Differences {
  double action = 0, value = 0;  // max abs, max relative
  long heads_differing = 0;
};

// The module over the decisions in order: forward (its kept head) and decide (the head given).
Differences replay(torch::jit::Module& m, const std::vector<Decision>& decisions) {
  torch::NoGradGuard guard;
  Differences x;
  m.run_method("reset");
  long previous = -1;
  for (const Decision& d : decisions) {
    const torch::Tensor obs = torch::from_blob(const_cast<float*>(d.observation.data()),
                                               {1, learning::kPaperObservationWidth}, torch::kFloat)
                                  .clone();
    const torch::Tensor action = m.forward({obs}).toTensor();
    const long head = m.attr("head").toTensor()[0].item<long>();
    const auto out = m.run_method("decide", obs, torch::tensor({previous})).toTuple();
    const torch::Tensor stateless = out->elements()[0].toTensor();
    const long stateless_head = out->elements()[1].toTensor()[0].item<long>();
    const torch::Tensor values = out->elements()[2].toTensor();
    x.heads_differing += head != d.head || stateless_head != d.head;
    for (int i = 0; i < learning::kActionWidth; ++i) {
      const double want = d.action[static_cast<std::size_t>(i)];
      x.action = std::max({x.action, std::abs(action[0][i].item<double>() - want),
                           std::abs(stateless[0][i].item<double>() - want)});
    }
    for (std::size_t k = 0; k < d.values.size(); ++k) {
      const double want = d.values[k];
      const double got = values[0][static_cast<long>(k)].item<double>();
      x.value = std::max(x.value, std::abs(got - want) / std::max(1.0, std::abs(want)));
    }
    previous = d.head;
  }
  return x;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s MODEL MISSION OUT.csv [EXPORTED.pt]\n", argv[0]);
    return 2;
  }
  try {
    const std::string model = argv[1];
    const int heads = learning::load_policy_meta(model).at("heads").get<int>();
    controllers::Registry registry;
    controllers::register_builtin_controllers(registry);
    learning::register_learning_controllers(registry);
    Recorder recorder(registry.create_from_spec("select:model=" + model), model, heads);
    const missions::Mission mission = missions::load_mission(argv[2]);
    const missions::EpisodeResult r = missions::run_episode(
        mission, recorder, std::make_shared<const sim::Remus100>(), maps::WorldMap(mission.world));
    const std::vector<Decision>& decisions = recorder.decisions;
    write_csv(decisions, static_cast<std::size_t>(heads), argv[3]);
    // How often the head flying kept the vehicle though another was valued higher (the margin),
    // and how often the head changed: the test means something only if both happen.
    long kept = 0, switches = 0;
    for (std::size_t i = 0; i < decisions.size(); ++i) {
      const Decision& d = decisions[i];
      kept += *std::max_element(d.values.begin(), d.values.end()) >
              d.values[static_cast<std::size_t>(d.head)];
      switches += i > 0 && d.head != decisions[i - 1].head;
    }
    std::printf(
        "select:model=%s over %s: %s, %d steps, %zu decisions, %ld switches, %ld kept "
        "by the margin (%s)\n",
        model.c_str(), argv[2], missions::to_string(r.summary.status), r.summary.steps,
        decisions.size(), switches, kept, r.summary.controller_note.c_str());
    if (argc == 5) {
      torch::jit::Module m = torch::jit::load(argv[4]);
      m.eval();
      const Differences first = replay(m, decisions);
      const Differences again = replay(m, decisions);  // after reset(): the same
      std::printf(
          "LibTorch: max |action - select's| %.3g, heads differing %ld, max value "
          "difference %.3g relative; after reset() %.3g, %ld, %.3g\n",
          first.action, first.heads_differing, first.value, again.action, again.heads_differing,
          again.value);
      for (const Differences& x : {first, again})
        if (!(x.action <= 1e-5) || x.heads_differing != 0 || !(x.value <= 1e-4)) return 1;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "select_decisions: %s\n", e.what());
    return 1;
  }
}
