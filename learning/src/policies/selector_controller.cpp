#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/policies/critic_choice.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/policies/selector_controller.hpp>

#include "folder_switch.hpp"

namespace auvnav::learning {
namespace {

class SelectorController final : public controllers::Controller {
 public:
  // `critic_dirs`: the folders whose critics value the proposals, their values averaged.
  SelectorController(const std::vector<std::string>& critic_dirs, std::vector<std::string> names,
                     std::vector<std::unique_ptr<controllers::Controller>> members, double margin)
      : names_(std::move(names)),
        members_(std::move(members)),
        commands_(members_.size()),
        flown_(members_.size(), 0),
        repeat_(load_action_repeat(critic_dirs.front())),
        margin_(margin) {
    for (const std::string& dir : critic_dirs) {
      const int repeat = load_action_repeat(dir);
      if (repeat != repeat_)
        throw std::invalid_argument("critics of " + dir + " decide every " +
                                    std::to_string(repeat) + " steps, those of " +
                                    critic_dirs.front() + " every " + std::to_string(repeat_));
      choices_.emplace_back(dir);
      if (choices_.back().layout().name != choices_.front().layout().name)
        throw std::invalid_argument("critics of " + dir + " read " + choices_.back().layout().name +
                                    ", those of " + critic_dirs.front() + " " +
                                    choices_.front().layout().name);
    }
  }

  // What the most demanding member needs; the critics read the observation.
  controllers::Capabilities capabilities() const override {
    controllers::Capabilities c = layout_capabilities(layout());
    for (const auto& m : members_) {
      const controllers::Capabilities mine = m->capabilities();
      c.map_access = c.map_access || mine.map_access;
      c.global_plan = c.global_plan || mine.global_plan;
      c.nearest_obstacles = std::max(c.nearest_obstacles, mine.nearest_obstacles);
      if (!c.sonar) c.sonar = mine.sonar;
    }
    return c;
  }

  void reset(const controllers::MissionContext& context) override {
    require_readable_sonar(layout(), context);
    for (auto& m : members_)
      m->reset(context);
    vehicle_ = context.vehicle;
    steps_ = 0;
    chosen_ = 0;
    std::fill(flown_.begin(), flown_.end(), 0);
    switches_ = 0;
  }

  void on_target(int index) override {
    for (auto& m : members_)
      m->on_target(index);
  }

  sim::ActuatorCommand act(const controllers::Perception& p) override {
    for (std::size_t k = 0; k < members_.size(); ++k)
      commands_[k] = members_[k]->act(p);
    if (steps_++ % repeat_ == 0) {
      std::vector<Action> proposals;
      for (const sim::ActuatorCommand& c : commands_)
        proposals.push_back(
            action_between(p.vehicle->actuators, vehicle_->apply_limits(p.vehicle->actuators, c)));
      const std::vector<float> q = values(encode_observation(layout(), p), proposals);
      const auto best = static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin());
      // The flying member keeps the vehicle unless another is worth `margin` more: two
      // controllers taking turns each undo the other's manoeuvre.
      if (steps_ == 1 || q[best] > q[chosen_] + margin_) {
        switches_ += steps_ > 1 && best != chosen_;
        chosen_ = best;
      }
      ++flown_[chosen_];
    }
    return commands_[chosen_];
  }

  // Decisions flown by each member, and how often the flying member changed.
  std::string episode_note() const override {
    std::string note;
    for (std::size_t k = 0; k < members_.size(); ++k)
      note += names_[k] + "=" + std::to_string(flown_[k]) + " ";
    return note + "switches=" + std::to_string(switches_);
  }

 private:
  const ObservationLayout& layout() const { return choices_.front().layout(); }

