#include <filesystem>
#include <fstream>
#include <sstream>

#include <torch/script.h>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/policies/policy_controller.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>
#include <auvnav/learning/policies/selector_controller.hpp>
#include <auvnav/learning/policies/torchscript.hpp>
#include <auvnav/sim/files.hpp>
#include <auvnav/sim/remus100.hpp>

#include "folder_switch.hpp"

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

// The actor's Linear layers in order: body (hidden layers) then the head.
std::vector<torch::nn::Linear> linear_layers(Actor& actor) {
  std::vector<torch::nn::Linear> layers;
  for (const auto& module : actor->body->children())
    if (auto linear = std::dynamic_pointer_cast<torch::nn::LinearImpl>(module))
      layers.emplace_back(linear);
  layers.push_back(actor->head);
  return layers;
}

void register_layout(torch::jit::Module& m, const ObservationLayout& layout, int action_repeat,
                     const nlohmann::json& provenance) {
  m.register_attribute("observation_layout", c10::StringType::get(), std::string(layout.name));
  m.register_attribute("observation_version", c10::IntType::get(),
                       static_cast<int64_t>(layout.version));
  m.register_attribute("observation_width", c10::IntType::get(),
                       static_cast<int64_t>(layout.width));
  m.register_attribute("action_repeat", c10::IntType::get(), static_cast<int64_t>(action_repeat));
  m.register_attribute("auvnav_metadata", c10::StringType::get(), provenance.dump());
}

void save_module(torch::jit::Module& m, const std::string& path) {
  std::ostringstream out(std::ios::binary);
  m.save(out);
  sim::write_file_atomically(path, out.str());
}

// The members and margin `select:model=DIR` flies with (folder_switch.hpp: read as select reads
// them; relative paths are the folder's).
struct Switch {
  std::vector<std::string> names, folders;
  double margin = kDefaultSwitchMargin;
};

Switch read_switch(const std::string& dir) {
  const fs::path file = fs::path(dir) / "select.json";
  if (!fs::exists(file))
    throw std::runtime_error(file.string() +
                             ": missing (a switching policy folder names its "
                             "members there)");
  const FolderSwitch own = folder_switch(dir);
  Switch s;
  s.margin = own.margin;
  // The controllers select would build by name instead of a sub-folder.
  controllers::Registry registry;
  controllers::register_builtin_controllers(registry);
  register_learning_controllers(registry);
  for (const std::string& name : split_members(own.among)) {
    const std::string folder = name.empty() ? "" : member_folder(beside(dir, name), dir, registry);
    if (folder.empty())
      throw std::runtime_error(
          file.string() + ": member \"" + name +
          "\" is no policy folder (a controller, or nothing there): only a switch among policy "
          "folders exports to TorchScript");
    s.names.push_back(name);
    s.folders.push_back(folder);
  }
  if (s.names.size() < 2)
    throw std::runtime_error(file.string() + ": \"" + own.among +
                             "\": expected two or more members");
  return s;
}

std::string among_of(const Switch& s) {
  std::string among;
  for (const std::string& name : s.names)
    among += (among.empty() ? "" : "+") + name;
  return among;
}

// A tensor attribute of three doubles (thrust, stern plane, rudder).
torch::Tensor per_channel(double thrust, double stern_plane, double rudder) {
  return torch::tensor({thrust, stern_plane, rudder}, torch::kDouble);
}

}  // namespace

void export_torchscript(Actor& actor, const ObservationLayout& layout, int action_repeat,
                        const nlohmann::json& provenance, const std::string& path) {
  torch::NoGradGuard guard;
  torch::jit::Module m("AuvnavPolicy");
  const std::vector<torch::nn::Linear> layers = linear_layers(actor);
  std::string body = "def forward(self, obs: Tensor) -> Tensor:\n    x = obs\n";
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string w = "w" + std::to_string(i), b = "b" + std::to_string(i);
    m.register_parameter(w, layers[i]->weight.detach().clone(), false);
    m.register_parameter(b, layers[i]->bias.detach().clone(), false);
    body += "    x = torch.addmm(self." + b + ", x, self." + w + ".t())\n";
    if (i + 1 < layers.size()) body += "    x = torch.relu(x)\n";
  }
  body += "    return torch.tanh(x[:, :" + std::to_string(actor->act_dim) + "])\n";
  register_layout(m, layout, action_repeat, provenance);
  m.define(body);
  save_module(m, path);
}

bool is_switching_policy(const std::string& dir) {
  return load_policy_meta(dir).contains("heads");
}

