#include <auvnav/learning/data/collect.hpp>
#include <auvnav/missions/parallel.hpp>

namespace auvnav::learning {
namespace {

// Turns the steps of one run_episode into transitions.
class TransitionRecorder : public missions::StepObserver {
 public:
  TransitionRecorder(Dataset& out, const RewardSettings& reward, const ObservationLayout& layout)
      : out_(out), reward_(reward), layout_(layout) {}

  void before_step(const controllers::Perception& now) override {
    observation_ = encode_observation(layout_, now);
    held_ = now.vehicle->actuators;
  }

  void after_step(missions::Episode& episode, const missions::StepRecord& record) override {
    const missions::EpisodeSummary& s = episode.summary();
    const EndFlags end = end_flags(s.status);
    const controllers::Perception& p =
        episode.perceive(layout_.needs_sonar ? missions::Episode::MapView::kWithMap
                                             : missions::Episode::MapView::kNearestOnly);
    const RewardTerms r = reward_(p, s.targets_reached > reached_, end.failed);
    reached_ = s.targets_reached;
    const Action a = action_between(held_, record.state.actuators);
    const Observation next = encode_observation(layout_, p);
    out_.observations.insert(out_.observations.end(), observation_.begin(), observation_.end());
    out_.next_observations.insert(out_.next_observations.end(), next.begin(), next.end());
    out_.actions.insert(out_.actions.end(), a.begin(), a.end());
    out_.rewards.push_back(static_cast<float>(r.total));
    out_.terminals.push_back(end.terminated);
    out_.timeouts.push_back(end.truncated);
    episode_return_ += r.total;
  }

  double episode_return() const { return episode_return_; }

 private:
  Dataset& out_;
  RewardFunction reward_;
  const ObservationLayout& layout_;
  Observation observation_;
  sim::ActuatorCommand held_{};
  int reached_ = 0;
  double episode_return_ = 0;
};

}  // namespace

Dataset collect_dataset(const missions::ScenarioFamily& suite, const CollectSettings& s,
                        const missions::ControllerMaker& make, const nlohmann::json& about) {
  const std::vector<missions::Job> jobs =
      missions::shard_jobs(s.episodes, s.controllers.size(), s.shard);
  std::vector<Dataset> parts(jobs.size());
  auto vehicle = std::make_shared<const sim::Remus100>();
  missions::run_parallel(
      jobs.size(), {s.threads, "collect", "episodes", s.progress}, [&](std::size_t j) {
        const missions::Job& job = jobs[j];
        Dataset& part = parts[j];
        part.sources = {s.controllers[job.controller]};
        part.layout = s.layout;
        const std::string& name = part.sources.front();
        try {
          missions::Mission m = missions::generate_mission(suite, job.task);
          m.sonar = fit_sonar(*s.layout, m.sonar, "task " + std::to_string(job.task));
          const maps::WorldMap world(m.world);
          auto controller = make(name);
          TransitionRecorder recorder(part, s.reward, *s.layout);
          missions::RunOptions options;
          options.record = false;
          options.min_nearest_obstacles = 2;           // the observation's two nearest obstacles
          options.map_access = s.layout->needs_sonar;  // its tracker reads the moving obstacles
          options.observer = &recorder;
          const missions::EpisodeSummary summary =
              missions::run_episode(m, *controller, vehicle, world, options).summary;
          if (part.size() == 0) return;  // ended before its first step (e.g. starts in contact)
          // An episode the controller broke ends without a terminal state: a truncation.
          if (summary.status == missions::EpisodeStatus::controller_error) part.timeouts.back() = 1;
          DatasetEpisode e;
          e.id = static_cast<std::int64_t>(job.task) *
                     static_cast<std::int64_t>(s.controllers.size()) +
                 static_cast<std::int64_t>(job.controller);
          e.task = job.task;
          e.status = static_cast<std::int32_t>(summary.status);
          e.success = summary.status == missions::EpisodeStatus::success;
          e.episode_return = recorder.episode_return();
          e.steps = static_cast<std::int64_t>(part.size());
          part.episodes.push_back(e);
        } catch (const std::exception& ex) {
          throw std::runtime_error(name + " on task " + std::to_string(job.task) + ": " +
                                   ex.what());
        }
      });
  Dataset out;
  out.sources = s.controllers;
  out.layout = s.layout;
  nlohmann::json skipped = nlohmann::json::array();
  for (std::size_t j = 0; j < parts.size(); ++j) {
    if (parts[j].episodes.empty())
      skipped.push_back(
          {{"task", jobs[j].task}, {"controller", s.controllers[jobs[j].controller]}});
    else
      out.append_episode(parts[j], parts[j].episodes.front());
  }
  out.metadata = about;
  out.metadata["controllers"] = s.controllers;
  out.metadata["episodes"] = s.episodes;
  out.metadata["suite_name"] = suite.name;
  out.metadata["seed"] = suite.seed;
  out.metadata["reward"] = to_json(s.reward);
  const ActionScale scale;
  out.metadata["action_scale"] = {{"thrust_N", scale.thrust},
                                  {"stern_plane_rad", scale.stern_plane},
                                  {"rudder_rad", scale.rudder}};
  out.metadata["status_names"] = missions::episode_status_names();
  // Episodes that ended before a first step (the mission starts the hull in contact) hold no
  // transition; they are listed, not silently dropped.
  out.metadata["skipped_episodes"] = skipped;
  if (s.shard.count > 1) out.metadata["shard"] = {s.shard.index, s.shard.count};
  return out;
}

}  // namespace auvnav::learning
