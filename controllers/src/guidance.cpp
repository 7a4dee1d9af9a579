#include <algorithm>
#include <cmath>

#include <auvnav/controllers/guidance.hpp>

namespace auvnav::controllers {

double sideslip(const sim::VehicleState& s) {
  return std::atan2(s.v(), std::hypot(s.u(), s.w()));
}

LosAngles los_angles(const sim::VehicleState& s, const Vec3& point) {
  const Vec3 d = point - s.position;
  LosAngles a;
  a.horizontal_distance = std::hypot(d.x(), d.y());
  a.distance = d.norm();
  a.bearing = std::atan2(d.y(), d.x());
  a.heading = sim::wrap_angle(a.bearing - sideslip(s));
  a.elevation = -std::atan2(d.z(), a.horizontal_distance);
  return a;
}

Vec3 SteepTargetGuard::aim(const sim::VehicleState& s, const Vec3& goal) {
  const Vec3 d = goal - s.position;
  const double horizontal = std::hypot(d.x(), d.y());
  const double slope = std::abs(d.z()) / std::max(horizontal, 1e-6);
  // Hysteresis: start spiralling above 95 % of the pitch limit, stop below 75 %.
  if (!spiralling_ && slope > std::tan(0.95 * max_pitch_) && std::abs(d.z()) > 1.0) {
    spiralling_ = true;
    const double bearing = std::atan2(d.y(), d.x());
    side_ = sim::wrap_angle(s.yaw - bearing) >= 0 ? 1.0 : -1.0;  // spiral the way the hull turns
  } else if (spiralling_ && slope < std::tan(0.75 * max_pitch_)) {
    spiralling_ = false;
  }
  if (!spiralling_) return goal;
  // 120 degrees off the bearing: a turn that widens, climbing or diving at the limit.
  const double heading = std::atan2(d.y(), d.x()) + side_ * 2.0944;
  const double run = 10.0;
  return s.position + Vec3(run * std::cos(heading), run * std::sin(heading),
                           std::copysign(run * std::tan(max_pitch_), d.z()));
}

LosAngles los_angles(const sim::VehicleState& s, const Vec3& point, const Vec3& ground_velocity) {
  LosAngles a = los_angles(s, point);
  if (std::hypot(ground_velocity.x(), ground_velocity.y()) > 0.3) {
    const double drift =
        sim::wrap_angle(std::atan2(ground_velocity.y(), ground_velocity.x()) - s.yaw);
    a.heading = sim::wrap_angle(a.bearing - drift);
  }
  return a;
}

Vec3 OrbitGuard::aim(const sim::VehicleState& s, const Vec3& goal) {
  const Vec3 d = goal - s.position;
  const double horizontal = std::hypot(d.x(), d.y());
  const double off_bow = std::abs(sim::wrap_angle(std::atan2(d.y(), d.x()) - s.yaw));
  if (!extending_ && horizontal < diameter_ && off_bow > 1.2)
    extending_ = true;
  else if (extending_ && horizontal > 1.6 * diameter_)
    extending_ = false;
  if (!extending_) return goal;
  return {s.position.x() + 10.0 * std::cos(s.yaw), s.position.y() + 10.0 * std::sin(s.yaw),
          goal.z()};
}

double pid(const PidGains& g, PidState& state, double error, double rate, double dt) {
  if (g.ki > 0) {
    state.integral += error * dt;
    const double cap = g.integral_limit / g.ki;
    state.integral = std::clamp(state.integral, -cap, cap);
  }
  return g.kp * error + g.ki * state.integral - g.kd * rate;
}

PathFollowing follow_path(const std::vector<Vec3>& path, std::size_t& segment,
                          std::size_t last_segment, const Vec3& position, double lookahead) {
  PathFollowing out;
  if (path.size() < 2) {
    out.aim = path.empty() ? position : path.front();
    out.cross_track = (out.aim - position).norm();
    out.at_end = true;
    return out;
  }
  last_segment = std::min(last_segment, path.size() - 2);
  segment = std::min(segment, last_segment);
  // Along-track distance of the projection on the segment; past its end, the next segment.
  double along = 0.0;
  for (;;) {
    const Vec3 d = path[segment + 1] - path[segment];
    const double len = d.norm();
    along = len > 1e-9 ? (position - path[segment]).dot(d) / len : len;
    if (along < len || segment == last_segment) {
      along = std::clamp(along, 0.0, len);
      const Vec3 q = len > 1e-9 ? Vec3(path[segment] + along / len * d) : path[segment];
      out.cross_track = (position - q).norm();
      break;
    }
    ++segment;
  }
  // Walk `lookahead` metres along the path from the projection.
  double left = lookahead;
  std::size_t i = segment;
  Vec3 from = path[i] + along * (path[i + 1] - path[i]).normalized();
  if ((path[i + 1] - path[i]).norm() <= 1e-9) from = path[i];
  for (;;) {
    const double rest = (path[i + 1] - from).norm();
    if (left <= rest) {
      out.aim = from + left * (path[i + 1] - from) / std::max(rest, 1e-12);
      return out;
    }
    left -= rest;
    from = path[i + 1];
    if (i == last_segment) {
      out.aim = path[i + 1];
      out.at_end = true;
      return out;
    }
    ++i;
  }
}

Vec3 apf_force(const Vec3& p, const Vec3& goal, const std::vector<FieldObstacle>& obstacles,
               const ApfSettings& f) {
  const Vec3 to_goal = goal - p;
  const double d_goal = to_goal.norm();
  const Vec3 goal_dir = d_goal > 1e-9 ? Vec3(to_goal / d_goal) : Vec3::Zero();
  Vec3 force = f.attraction * goal_dir;
  for (const FieldObstacle& o : obstacles) {
    const double rho = o.influence > 0 ? o.influence : f.influence;
    Vec3 n;
    double d;  // to the surface
    if (o.shape) {
      d = maps::signed_distance(*o.shape, p) - o.inflation;
      const Vec3 away = p - maps::nearest_surface_point(*o.shape, p);
      if (d >= rho || away.norm() < 1e-9) continue;
      n = (d + o.inflation >= 0 ? 1.0 : -1.0) * away.normalized();  // outward, inside too
    } else {
      const Vec3 away = p - o.center;
      const double centre_distance = away.norm();
      d = centre_distance - o.radius;
      if (d >= rho || centre_distance < 1e-9) continue;
      n = away / centre_distance;
    }
    const double dd = std::max(d, 0.0) + 0.1;
    const double excess = 1.0 / dd - 1.0 / rho;
    const double goal_scale = std::pow(std::min(d_goal / rho, 1.0), f.goal_exponent);
    const double push = f.repulsion * o.radius * excess / (dd * dd) * goal_scale;
    force += push * n;
    // Tangential part: the goal direction with its component along n removed points around the
    // obstacle on the goal's side; when the goal is straight behind, turn to starboard-down.
    Vec3 tangent = goal_dir - goal_dir.dot(n) * n;
    if (tangent.norm() < 1e-3) tangent = n.cross(Vec3::UnitZ());
    if (tangent.norm() < 1e-3) tangent = n.cross(Vec3::UnitX());
    force += f.vortex * push * tangent.normalized();
  }
  return force;
}

std::vector<Vec3> apf_local_path(const Vec3& start, const Vec3& initial_direction, const Vec3& goal,
                                 const std::vector<FieldObstacle>& obstacles,
                                 const ApfSettings& field, const PathSettings& path) {
  std::vector<Vec3> out{start};
  std::vector<FieldObstacle> predicted = obstacles;
  Vec3 dir = initial_direction.norm() > 1e-9 ? Vec3(initial_direction.normalized()) : Vec3::UnitX();
  const double max_vertical = std::sin(path.max_climb);
  Vec3 p = start;
  for (int k = 1; k < path.points; ++k) {
    const double t = k * path.step / path.speed;
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      predicted[i].center = obstacles[i].center + obstacles[i].velocity * t;
    }
    const Vec3 f = apf_force(p, goal, predicted, field);
    if (f.norm() < 1e-9) break;
    dir = (path.smoothing * dir + (1.0 - path.smoothing) * f.normalized()).normalized();
    // Keep the flight-path angle within the vehicle's climb limit.
    const double h = std::hypot(dir.x(), dir.y());
    if (std::abs(dir.z()) > max_vertical && h > 1e-9) {
      const double scale = std::sqrt(1.0 - max_vertical * max_vertical) / h;
      dir = Vec3(dir.x() * scale, dir.y() * scale, std::copysign(max_vertical, dir.z()));
    }
    const double remaining = (goal - p).norm();
    p += std::min(path.step, remaining) * dir;
    out.push_back(p);
    if (remaining <= path.step) break;
  }
  return out;
}

}  // namespace auvnav::controllers
