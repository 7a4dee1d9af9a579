#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>

#include <auvnav/missions/results.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::missions {

std::string trajectory_csv(const EpisodeResult& result) {
  std::ostringstream out;
  out.precision(9);
  out << "time_s,x_m,y_m,z_m,pitch_rad,yaw_rad,u_m_s,v_m_s,w_m_s,q_rad_s,r_rad_s,thrust_N,"
         "stern_plane_rad,rudder_rad,requested_thrust_N,requested_stern_plane_rad,"
         "requested_rudder_rad,clearance_m,target";
  const std::size_t beams = static_cast<std::size_t>(result.sonar_beams);
  if (result.sonar_ranges.size() != beams * result.trajectory.size())
    throw std::invalid_argument("trajectory_csv: " + std::to_string(result.sonar_ranges.size()) +
                                " sonar ranges for " + std::to_string(result.trajectory.size()) +
                                " steps of " + std::to_string(beams) + " beams");
  for (std::size_t i = 0; i < beams; ++i)
    out << ",sonar_" << i;
  out << '\n';
  auto row = [&](const sim::VehicleState& v, const sim::ActuatorCommand& req, double clearance,
                 int target) {
    out << v.time << ',' << v.position.x() << ',' << v.position.y() << ',' << v.position.z() << ','
        << v.pitch << ',' << v.yaw;
    for (int i = 0; i < 5; ++i)
      out << ',' << v.velocity[i];
    out << ',' << v.actuators.thrust << ',' << v.actuators.stern_plane << ',' << v.actuators.rudder
        << ',' << req.thrust << ',' << req.stern_plane << ',' << req.rudder << ',' << clearance
        << ',' << target;
  };
  char text[32];
  for (std::size_t k = 0; k < result.trajectory.size(); ++k) {
    const StepRecord& r = result.trajectory[k];
    row(r.state, r.requested, r.clearance, r.target);
    // The shortest text that reads back as the same float.
    for (std::size_t i = 0; i < beams; ++i) {
      const auto end = std::to_chars(text, text + sizeof text, result.sonar_ranges[k * beams + i]);
      out << ',';
      out.write(text, end.ptr - text);
    }
    out << '\n';
  }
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
