// `auvnav plan`: a global path through a mission's targets, and OMPL benchmark logs.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace auvnav::apps {

struct PlanOptions {
  std::vector<std::string> missions;
  std::string planner = "RRTConnect";
  std::vector<std::string> planners{"RRTConnect", "RRTstar", "InformedRRTstar", "BITstar",
                                    "PRMstar"};
  double time = 1.0;
  double margin = 1.0;
  double turning_radius = 0.0;
  int attempts = 1;
  long long seed = -1;  // -1: the mission's
  bool benchmark = false;
  int runs = 20;
  std::string out = "out/plan";
};

void add_plan_command(CLI::App& app, PlanOptions& options);
int run_plan_command(const PlanOptions& options);

}  // namespace auvnav::apps
