#include <sstream>

#include <auvnav/missions/results.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::missions {

std::string trajectory_csv(const EpisodeResult& result) {
  std::ostringstream out;
  out.precision(9);
  out << "time_s,x_m,y_m,z_m,pitch_rad,yaw_rad,u_m_s,v_m_s,w_m_s,q_rad_s,r_rad_s,thrust_N,"
         "stern_plane_rad,rudder_rad,requested_thrust_N,requested_stern_plane_rad,"
         "requested_rudder_rad,clearance_m,target\n";
  auto row = [&](const sim::VehicleState& v, const sim::ActuatorCommand& req, double clearance,
                 int target) {
    out << v.time << ',' << v.position.x() << ',' << v.position.y() << ',' << v.position.z() << ','
        << v.pitch << ',' << v.yaw;
    for (int i = 0; i < 5; ++i)
      out << ',' << v.velocity[i];
    out << ',' << v.actuators.thrust << ',' << v.actuators.stern_plane << ',' << v.actuators.rudder
        << ',' << req.thrust << ',' << req.stern_plane << ',' << req.rudder << ',' << clearance
        << ',' << target << '\n';
  };
  for (const StepRecord& r : result.trajectory)
    row(r.state, r.requested, r.clearance, r.target);
  return out.str();
}

nlohmann::json summary_json(const EpisodeResult& result, const Mission& mission,
                            const std::string& controller) {
  const EpisodeSummary& s = result.summary;
  nlohmann::json j;
  j["mission"] = mission.name;
  j["source"] = mission.source;
  j["controller"] = controller;
  j["seed"] = mission.seed;
  j["status"] = to_string(s.status);
  j["detail"] = s.detail;
  j["targets_reached"] = s.targets_reached;
  j["targets"] = s.target_count;
  j["collided"] = s.status == EpisodeStatus::collision;
  j["min_clearance_m"] = s.min_clearance;
  j["path_length_m"] = s.path_length;
  j["straight_line_m"] = s.straight_line;
  j["path_ratio"] = s.straight_line > 0 ? s.path_length / s.straight_line : 0.0;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time;
  j["controller_us_per_step"] = s.steps > 0 ? 1e6 * s.controller_seconds / s.steps : 0.0;
  if (!s.controller_note.empty()) j["controller_note"] = s.controller_note;
  return j;
}

void write_episode(const std::filesystem::path& dir, const EpisodeResult& result,
                   const Mission& mission, const std::string& controller) {
  std::filesystem::create_directories(dir);
  sim::write_file_atomically(dir / "trajectory.csv", trajectory_csv(result));
  sim::write_file_atomically(dir / "summary.json",
                             summary_json(result, mission, controller).dump(2) + "\n");
}

}  // namespace auvnav::missions