namespace {

// The module's methods, each registering the tensors it reads and returning its TorchScript.

std::string proposals_method(torch::jit::Module& m, const Switch& sw, const std::string& dir,
                             int repeat) {
  const long k_heads = static_cast<long>(sw.folders.size());
  const std::string aw = std::to_string(kActionWidth);
  // Each head's greedy action tanh(mean), as the `policy` member select builds for it computes
  // it. A member decides at its own action repeat: only when that is the critics' is every
  // decision of select a fresh proposal of every head, which one call of the module computes.
  std::string proposals = "def proposals(self, obs: Tensor) -> Tensor:\n";
  proposals += "    s = obs.float()\n";
  std::string stacked;
  for (long k = 0; k < k_heads; ++k) {
    const std::string& folder = sw.folders[static_cast<std::size_t>(k)];
    const int own = load_action_repeat(folder);
    if (own != repeat)
      throw std::runtime_error(folder + " decides every " + std::to_string(own) +
                               " steps, the critics of " + dir + " every " +
                               std::to_string(repeat) + ": no one decision to export");
    Actor actor = load_actor(folder);
    const std::vector<torch::nn::Linear> layers = linear_layers(actor);
    const std::string head = "h" + std::to_string(k) + "_";
    proposals += "    x = s\n";
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const std::string wi = head + "w" + std::to_string(i), bi = head + "b" + std::to_string(i);
      m.register_parameter(wi, layers[i]->weight.detach().clone(), false);
      m.register_parameter(bi, layers[i]->bias.detach().clone(), false);
      proposals += "    x = torch.addmm(self." + bi + ", x, self." + wi + ".t())\n";
      if (i + 1 < layers.size()) proposals += "    x = torch.relu(x)\n";
    }
    proposals += "    a" + std::to_string(k) + " = torch.tanh(x[:, :" + aw + "])\n";
    stacked += (k == 0 ? "a" : ", a") + std::to_string(k);
  }
  proposals += "    return torch.stack([" + stacked + "], dim=1)\n";

  return proposals;
}

std::string values_method(torch::jit::Module& m, const std::string& dir) {
  const std::string w = std::to_string(policy_layout(dir).width);
  const std::string aw = std::to_string(kActionWidth);
  // The critics as critic_forward runs them: the state half of the first layer once per state.
  EnsembleMlp critics = load_critics(dir);
  const std::size_t critic_layers = critics->weights().size();
  for (std::size_t l = 0; l < critic_layers; ++l) {
    m.register_parameter("q_w" + std::to_string(l), critics->weights()[l].detach().clone(), false);
    m.register_parameter("q_b" + std::to_string(l), critics->biases()[l].detach().clone(), false);
  }
  std::string values = "def values(self, obs: Tensor, actions: Tensor) -> Tensor:\n";
  values += "    s = obs.float()\n";
  values += "    a = actions.float()\n";
  values += "    e = self.q_w0.size(0)\n    n = s.size(0)\n    k = a.size(1)\n";
  values += "    h = self.q_w0.size(2)\n";
  values += "    se = s.unsqueeze(0).expand(e, n, " + w + ").contiguous()\n";
  values += "    ae = a.reshape(1, n * k, " + aw + ").expand(e, n * k, " + aw + ").contiguous()\n";
  values += "    state_part = torch.baddbmm(self.q_b0, se, self.q_w0[:, :" + w + ", :])\n";
  values += "    x = torch.bmm(ae, self.q_w0[:, " + w + ":, :])\n";
  values += "    x = (x.view(e, n, k, h) + state_part.unsqueeze(2)).view(e, n * k, h)\n";
  values += "    x = torch.relu(x)\n";
  for (std::size_t l = 1; l < critic_layers; ++l) {
    values += "    x = torch.baddbmm(self.q_b" + std::to_string(l) + ", x, self.q_w" +
              std::to_string(l) + ")\n";
    if (l + 1 < critic_layers) values += "    x = torch.relu(x)\n";
  }
  values += "    return torch.min(x.view(e, n, k), dim=0)[0]\n";

  return values;
}

