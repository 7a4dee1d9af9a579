#include "output.hpp"

#include <sstream>

namespace auvnav::apps {

std::string trajectory_csv(const TrialResult& result) {
  std::ostringstream out;
  out.precision(9);
  out << "time_s,x_m,y_m,z_m,pitch_rad,yaw_rad,u_m_s,v_m_s,w_m_s,q_rad_s,r_rad_s,thrust_N,"
         "stern_plane_rad,rudder_rad,current_n_m_s,current_e_m_s,current_d_m_s\n";
  for (const TrialSample& s : result.samples) {
    const sim::VehicleState& v = s.state;
    out << v.time << ',' << v.position.x() << ',' << v.position.y() << ',' << v.position.z() << ','
        << v.pitch << ',' << v.yaw;
    for (int i = 0; i < 5; ++i)
      out << ',' << v.velocity[i];
    out << ',' << v.actuators.thrust << ',' << v.actuators.stern_plane << ',' << v.actuators.rudder
        << ',' << s.current.x() << ',' << s.current.y() << ',' << s.current.z() << '\n';
  }
  return out.str();
}

}  // namespace auvnav::apps
