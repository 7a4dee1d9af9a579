#include <sstream>

#include <torch/script.h>

#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/policies/torchscript.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {

void export_torchscript(Actor& actor, int action_repeat, const nlohmann::json& provenance,
                        const std::string& path) {
  torch::NoGradGuard guard;
  torch::jit::Module m("AuvnavPolicy");
  // The actor's Linear layers in order: body (hidden layers) then the head.
  std::vector<torch::nn::Linear> layers;
  for (const auto& module : actor->body->children())
    if (auto linear = std::dynamic_pointer_cast<torch::nn::LinearImpl>(module))
      layers.emplace_back(linear);
  layers.push_back(actor->head);
  std::string body = "def forward(self, obs: Tensor) -> Tensor:\n    x = obs\n";
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::string w = "w" + std::to_string(i), b = "b" + std::to_string(i);
    m.register_parameter(w, layers[i]->weight.detach().clone(), false);
    m.register_parameter(b, layers[i]->bias.detach().clone(), false);
    body += "    x = torch.addmm(self." + b + ", x, self." + w + ".t())\n";
    if (i + 1 < layers.size()) body += "    x = torch.relu(x)\n";
  }
  body += "    return torch.tanh(x[:, :" + std::to_string(actor->act_dim) + "])\n";
  m.register_attribute("observation_layout", c10::StringType::get(),
                       std::string(kPaperLayout.name));
  m.register_attribute("observation_version", c10::IntType::get(),
                       static_cast<int64_t>(kPaperLayout.version));
  m.register_attribute("observation_width", c10::IntType::get(),
                       static_cast<int64_t>(kPaperLayout.width));
  m.register_attribute("action_repeat", c10::IntType::get(), static_cast<int64_t>(action_repeat));
  m.register_attribute("auvnav_metadata", c10::StringType::get(), provenance.dump());
  m.define(body);
  std::ostringstream out(std::ios::binary);
  m.save(out);
  sim::write_file_atomically(path, out.str());
}

}  // namespace auvnav::learning
