// Global planning on the static world map behind one small interface. Expected outcomes ("no
// path in time", "goal in collision") are statuses, never exceptions; misuse (an unknown planner
// or parameter) is an exception at construction.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <auvnav/maps/world_map.hpp>

namespace auvnav::planners {

using sim::Vec3;

enum class PlanStatus {
  exact,            // a path that reaches the goal
  approximate,      // the closest the planner got (the path does not reach the goal)
  no_solution,      // nothing found within the time budget
  invalid_start,    // the start is in collision or outside the bounds
  invalid_goal,     // the goal is in collision or outside the bounds
  invalid_request,  // e.g. a time budget that is not positive
};
const char* to_string(PlanStatus s);

struct PlanRequest {
  Vec3 start = Vec3::Zero();
  Vec3 goal = Vec3::Zero();
  double time_budget = 1.0;    // s of planning (simplification not included)
  double start_heading = 0.0;  // rad; used when the planner plans curves (turning_radius > 0)
  // > 0: the planner also stops after this many of its termination checks (about one an
  // iteration). Within a time budget the clock never reaches, the plan is the same on any
  // machine and under any load.
  unsigned iteration_budget = 0;
};

struct PlanResult {
  PlanStatus status = PlanStatus::no_solution;
  std::vector<Vec3> waypoints;     // start first, goal last, spaced for the vehicle
  double first_solution_time = 0;  // s until the planner had a solution
  double planning_time = 0;        // s in the planner
  double simplify_time = 0;        // s shortcutting and smoothing
  double length = 0;               // m of the final path
  double raw_length = 0;           // m before simplification
  double min_clearance = 0;        // m, sampled along the final path
  double end_heading = 0;          // rad, of the path's last piece (the next leg's start heading)
  // With a turning radius: the pieces flown as the straight segments the plan checked because no
  // valid Dubins curve of the radius joins their ends (it would leave the bounds or meet an
  // obstacle), so the path turns sharper than the radius at their ends. 0: curves throughout.
  int straight_pieces = 0;
  double sharpest_turn = 0;  // rad: the largest change of heading at once at their ends
  bool ok() const { return status == PlanStatus::exact; }
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual PlanResult plan(const PlanRequest& request) = 0;
};

// Dubins curves tighter than this are no vehicle's and break OMPL's Dubins space (an assertion
// aborts the process at about 1e-8 m); wider ones than the max are straight lines in any
// workspace.
inline constexpr double kMinTurningRadius = 0.1;   // m
inline constexpr double kMaxTurningRadius = 1000;  // m

struct OmplPlannerSettings {
  std::string planner =
      "RRTConnect";  // RRTConnect, RRT, RRTstar, InformedRRTstar, BITstar, PRMstar
  std::map<std::string, std::string> parameters;  // OMPL's own planner parameters (range, ...)
  double safety_margin = 1.0;           // m of water kept around the hull (a 0.8 m sphere) as well
  double max_flight_path_angle = 0.65;  // rad: no segment climbs or dives steeper (pitch limit 0.7)
  double waypoint_spacing = 3.0;        // m between waypoints of the final path
  // > 0: plan Dubins curves of this radius in plan view, with depth changing linearly along them
  // (OMPL's DubinsStateSpace x R), from the request's start heading to any heading at the goal,
  // so that the path is one the vehicle can turn along. 0: straight segments in R^3.
  double turning_radius = 0.0;  // m: 0, or kMinTurningRadius to kMaxTurningRadius
  // With turning_radius > 0: plans drawn with seeds seed, mix_seed(seed, 1), ...; the shortest
  // after string pulling is made flyable (one RRTConnect plan's detours persist in its pulling).
  int attempts = 1;
  bool simplify = true;                 // shortcut and smooth the planner's path
  std::string objective = "length";     // length | clearance (maximize the minimum clearance)
  std::uint64_t seed = 1;               // OMPL's random seed (planners are randomized)
  bool stop_at_first_solution = false;  // optimizing planners otherwise use the whole budget
};

// Throws std::invalid_argument for an unknown planner, parameter or objective, naming it and
// listing what is known.
std::unique_ptr<Planner> make_ompl_planner(const maps::WorldMap& world,
                                           const OmplPlannerSettings& s);
std::vector<std::string> ompl_planner_names();
std::string ompl_version();  // of the OMPL this was built with

// The radius of the ball standing for the vehicle when planning: half its length plus a margin.
double planning_radius(double safety_margin);

}  // namespace auvnav::planners