  // Each folder's min over its critics, averaged over the folders (e.g. checkpoints of one run,
  // whose single values differ by more than the margins between members).
  std::vector<float> values(const Observation& o, const std::vector<Action>& proposals) {
    std::vector<float> q = choices_.front().values(o, proposals);
    if (choices_.size() == 1) return q;
    for (std::size_t c = 1; c < choices_.size(); ++c) {
      const std::vector<float> more = choices_[c].values(o, proposals);
      for (std::size_t k = 0; k < q.size(); ++k)
        q[k] += more[k];
    }
    for (float& v : q)
      v /= static_cast<float>(choices_.size());
    return q;
  }

  std::vector<std::string> names_;
  std::vector<std::unique_ptr<controllers::Controller>> members_;
  std::vector<sim::ActuatorCommand> commands_;  // this step's, one per member
  std::vector<long> flown_;                     // decisions, one count per member
  long switches_ = 0;
  std::vector<CriticChoice> choices_;
  int repeat_;
  double margin_;
  const sim::Remus100* vehicle_ = nullptr;
  long steps_ = 0;
  std::size_t chosen_ = 0;
};

}  // namespace

controllers::Factory selector_factory(const std::string& default_model) {
  return [default_model](
             const controllers::Parameters& p) -> std::unique_ptr<controllers::Controller> {
    const controllers::Registry& registry = controllers::Registry::creating();
    const std::string dir = resolve_policy_folder(p, default_model);
    // The folder's own list is read only when `among` does not replace it; paths in it are
    // relative to the folder, as the folder travels with them.
    // (Read through text() so that the unknown-parameter message lists them.)
    const bool own_list = !p.has("among");
    const std::string given_among = p.text("among", "");
    // An explicit `among` replaces the folder's switch, its margin too.
    const FolderSwitch own_switch = own_list ? folder_switch(dir) : FolderSwitch{};
    const std::string among = own_list ? own_switch.among : given_among;
    const double margin = p.number_in("margin", own_switch.margin, 0.0, kMaxSwitchMargin);
    // The model folder's own critics, unless `critics` names others (checked here, as the
    // loader's message would name the model folder).
    const bool other_critics = p.has("critics");
    const std::string given_critics = p.text("critics", "");
    const std::vector<std::string> critic_dirs =
        other_critics ? split_members(given_critics) : std::vector{dir};
    p.require_all_used();
    if (other_critics) {
      for (const std::string& c : critic_dirs)
        if (c.empty() || !std::filesystem::exists(std::filesystem::path(c) / "critics.pt"))
          throw controllers::ConfigError("parameter 'critics': \"" + c +
                                         "\" is no policy folder with critics.pt");
    }
    const std::vector<std::string> names = split_members(among);
    if (names.size() < 2 || std::count(names.begin(), names.end(), "") > 0)
      throw controllers::ConfigError(
          "parameter 'among' = \"" + among +
          "\": expected two or more controller names joined by '+' (e.g. pid_apf+sac)");
    std::vector<std::unique_ptr<controllers::Controller>> members;
    for (const std::string& name : names) {
      if (name == "select")
        throw controllers::ConfigError("parameter 'among': 'select' cannot choose among itself");
      const std::string folder = member_folder(own_list ? beside(dir, name) : name, dir, registry);
      controllers::Parameters own;
      if (!folder.empty()) own.set("model", folder);
      members.push_back(registry.create(folder.empty() ? name : "policy", own));
    }
    try {
      return std::make_unique<SelectorController>(critic_dirs, names, std::move(members), margin);
    } catch (const std::exception& e) {
      throw controllers::ConfigError("model " + dir + ": " + e.what());
    }
  };
}

void register_selector_controller(controllers::Registry& registry) {
  registry.add(
      "select",
      "the critics of a policy folder choose, every decision, which of several controllers flies "
      "(parameters model, among: names joined by '+'; a folder's select.json may name its own, "
      "and its margin; margin: how much more another must be worth to take over, default the "
      "folder's, else 1; "
      "critics: policy folders joined by '+' whose critics' values are averaged, default model)",
      selector_factory("models/iql"));
}

}  // namespace auvnav::learning
