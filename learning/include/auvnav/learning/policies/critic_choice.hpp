// Acting by the learned critics as well as the actor: of a few proposals for one observation,
// take the one whose value min_i Q_i(s, a) is highest. BCQ (Fujimoto et al. 2019) and EMaQ
// (Ghasemipour et al. 2021) act this way offline: proposals from a policy that stays near the
// data, the choice among them by the critics, so that what the critics know beyond the data can
// reach the actions without the actor having to represent it. That holds only as far as the
// critics rank nearby actions correctly; measured here, CQL's do not, and the choice makes
// flights worse (docs/learning.md). An option for critics that can be trusted further.
#pragma once

#include <string>
#include <vector>

#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// A policy folder's critics, frozen, valuing proposals one observation at a time.
class CriticChoice {
 public:
  // The critics of a policy folder (critics.pt, written beside actor.pt by train-sac and by the
  // offline trainers except for bc; the network size and count from actor.json).
  // @throws std::runtime_error naming the file when critics.pt is absent or of other sizes, or
  // when actor.json cannot be read (load_critics).
  explicit CriticChoice(const std::string& policy_dir);
  // min over the critics of Q(observation, a) for each proposal, in the proposals' order.
  std::vector<float> values(const Observation& observation, const std::vector<Action>& proposals);
  // The proposal of highest value (the first of equals).
  // @throws std::invalid_argument when there is no proposal.
  Action choose(const Observation& observation, const std::vector<Action>& proposals);
  // The observation layout the critics read (actor.json's).
  const ObservationLayout& layout() const { return *layout_; }

 private:
  EnsembleMlp critics_{nullptr};
  const ObservationLayout* layout_;
};

}  // namespace auvnav::learning
