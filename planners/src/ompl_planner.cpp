#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <sstream>
#include <stdexcept>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <auvnav/planners/planner.hpp>

#include "ompl_setup.hpp"

namespace auvnav::planners {
namespace {

using namespace detail;
using Clock = std::chrono::steady_clock;

double path_length(const std::vector<Vec3>& p) {
  double len = 0;
  for (std::size_t i = 1; i < p.size(); ++i)
    len += (p[i] - p[i - 1]).norm();
  return len;
}

class OmplPlanner final : public Planner {
 public:
  OmplPlanner(const maps::WorldMap& world, const OmplPlannerSettings& s) : world_(world), s_(s) {
    const auto& table = planner_table();
    if (!table.count(s.planner)) {
      std::string known;
      for (const auto& [n, f] : table)
        known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("unknown planner '" + s.planner + "' (known: " + known + ")");
    }
    if (s.objective != "length" && s.objective != "clearance") {
      throw std::invalid_argument("planner objective '" + s.objective +
                                  "': expected length or clearance");
    }
    if (!(s.max_flight_path_angle > 0 && s.max_flight_path_angle < 1.5) ||
        !(s.waypoint_spacing > 0) || !(s.safety_margin >= 0) || s.attempts < 1) {
      throw std::invalid_argument(
          "planner settings: expected 0 < max_flight_path_angle < 1.5 rad, "
          "waypoint_spacing > 0 m, safety_margin >= 0 m, attempts >= 1");
    }
    if (!(s.turning_radius == 0 ||
          (s.turning_radius >= kMinTurningRadius && s.turning_radius <= kMaxTurningRadius))) {
      std::ostringstream m;
      m << "planner settings: turning_radius = " << s.turning_radius
        << " m: expected 0 (straight segments) or " << kMinTurningRadius << " to "
        << kMaxTurningRadius << " m";
      throw std::invalid_argument(m.str());
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    // Validate the planner's parameters once, now.
    auto si = make_space_information();
    ob::PlannerPtr probe = table.at(s.planner)(si, s.seed);
    for (const auto& [key, value] : s.parameters) {
      if (!probe->params().hasParam(key)) {
        std::string known;
        for (const auto& [n, p] : probe->params().getParams())
          known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("planner " + s.planner + ": unknown parameter '" + key +
                                    "' (known: " + known + ")");
      }
      if (!probe->params().setParam(key, value)) {
        throw std::invalid_argument("planner " + s.planner + ": parameter '" + key + "' = '" +
                                    value + "' was refused");
      }
    }
  }

  PlanResult plan(const PlanRequest& r) override {
    PlanResult out;
    const double radius = planning_radius(s_.safety_margin);
    if (!(r.time_budget > 0) || !r.start.allFinite() || !r.goal.allFinite() ||
        !std::isfinite(r.start_heading)) {
      out.status = PlanStatus::invalid_request;
      return out;
    }
    if (!world_.is_valid(r.start, radius)) return fail(out, PlanStatus::invalid_start);
    if (!world_.is_valid(r.goal, radius)) return fail(out, PlanStatus::invalid_goal);

    if (s_.turning_radius > 0) return plan_curves(r, out);
    ob::SpaceInformationPtr si;
    ob::PlannerStatus status;
    std::vector<Vec3> pts = raw_plan(r, s_.seed, si, status, out);
    if (status != ob::PlannerStatus::EXACT_SOLUTION &&
        status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      return fail(out, PlanStatus::no_solution);
    }
    const auto t1 = Clock::now();
    if (s_.simplify) pts = smooth(si, simplify(*si, pts));
    out.waypoints = resample(pts);
    out.simplify_time = std::chrono::duration<double>(Clock::now() - t1).count();
    out.length = path_length(out.waypoints);
    out.min_clearance = clearance_along(out.waypoints);
    const Vec3 last = out.waypoints.back() - out.waypoints[out.waypoints.size() - 2];
    out.end_heading = std::atan2(last.y(), last.x());
    out.status =
        status == ob::PlannerStatus::EXACT_SOLUTION ? PlanStatus::exact : PlanStatus::approximate;
    return out;
  }

 private:
  // The straight-segment problem solved with `seed`: the solution's points (empty without one),
  // its space in `si`, the planner's status, the times and raw length in `out`.
  std::vector<Vec3> raw_plan(const PlanRequest& r, std::uint64_t seed, ob::SpaceInformationPtr& si,
                             ob::PlannerStatus& status, PlanResult& out) const {
    si = make_space_information(seed);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    set(start.get(), r.start);
    set(goal.get(), r.goal);
    pdef->setStartAndGoalStates(start, goal);
    status = solve(si, pdef, r, seed, out);
    std::vector<Vec3> pts;
    if (status != ob::PlannerStatus::EXACT_SOLUTION &&
        status != ob::PlannerStatus::APPROXIMATE_SOLUTION)
      return pts;
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      pts.push_back(to_vec(path->getState(i)));
    out.raw_length = path_length(pts);
    return pts;
  }

  // Runs the configured planner on the problem within the budget, timing it into `out`.
  ob::PlannerStatus solve(const ob::SpaceInformationPtr& si,
                          const std::shared_ptr<ob::ProblemDefinition>& pdef, const PlanRequest& r,
                          std::uint64_t seed, PlanResult& out) const {
    if (s_.objective == "clearance")
      pdef->setOptimizationObjective(std::make_shared<ob::MaximizeMinClearanceObjective>(si));
    else
      pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    const auto t0 = Clock::now();
    double first = -1;
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost) {
          if (first < 0) first = std::chrono::duration<double>(Clock::now() - t0).count();
        });
    ob::PlannerPtr planner = planner_table().at(s_.planner)(si, seed);
    for (const auto& [key, value] : s_.parameters)
      planner->params().setParam(key, value);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // Optimizing planners report solutions through the intermediate-solution callback and add
    // them to the problem only when they return, so "first solution" watches the callback.
    const ob::PlannerTerminationCondition found(
        [&] { return first >= 0 || pdef->hasExactSolution(); });
    ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(r.time_budget);
    if (s_.stop_at_first_solution) ptc = ob::plannerOrTerminationCondition(ptc, found);
    ob::IterationTerminationCondition iterations(r.iteration_budget);
    if (r.iteration_budget > 0) ptc = ob::plannerOrTerminationCondition(ptc, iterations);
    const ob::PlannerStatus status = planner->solve(ptc);
    out.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
    out.first_solution_time = first >= 0 ? first : out.planning_time;
    return status;
  }

