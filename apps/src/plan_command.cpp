#include "plan_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <auvnav/missions/scenario.hpp>
#include <auvnav/planners/benchmark.hpp>
#include <auvnav/planners/planner.hpp>
#include <auvnav/sim/files.hpp>

#include "cli_checks.hpp"

namespace auvnav::apps {

using sim::Vec3;

void add_plan_command(CLI::App& app, PlanOptions& o) {
  auto* plan = app.add_subcommand("plan",
                                  "Plan a global path through a mission's targets (OMPL), "
                                  "or benchmark planners with OMPL's tools");
  plan->add_option("missions", o.missions, "Mission file(s), or SUITE.yaml#K for task K of a suite")
      ->required();
  plan->add_option("--planner", o.planner,
                   "RRTConnect, RRT, RRTstar, InformedRRTstar, BITstar, PRMstar")
      ->capture_default_str();
  plan->add_option("--time", o.time, "Planning time per leg, s")
      ->capture_default_str()
      ->check(finite_in(1e-3, 3600.0));
  plan->add_option("--margin", o.margin, "Safety margin around the hull, m")->capture_default_str();
  plan->add_option("--turning-radius", o.turning_radius,
                   "Plan Dubins curves of this radius (m) from the start heading; 0: straight "
                   "segments")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0))
      ->check(CLI::Validator(
          [](std::string& text) {
            const double r = std::stod(text);
            return r == 0 || r >= planners::kMinTurningRadius
                       ? std::string()
                       : "expected 0 (straight segments) or 0.1 to 100 m";
          },
          "0 or 0.1-100"));
  plan->add_option("--attempts", o.attempts,
                   "With --turning-radius: plans drawn, the shortest kept (ompl_los: 8)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  plan->add_option("--seed", o.seed, "Planner seed (default: the mission's; ompl_los: 1)")
      ->check(seed_value());
  plan->add_flag("--benchmark", o.benchmark,
                 "Run several planners with OMPL's Benchmark and write its log");
  plan->add_option("--planners", o.planners, "Planners for --benchmark")->delimiter(',');
  plan->add_option("--runs", o.runs, "Runs per planner and leg for --benchmark")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  plan->add_option("--out", o.out, "Folder for waypoints CSV or the benchmark log")
      ->capture_default_str();
}

namespace {

std::string number(double v) {
  std::ostringstream out;
  out.precision(4);
  out << v;
  return out.str();
}

// Why a leg planned with curves of `radius` is not flyable at it: its straight pieces.
std::string sharp_corners(const planners::PlanResult& r, double radius, const maps::WorldMap& w) {
  const Vec3 size = w.bounds().max - w.bounds().min;
  std::string why =
      " but not flyable at the " + number(radius) +
      " m turning radius (--turning-radius): " + std::to_string(r.straight_pieces) +
      (r.straight_pieces == 1 ? " piece is a straight segment" : " pieces are straight segments") +
      ", turning up to " + number(r.sharpest_turn * 180 / sim::kPi) +
      " deg at once, where no curve of the radius stays inside the " + number(size.x()) + " x " +
      number(size.y()) + " m workspace clear of obstacles";
  if (2 * radius > std::min(size.x(), size.y()))
    why += "; its turning circle, " + number(2 * radius) + " m across, is wider than the workspace";
  return why;
}

}  // namespace

int run_plan_command(const PlanOptions& o) {
  std::filesystem::create_directories(o.out);
  if (o.benchmark) {
    std::vector<missions::Mission> ms;
    for (const std::string& f : o.missions)
      ms.push_back(missions::load_mission_or_task(f));
    std::vector<std::unique_ptr<maps::WorldMap>> worlds;
    std::vector<planners::BenchmarkExperiment> experiments;
    for (const missions::Mission& m : ms) {
      worlds.push_back(std::make_unique<maps::WorldMap>(m.world));
      Vec3 a = m.start.position;
      for (std::size_t i = 0; i < m.targets.size(); ++i) {
        experiments.push_back({planners::benchmark_experiment_name(m.name, i), worlds.back().get(),
                               a, m.targets[i].target.position});
        a = m.targets[i].target.position;
      }
    }
    planners::BenchmarkSettings bs;
    bs.planners = o.planners, bs.time_budget = o.time, bs.runs = o.runs,
    bs.safety_margin = o.margin;
    const std::vector<std::string> logs = planners::run_ompl_benchmark(experiments, bs, o.out);
    std::printf(
        "wrote %zu OMPL benchmark logs to %s (ompl_benchmark_statistics %s/*.log -d planners.db)\n",
        logs.size(), o.out.c_str(), o.out.c_str());
    return 0;
  }
  int failures = 0;
  for (const std::string& file : o.missions) {
    const missions::Mission m = missions::load_mission_or_task(file);
    const maps::WorldMap world(m.world);
    planners::OmplPlannerSettings s;
    s.planner = o.planner;
    s.safety_margin = o.margin;
    s.turning_radius = o.turning_radius;
    s.attempts = o.attempts;
    s.seed = o.seed >= 0 ? static_cast<std::uint64_t>(o.seed) : m.seed;
    auto planner = planners::make_ompl_planner(world, s);
    std::ostringstream csv;
    csv << "leg,index,x_m,y_m,z_m\n";
    Vec3 a = m.start.position;
    double heading = m.start.heading;
    double length = 0, straight = 0, clearance = 1e18, time = 0;
    for (std::size_t i = 0; i < m.targets.size(); ++i) {
      const Vec3 b = m.targets[i].target.position;
      const planners::PlanResult r = planner->plan({a, b, o.time, heading});
      heading = r.end_heading;
      // A path with straight pieces where no curve of the radius fitted reaches the goal but turns
      // sharper than the vehicle can there: not the plan asked for.
      const std::string status =
          std::string(planners::to_string(r.status)) +
          (r.straight_pieces > 0 ? sharp_corners(r, o.turning_radius, world) : std::string());
      std::printf(
          "%s leg %zu: %s, %.1f m (%.2f x straight, %.1f m before simplifying), min clearance %.2f "
          "m, "
          "first solution %.1f ms, planning %.1f ms, simplifying %.1f ms\n",
          m.name.c_str(), i, status.c_str(), r.length, r.length / (b - a).norm(), r.raw_length,
          r.min_clearance, 1e3 * r.first_solution_time, 1e3 * r.planning_time,
          1e3 * r.simplify_time);
      if (!r.ok() || r.straight_pieces > 0) ++failures;
      for (std::size_t k = 0; k < r.waypoints.size(); ++k) {
        csv << i << ',' << k << ',' << r.waypoints[k].x() << ',' << r.waypoints[k].y() << ','
            << r.waypoints[k].z() << '\n';
      }
      length += r.length, straight += (b - a).norm(),
          clearance = std::min(clearance, r.min_clearance);
      time += r.planning_time + r.simplify_time;
      a = b;
    }
    std::string stem = m.name;  // a suite's task is named suite/K
    std::replace(stem.begin(), stem.end(), '/', '-');
    const std::string path = (std::filesystem::path(o.out) / (stem + "-waypoints.csv")).string();
    sim::write_file_atomically(path, csv.str());
    std::printf("%s: %.1f m (%.2f x straight), min clearance %.2f m, %.1f ms; waypoints in %s\n",
                m.name.c_str(), length, length / straight, clearance, 1e3 * time, path.c_str());
  }
  return failures ? 5 : 0;
}

}  // namespace auvnav::apps
