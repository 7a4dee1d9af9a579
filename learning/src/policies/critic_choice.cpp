#include <algorithm>
#include <stdexcept>

#include <auvnav/learning/policies/critic_choice.hpp>
#include <auvnav/learning/policies/policy_folder.hpp>

#include "nn/critic_pass.hpp"

namespace auvnav::learning {

CriticChoice::CriticChoice(const std::string& policy_dir)
    : critics_(load_critics(policy_dir)), layout_(&policy_layout(policy_dir)) {}

std::vector<float> CriticChoice::values(const Observation& observation,
                                        const std::vector<Action>& proposals) {
  torch::NoGradGuard guard;
  const long k = static_cast<long>(proposals.size());
  if (static_cast<int>(observation.size()) != layout_->width)
    throw std::logic_error("CriticChoice: an observation of " + std::to_string(observation.size()) +
                           " numbers for critics that read " + layout_->name);
  const torch::Tensor s =
      torch::from_blob(const_cast<float*>(observation.data()), {1, layout_->width}, torch::kFloat);
  torch::Tensor a = torch::empty({1, k, kActionWidth});
  float* ap = a.data_ptr<float>();
  for (const Action& p : proposals)
    ap = std::copy(p.begin(), p.end(), ap);
  // [E, 1, K] -> the smallest critic for each proposal.
  const torch::Tensor q =
      std::get<0>(critic_forward(*critics_, s, a, nullptr, false).min(0)).reshape({k}).contiguous();
  return {q.data_ptr<float>(), q.data_ptr<float>() + k};
}

Action CriticChoice::choose(const Observation& observation, const std::vector<Action>& proposals) {
  if (proposals.empty()) throw std::invalid_argument("CriticChoice::choose: no proposals");
  const std::vector<float> q = values(observation, proposals);
  return proposals[static_cast<std::size_t>(std::max_element(q.begin(), q.end()) - q.begin())];
}

}  // namespace auvnav::learning