  // The straight-segment plan made flyable by Dubins curves: the shortest of `attempts` pulled
  // polylines; from the start pose, a curve to the farthest point of its first segment that one
  // valid curve reaches (no longer than that stretch plus a turning circle: the vehicle may
  // first have to turn around); then curves from corner to corner, each corner passed along the
  // bisector of its segments. A curve that is not valid is split at its segment's midpoint, up to
  // four times; what is still not valid is flown as the straight segment the plan checked, and
  // counted in straight_pieces (the status stays exact: the path reaches the goal, clear).
  PlanResult plan_curves(const PlanRequest& r, PlanResult out) const {
    std::vector<Vec3> pts;
    double planning = 0, simplifying = 0;
    for (int k = 0; k < s_.attempts; ++k) {
      const std::vector<Vec3> candidate = straight_plan(r, k, out);
      planning += out.planning_time, simplifying += out.simplify_time;
      if (!candidate.empty() && (pts.empty() || path_length(candidate) < path_length(pts)))
        pts = candidate;
    }
    out.planning_time = planning;
    if (pts.empty()) return fail(out, PlanStatus::no_solution);
    const auto t1 = Clock::now();
    auto space = std::make_shared<DubinsDepthSpace>(world_.bounds(), s_.turning_radius);
    space->setLongestValidSegmentFraction(world_.resolution() / space->getMaximumExtent());
    auto curves = std::make_shared<ob::SpaceInformation>(space);
    configure(curves, world_, planning_radius(s_.safety_margin), s_.max_flight_path_angle,
              dubins_geometry());
    // From the start pose: the farthest sample of the first segment that one curve reaches (the
    // vehicle may first have to turn around); from there, corner to corner.
    std::vector<Pose> corners = poses_along(pts, /*corners_only=*/true);
    std::vector<Pose> first = poses_along({pts[0], pts[1]}, false);
    first.front().heading = r.start_heading;
    out.waypoints.push_back(pts.front());
    Pose at = first.front();
    for (std::size_t j = first.size() - 1; j > 0; --j) {
      const double budget = first[j].along + 2 * sim::kPi * s_.turning_radius;
      if (curve_to(*curves, at, first[j], budget, out.waypoints)) {
        at = first[j];
        break;
      }
    }
    for (std::size_t k = 1; k < corners.size(); ++k) {
      if ((corners[k].position - at.position).norm() < 1e-9) continue;  // reached already
      fly_to(*curves, at, corners[k], 0, out);
      at = corners[k];
    }
    out.end_heading = corners.back().heading;
    out.simplify_time = simplifying + std::chrono::duration<double>(Clock::now() - t1).count();
    out.length = path_length(out.waypoints);
    out.min_clearance = clearance_along(out.waypoints);
    out.status = PlanStatus::exact;
    return out;
  }

