#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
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
        !(s.waypoint_spacing > 0) || !(s.safety_margin >= 0)) {
      throw std::invalid_argument(
          "planner settings: expected 0 < max_flight_path_angle < 1.5 rad, "
          "waypoint_spacing > 0 m, safety_margin >= 0 m");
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
    if (!(r.time_budget > 0) || !r.start.allFinite() || !r.goal.allFinite()) {
      out.status = PlanStatus::invalid_request;
      return out;
    }
    if (!world_.is_valid(r.start, radius)) return fail(out, PlanStatus::invalid_start);
    if (!world_.is_valid(r.goal, radius)) return fail(out, PlanStatus::invalid_goal);

    auto si = make_space_information();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    set(start.get(), r.start);
    set(goal.get(), r.goal);
    pdef->setStartAndGoalStates(start, goal);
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
    ob::PlannerPtr planner = planner_table().at(s_.planner)(si, s_.seed);
    for (const auto& [key, value] : s_.parameters)
      planner->params().setParam(key, value);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // Optimizing planners report solutions through the intermediate-solution callback and add
    // them to the problem only when they return, so "first solution" watches the callback.
    const ob::PlannerTerminationCondition found(
        [&] { return first >= 0 || pdef->hasExactSolution(); });
    const ob::PlannerTerminationCondition ptc =
        s_.stop_at_first_solution ? ob::plannerOrTerminationCondition(
                                        ob::timedPlannerTerminationCondition(r.time_budget), found)
                                  : ob::timedPlannerTerminationCondition(r.time_budget);
    const ob::PlannerStatus status = planner->solve(ptc);
    out.planning_time = std::chrono::duration<double>(Clock::now() - t0).count();
    out.first_solution_time = first >= 0 ? first : out.planning_time;
    if (status != ob::PlannerStatus::EXACT_SOLUTION &&
        status != ob::PlannerStatus::APPROXIMATE_SOLUTION) {
      return fail(out, PlanStatus::no_solution);
    }
    auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Vec3> pts;
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      pts.push_back(to_vec(path->getState(i)));
    out.raw_length = path_length(pts);
    const auto t1 = Clock::now();
    if (s_.simplify) pts = smooth(si, simplify(*si, pts));
    out.waypoints = resample(pts);
    out.simplify_time = std::chrono::duration<double>(Clock::now() - t1).count();
    out.length = path_length(out.waypoints);
    out.min_clearance = clearance_along(out.waypoints);
    out.status =
        status == ob::PlannerStatus::EXACT_SOLUTION ? PlanStatus::exact : PlanStatus::approximate;
    return out;
  }

 private:
  static PlanResult fail(PlanResult& out, PlanStatus s) {
    out.status = s;
    return out;
  }

  // A new space for each plan: its samplers are numbered from the first, so that a plan does not
  // depend on the plans before it.
  ob::SpaceInformationPtr make_space_information() const {
    auto si = std::make_shared<ob::SpaceInformation>(make_space(world_, s_.seed));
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
