// Acting by the learned critics as well as the actor: of a few proposals for one observation,
// take the one whose value min_i Q_i(s, a) is highest. BCQ (Fujimoto et al. 2019) and EMaQ
// (Ghasemipour et al. 2021) act this way offline: proposals from a policy that stays near the
// data, the choice among them by the critics, so the critics' improvement over the data reaches
// the actions without the actor having to represent it. CQL's critics are trained to be low
// away from the data, which is what makes their maximum over near-data proposals trustworthy.
#pragma once

#include <string>
#include <vector>

#include <auvnav/learning/environment.hpp>
#include <auvnav/learning/networks.hpp>

namespace auvnav::learning {

class CriticChoice {
 public:
  // The twin critics of a policy folder (critics.pt, written beside actor.pt by train-cql and
  // train-sac; the network size from actor.json). Throws naming the file when there is none.
  explicit CriticChoice(const std::string& policy_dir);
  // min over the twins of Q(observation, a) for each proposal.
  std::vector<float> values(const Observation& observation, const std::vector<Action>& proposals);
  // The proposal of highest value (the first of equals).
  Action choose(const Observation& observation, const std::vector<Action>& proposals);

 private:
  EnsembleMlp critics_{nullptr};
};

}  // namespace auvnav::learning