  struct Pose {
    Vec3 position;
    double heading = 0;  // rad
    double along = 0;    // m along the polyline
  };

  // The polyline every metre or so (or its corners only), with headings: segment directions,
  // bisectors at corners.
  static std::vector<Pose> poses_along(const std::vector<Vec3>& pts, bool corners_only) {
    const auto yaw_of = [](const Vec3& d) { return std::atan2(d.y(), d.x()); };
    std::vector<Pose> out{{pts.front(), yaw_of(pts[1] - pts[0]), 0.0}};
    for (std::size_t k = 1; k < pts.size(); ++k) {
      const Vec3 d = pts[k] - pts[k - 1];
      const int n = corners_only ? 1 : std::max(1, static_cast<int>(std::ceil(d.norm())));
      for (int i = 1; i <= n; ++i)
        out.push_back({pts[k - 1] + d * (static_cast<double>(i) / n), yaw_of(d),
                       out.back().along + d.norm() / n});
      if (k + 1 < pts.size()) {
        const Vec3 e = pts[k + 1] - pts[k];
        const Vec3 bisector =
            Vec3(d.x(), d.y(), 0).normalized() + Vec3(e.x(), e.y(), 0).normalized();
        if (bisector.norm() > 1e-6) out.back().heading = yaw_of(bisector);
      }
    }
    return out;
  }

  // Appends the curve from a to b, or those of its halves (split at the segment's midpoint, up
  // to four times), or b itself: the straight segment, as the plan checked it, counted in
  // `out.straight_pieces` with its turns at a and b in `out.sharpest_turn`.
  void fly_to(const ob::SpaceInformation& curves, const Pose& a, const Pose& b, int depth,
              PlanResult& out) const {
    if (curve_to(curves, a, b, 1e18, out.waypoints)) return;
    if (depth < 4 && (b.position - a.position).norm() > 2.0) {
      const Vec3 d = b.position - a.position;
      const Pose mid{a.position + 0.5 * d, std::atan2(d.y(), d.x()), 0.5 * (a.along + b.along)};
      fly_to(curves, a, mid, depth + 1, out);
      fly_to(curves, mid, b, depth + 1, out);
      return;
    }
    out.waypoints.push_back(b.position);
    ++out.straight_pieces;
    const Vec3 d = b.position - a.position;
    const auto turn = [](double from, double to) {
      return std::abs(std::remainder(to - from, 2 * sim::kPi));
    };
    if (std::hypot(d.x(), d.y()) > 1e-9) {
      const double along = std::atan2(d.y(), d.x());
      out.sharpest_turn =
          std::max({out.sharpest_turn, turn(a.heading, along), turn(along, b.heading)});
    }
  }

  // Appends the points (a metre apart) of the Dubins curve from a to b if it is valid and no
  // longer than `budget`.
  bool curve_to(const ob::SpaceInformation& curves, const Pose& a, const Pose& b, double budget,
                std::vector<Vec3>& points) const {
    ob::ScopedState<> sa(curves.getStateSpace()), sb(curves.getStateSpace());
    set_dubins(sa.get(), a.position, a.heading);
    set_dubins(sb.get(), b.position, b.heading);
    const double length = dubins_horizontal(*curves.getStateSpace(), sa.get(), sb.get());
    if (length > budget || !curves.checkMotion(sa.get(), sb.get())) return false;
    const int n = std::max(1, static_cast<int>(std::ceil(length)));
    ob::ScopedState<> p(curves.getStateSpace());
    for (int i = 1; i <= n; ++i) {
      curves.getStateSpace()->interpolate(sa.get(), sb.get(), static_cast<double>(i) / n, p.get());
      points.push_back(dubins_position(p.get()));
    }
    return true;
  }

  // Attempt k of a straight-segment plan (seed k of the settings' seed), string-pulled; empty
  // without an exact solution. Its times and raw length go to `out`.
  std::vector<Vec3> straight_plan(const PlanRequest& r, int k, PlanResult& out) const {
    const std::uint64_t seed =
        k == 0 ? s_.seed : sim::mix_seed(s_.seed, static_cast<std::uint64_t>(k));
    ob::SpaceInformationPtr si;
    ob::PlannerStatus status;
    out.simplify_time = 0;
    std::vector<Vec3> pts = raw_plan(r, seed, si, status, out);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) return {};
    const auto t1 = Clock::now();
    pts = simplify(*si, pts);
    out.simplify_time = std::chrono::duration<double>(Clock::now() - t1).count();
    return pts;
  }

  static PlanResult fail(PlanResult& out, PlanStatus s) {
    out.status = s;
    return out;
  }

