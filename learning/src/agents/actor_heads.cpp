#include <auvnav/learning/agents/actor_heads.hpp>
#include <auvnav/learning/mdp/observation.hpp>

#include "nn/actor_pass.hpp"

namespace auvnav::learning {

ActorHeads::ActorHeads(int count, int observation_width, int hidden, int layers) {
  for (int k = 0; k < count; ++k)
    heads_.emplace_back(observation_width, kActionWidth, hidden, layers);
}

torch::Tensor ActorHeads::greedy(const torch::Tensor& obs) {
  std::vector<torch::Tensor> actions;
  for (Actor& head : heads_)
    actions.push_back(head->greedy(obs));
  return torch::stack(actions, 1);  // [B, K, A]
}

std::pair<torch::Tensor, torch::Tensor> ActorHeads::draw(const torch::Tensor& obs,
                                                         const torch::Tensor& noise) {
  std::vector<torch::Tensor> actions, log_probs;
  for (Actor& head : heads_) {
    const ActorSample s = actor_forward(*head, obs, noise, {}, nullptr);
    actions.push_back(s.action);
    log_probs.push_back(s.log_prob);
  }
  return {torch::stack(actions), torch::stack(log_probs)};
}

ActorHeads::Choice ActorHeads::draw_best(const torch::Tensor& obs, const torch::Tensor& noise,
                                         const ProposalValues& values) {
  const auto [actions, log_probs] = draw(obs, noise);  // [K, B, A], [K, B, 1]
  Choice c;
  auto [value, index] = values(obs, actions.transpose(0, 1)).max(1);
  c.value = value.view({obs.size(0), 1});
  c.head = index;
  c.log_prob = log_probs.squeeze(2).t().gather(1, c.head.view({-1, 1}));
  return c;
}

std::pair<torch::Tensor, torch::Tensor> ActorHeads::draw_of(const torch::Tensor& obs,
                                                            const torch::Tensor& noise,
                                                            const torch::Tensor& head) {
  if (size() == 1) {
    const ActorSample s = actor_forward(*heads_[0], obs, noise, {}, nullptr);
    return {s.action, s.log_prob};
  }
  const long rows = noise.size(0), per_state = rows / obs.size(0);
  const auto [actions, log_probs] = draw(obs, noise);
  const torch::Tensor pick = head.repeat_interleave(per_state);  // [B k]
  const torch::Tensor row = torch::arange(rows, torch::kLong);
  return {actions.index({pick, row}), log_probs.index({pick, row})};
}

torch::Tensor ActorHeads::switch_greedy(const torch::Tensor& obs, const ProposalValues& values,
                                        std::vector<std::int64_t>* flying, double margin,
                                        const AppliedActions& applied) {
  torch::NoGradGuard guard;
  if (size() == 1) return heads_[0]->greedy(obs);
  const torch::Tensor all = greedy(obs);
  const torch::Tensor q = values(obs, applied ? applied(all) : all);
  torch::Tensor best = flying ? keep_flying(q, *flying, margin) : std::get<1>(q.max(1));
  return all.index({torch::arange(obs.size(0), torch::kLong), best});
}

torch::Tensor keep_flying(const torch::Tensor& values, std::vector<std::int64_t>& flying,
                          double margin) {
  torch::Tensor best = std::get<1>(values.max(1)).contiguous();
  const torch::Tensor q = values.to(torch::kFloat).contiguous();
  const auto v = q.accessor<float, 2>();
  auto b = best.accessor<std::int64_t, 1>();
  flying.resize(static_cast<std::size_t>(q.size(0)), -1);
  for (long i = 0; i < q.size(0); ++i) {
    std::int64_t& head = flying[static_cast<std::size_t>(i)];
    if (head < 0 || v[i][b[i]] > v[i][head] + margin) head = b[i];
    b[i] = head;
  }
  return best;
}

}  // namespace auvnav::learning
