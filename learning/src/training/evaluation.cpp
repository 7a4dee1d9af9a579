#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/learning/training/evaluation.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::learning {

EvalResult evaluate_policy(Actor& actor, const std::string& suite, int episodes,
                           const RewardSettings& reward, const ObservationLayout& layout,
                           int action_repeat) {
  return evaluate_decision(
      [&](const torch::Tensor& in, const AppliedActions&) { return actor->greedy(in); }, suite,
      episodes, reward, layout, action_repeat);
}

EvalResult evaluate_decision(const GreedyDecision& decide, const std::string& suite, int episodes,
                             const RewardSettings& reward, const ObservationLayout& layout,
                             int action_repeat) {
  const missions::ScenarioFamily family = missions::load_suite(suite);
  auto vehicle = std::make_shared<const sim::Remus100>();
  std::vector<std::unique_ptr<Environment>> envs;
  std::vector<Observation> obs;
  std::vector<double> returns(static_cast<std::size_t>(episodes), 0.0);
  for (int i = 0; i < episodes; ++i) {
    envs.push_back(std::make_unique<Environment>(vehicle, reward, layout));
    obs.push_back(envs.back()->reset(missions::generate_mission(family, i)));
  }
  std::vector<bool> done(static_cast<std::size_t>(episodes), false);
  const AppliedActions applied = [&](const torch::Tensor& actions) {
    torch::Tensor out = actions.contiguous().clone();
    auto v = out.accessor<float, 3>();  // [episode, candidate, channel]
    for (long i = 0; i < out.size(0); ++i)
      for (long k = 0; k < out.size(1); ++k) {
        const Action x =
            envs[static_cast<std::size_t>(i)]->applied_action({v[i][k][0], v[i][k][1], v[i][k][2]});
        for (int j = 0; j < kActionWidth; ++j)
          v[i][k][j] = x[static_cast<std::size_t>(j)];
      }
    return out;
  };
  torch::NoGradGuard guard;
  torch::Tensor a;
  for (int step = 0, remaining = episodes; remaining > 0; ++step) {
    if (step % action_repeat == 0) {  // every episode starts together, so decide together
      torch::Tensor in = torch::empty({episodes, layout.width});
      for (int i = 0; i < episodes; ++i)
        std::copy(obs[i].begin(), obs[i].end(), in[i].data_ptr<float>());
      a = decide(in, applied).contiguous();
    }
    const float* av = a.data_ptr<float>();
    for (int i = 0; i < episodes; ++i) {
      if (done[static_cast<std::size_t>(i)]) continue;
      const EnvStep st =
          envs[static_cast<std::size_t>(i)]->step({av[3 * i], av[3 * i + 1], av[3 * i + 2]});
      obs[static_cast<std::size_t>(i)] = st.observation;
      returns[static_cast<std::size_t>(i)] += st.reward;
      if (st.terminated || st.truncated) done[static_cast<std::size_t>(i)] = true, --remaining;
    }
  }
  EvalResult r;
  r.episodes = episodes;
  for (int i = 0; i < episodes; ++i) {
    const missions::EpisodeSummary& s = envs[static_cast<std::size_t>(i)]->episode().summary();
    r.successes += s.status == missions::EpisodeStatus::success;
    r.collisions += s.status == missions::EpisodeStatus::collision;
    r.timeouts += s.status == missions::EpisodeStatus::timeout;
    r.mean_path_length += s.path_length / episodes;
    r.mean_min_clearance += s.min_clearance / episodes;
    r.mean_return += returns[static_cast<std::size_t>(i)] / episodes;
  }
  return r;
}

}  // namespace auvnav::learning