  // A new space for each plan: its samplers are numbered from the first, so that a plan does not
  // depend on the plans before it.
  ob::SpaceInformationPtr make_space_information() const { return make_space_information(s_.seed); }
  ob::SpaceInformationPtr make_space_information(std::uint64_t seed) const {
    auto si = std::make_shared<ob::SpaceInformation>(make_space(world_, seed));
    configure(si, world_, planning_radius(s_.safety_margin), s_.max_flight_path_angle);
    return si;
  }

  bool motion_ok(const ob::SpaceInformation& si, const Vec3& a, const Vec3& b) const {
    ob::ScopedState<> sa(si.getStateSpace()), sb(si.getStateSpace());
    set(sa.get(), a);
    set(sb.get(), b);
    return si.checkMotion(sa.get(), sb.get());
  }

  // Deterministic string pulling (OMPL's shortcutPath draws from an unseeded generator): the
  // path is densified to about a cell per metre, then from each kept point the farthest point
  // still in straight view is kept, twice over.
  std::vector<Vec3> simplify(const ob::SpaceInformation& si, const std::vector<Vec3>& pts) const {
    std::vector<Vec3> path = pts;
    for (int pass = 0; pass < 2 && path.size() > 2; ++pass) {
      std::vector<Vec3> dense{path.front()};
      for (std::size_t i = 1; i < path.size(); ++i) {
        const Vec3 d = path[i] - path[i - 1];
        const int n = std::max(1, static_cast<int>(std::ceil(d.norm())));
        for (int k = 1; k <= n; ++k)
          dense.push_back(path[i - 1] + d * (static_cast<double>(k) / n));
      }
      std::vector<Vec3> out{dense.front()};
      std::size_t i = 0;
      while (i + 1 < dense.size()) {
        std::size_t j = i + 1;
        while (j + 1 < dense.size() && motion_ok(si, dense[i], dense[j + 1]))
          ++j;
        out.push_back(dense[j]);
        i = j;
      }
      path = out;
    }
    return path;
  }

  // Rounds the corners left by string pulling with OMPL's B-spline smoothing, which keeps a change
  // only where every new state and motion is valid (our pitch-limited validator included) and
  // draws nothing at random.
  std::vector<Vec3> smooth(const ob::SpaceInformationPtr& si, const std::vector<Vec3>& pts) const {
    if (pts.size() < 3) return pts;
    og::PathGeometric path(si);
    for (const Vec3& p : pts) {
      ob::ScopedState<> st(si->getStateSpace());
      set(st.get(), p);
      path.append(st.get());
    }
    og::PathSimplifier(si).smoothBSpline(path, 3);
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      out.push_back(to_vec(path.getState(i)));
    return path.check() ? out : pts;
  }

  std::vector<Vec3> resample(const std::vector<Vec3>& pts) const {
    std::vector<Vec3> out{pts.front()};
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Vec3 d = pts[i] - pts[i - 1];
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / s_.waypoint_spacing)));
      for (int k = 1; k <= n; ++k)
        out.push_back(pts[i - 1] + d * (static_cast<double>(k) / n));
    }
    return out;
  }

  double clearance_along(const std::vector<Vec3>& pts) const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 1; i < pts.size(); ++i) {
      const Vec3 d = pts[i] - pts[i - 1];
      const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / world_.resolution())));
      for (int k = 0; k <= n; ++k)
        best =
            std::min(best, world_.static_clearance(pts[i - 1] + d * (static_cast<double>(k) / n)));
    }
    return best;
  }

  const maps::WorldMap& world_;
  OmplPlannerSettings s_;
};

}  // namespace

const char* to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::exact:
      return "exact";
    case PlanStatus::approximate:
      return "approximate";
    case PlanStatus::no_solution:
      return "no_solution";
    case PlanStatus::invalid_start:
      return "invalid_start";
    case PlanStatus::invalid_goal:
      return "invalid_goal";
    case PlanStatus::invalid_request:
      return "invalid_request";
  }
  return "unknown";
}

std::string ompl_version() {
  return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
         std::to_string(OMPL_PATCH_VERSION);
}

double planning_radius(double safety_margin) {
  return 0.8 + safety_margin;
}

std::vector<std::string> ompl_planner_names() {
  std::vector<std::string> out;
  for (const auto& [n, f] : planner_table())
    out.push_back(n);
  return out;
}

std::unique_ptr<Planner> make_ompl_planner(const maps::WorldMap& world,
                                           const OmplPlannerSettings& s) {
  return std::make_unique<OmplPlanner>(world, s);
}

}  // namespace auvnav::planners