std::string applied_method(torch::jit::Module& m, const ObservationLayout& layout) {
  // The increment the vehicle would apply (apply_action, then Remus100::apply_limits, then
  // action_between), in float64 from the held command the observation encodes:
  // [(T - 4.5) / 1.5, delta_s / 30 deg, delta_r / 30 deg] (encode_observation).
  const sim::ActuatorLimits limits = sim::Remus100().limits();
  const ActionScale scale;
  m.register_buffer("held_scale", per_channel(1.5, sim::deg_to_rad(30), sim::deg_to_rad(30)));
  m.register_buffer("held_offset", per_channel(4.5, 0, 0));
  m.register_buffer("action_scale", per_channel(scale.thrust, scale.stern_plane, scale.rudder));
  m.register_buffer("rate", per_channel(limits.thrust_rate, limits.fin_rate, limits.fin_rate));
  m.register_buffer("low", per_channel(limits.thrust_min, -limits.fin_max, -limits.fin_max));
  m.register_buffer("high", per_channel(limits.thrust_max, limits.fin_max, limits.fin_max));
  return R"(def applied(self, obs: Tensor, actions: Tensor) -> Tensor:
    held = (obs[:, )" +
         std::to_string(layout.command_offset) + ":" + std::to_string(layout.command_offset + 3) +
         R"(].double() * self.held_scale + self.held_offset).unsqueeze(1)
    a = actions.double()
    a = torch.where(torch.isfinite(a), a.clamp(-1.0, 1.0), torch.zeros_like(a))
    requested = held + a * self.action_scale
    moved = held + torch.minimum(torch.maximum(requested - held, -self.rate), self.rate)
    moved = torch.minimum(torch.maximum(moved, self.low), self.high)
    return ((moved - held) / self.action_scale).clamp(-1.0, 1.0).float()
)";
}

// select's rule: the best is the first of the highest values; the previous head keeps the
// vehicle unless the best is worth `margin` more, compared in float64 as select does.
constexpr const char* kDecideMethod =
    R"(def decide(self, obs: Tensor, previous_head: Tensor) -> Tuple[Tensor, Tensor, Tensor]:
    s = obs.float()
    assert s.dim() == 2 and s.size(1) == self.observation_width, "expected obs [B, 30]"
    n = s.size(0)
    previous = previous_head.long().reshape(-1)
    assert previous.size(0) == n, "expected one previous head per observation"
    assert not bool((previous < -1).any()) and not bool((previous >= self.heads).any()), \
        "a previous head is -1 (none) or one of 0 .. heads - 1"
    proposals = self.proposals(s)
    values = self.values(s, self.applied(s, proposals))
    best = torch.zeros([n]).long()
    best_value = values[:, 0]
    for k in range(1, self.heads):
        better = values[:, k] > best_value
        best = torch.where(better, torch.full_like(best, k), best)
        best_value = torch.where(better, values[:, k], best_value)
    kept = previous.clamp(0, self.heads - 1).unsqueeze(1)
    kept_value = values.gather(1, kept).squeeze(1)
    take = (previous < 0) | (best_value.double() > kept_value.double() + self.margin)
    head = torch.where(take, best, previous)
    index = head.view(n, 1, 1).expand(n, 1, proposals.size(2))
    return proposals.gather(1, index).squeeze(1), head, values
)";
constexpr const char* kForwardMethod = R"(def forward(self, obs: Tensor) -> Tensor:
    n = obs.size(0)
    previous = torch.full([n], -1.0).long()
    if self.head.numel() > 0:
        assert self.head.size(0) == n, "a batch of another size than the kept heads': reset() first"
        previous = self.head
    action, head, values = self.decide(obs, previous)
    self.head = head
    return action
)";
constexpr const char* kResetMethod = R"(def reset(self) -> None:
    self.head = torch.zeros([0]).long()
)";

}  // namespace

void export_switching_torchscript(const std::string& dir, const nlohmann::json& provenance,
                                  const std::string& path) {
  if (!is_switching_policy(dir))
    throw std::runtime_error(dir + "/actor.json: no switching policy (no \"heads\")");
  torch::NoGradGuard guard;
  const Switch sw = read_switch(dir);
  const int repeat = load_action_repeat(dir);
  torch::jit::Module m("AuvnavSwitchingPolicy");
  const long k_heads = static_cast<long>(sw.folders.size());
  const std::string proposals = proposals_method(m, sw, dir, repeat);
  const std::string values = values_method(m, dir);
  const ObservationLayout& layout = policy_layout(dir);
  const std::string applied = applied_method(m, layout);
  nlohmann::json meta = provenance;
  meta["select"] = {{"among", among_of(sw)}, {"margin", sw.margin}};
  register_layout(m, layout, repeat, meta);
  m.register_attribute("heads", c10::IntType::get(), static_cast<int64_t>(k_heads));
  m.register_attribute("among", c10::StringType::get(), among_of(sw));
  m.register_attribute("margin", c10::FloatType::get(), sw.margin);
  m.register_attribute("head", c10::TensorType::get(), torch::zeros({0}, torch::kLong));
  m.define(proposals + "\n" + applied + "\n" + values + "\n" + kDecideMethod + "\n" +
           kForwardMethod + "\n" + kResetMethod);
  save_module(m, path);
}

}  // namespace auvnav::learning
