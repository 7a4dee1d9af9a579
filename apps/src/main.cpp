// The auvnav command line.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fcl/config.h>
#include <torch/version.h>

#include <auvnav/learning/training/training.hpp>
#include <auvnav/planners/planner.hpp>

#include "cli_checks.hpp"
#include "compare_command.hpp"
#include "controllers_command.hpp"
#include "dataset_commands.hpp"
#include "learning_commands.hpp"
#include "map_commands.hpp"
#include "output.hpp"
#include "plan_command.hpp"
#include "process_group.hpp"
#include "report_command.hpp"
#include "run_command.hpp"
#include "sweep_command.hpp"
#include "trials.hpp"

namespace {

using auvnav::apps::TrialKind;
using auvnav::apps::TrialOptions;

template <int N>
Eigen::Matrix<double, N, 1> to_vector(const std::vector<double>& v) {
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i)
    out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

void add_trial_command(CLI::App& app, TrialOptions& o, std::string& out_dir,
                       std::vector<double>& current, std::vector<double>& current_sigma,
                       std::vector<double>& disturbance) {
  auto* trial = app.add_subcommand("trial",
                                   "Fly a manoeuvring trial (turning circle, zig-zag, dive) "
                                   "and write its trajectory");
  const std::map<std::string, TrialKind> kinds{
      {"turn", TrialKind::turn}, {"zigzag", TrialKind::zigzag}, {"dive", TrialKind::dive}};
  trial->add_option("kind", o.kind, "turn | zigzag | dive")
      ->required()
      ->transform(CLI::CheckedTransformer(kinds, CLI::ignore_case));
  trial->add_option("--thrust", o.thrust, "Propeller thrust, N (the vehicle allows 3 to 6)")
      ->capture_default_str();
  trial
      ->add_option("--fin-angle", o.fin_angle_deg,
                   "Rudder (turn, zigzag) or stern plane (dive) angle, degrees")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 30.0));
  trial->add_option("--duration", o.duration, "Seconds of manoeuvre after a 20 s run-in")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  trial->add_option("--current", current, "Mean ocean current N,E,D in m/s")
      ->expected(3)
      ->delimiter(',');
  trial
      ->add_option("--current-sigma", current_sigma,
                   "Gauss-Markov current variation N,E,D in m/s (60 s correlation)")
      ->expected(3)
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  trial
      ->add_option("--disturbance", disturbance,
                   "Std of Gaussian body disturbances X,Y,Z,M,N in N and N m")
      ->expected(5)
      ->delimiter(',')
      ->check(CLI::NonNegativeNumber);
  trial->add_flag("--neutral", o.neutrally_buoyant, "Trim the vehicle to neutral buoyancy (W = B)");
  trial->add_flag("!--no-depth-hold", o.hold_depth,
                  "Leave the stern plane at zero in turn and zigzag");
  trial->add_option("--seed", o.seed, "Seed for currents and disturbances")
      ->capture_default_str()
      ->check(auvnav::apps::seed_value());
  trial->add_option("--out", out_dir, "Folder for trajectory.csv and summary.json")
      ->capture_default_str();
}

int run_trial_command(TrialOptions o, const std::string& out_dir,
                      const std::vector<double>& current, const std::vector<double>& current_sigma,
                      const std::vector<double>& disturbance) {
  if (!current.empty()) o.ocean.current_mean = to_vector<3>(current);
  if (!current_sigma.empty()) o.ocean.current_sigma = to_vector<3>(current_sigma);
  if (!disturbance.empty()) o.ocean.disturbance_sigma = to_vector<5>(disturbance);
  const auvnav::apps::TrialResult result = auvnav::apps::run_trial(o);

  std::filesystem::create_directories(out_dir);
  const std::filesystem::path dir(out_dir);
  auvnav::apps::write_file_atomically(dir / "trajectory.csv", auvnav::apps::trajectory_csv(result));
  auvnav::apps::write_file_atomically(dir / "summary.json", result.summary.dump(2) + "\n");

  std::cout << "auvnav trial " << result.summary["trial"].get<std::string>() << "\n";
  for (const auto& [key, value] : result.summary.items()) {
    if (value.is_number_float()) {
      std::printf("  %-22s %.3f\n", key.c_str(), value.get<double>());
    } else {
      std::printf("  %-22s %s\n", key.c_str(), value.dump().c_str());
    }
  }
  std::fflush(stdout);
  std::cout << "wrote " << (dir / "trajectory.csv").string() << " (" << result.samples.size()
            << " rows) and " << (dir / "summary.json").string() << "\n";
  return result.status == auvnav::sim::StepStatus::ok ? 0 : 3;
}

void print_version() {
  std::cout << "auvnav 0.1.0\n"
            << "  Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.'
            << EIGEN_MINOR_VERSION << "\n  OctoMap " << AUVNAV_OCTOMAP_VERSION << "\n  FCL "
            << FCL_VERSION << "\n  OMPL " << auvnav::planners::ompl_version() << "\n  LibTorch "
            << TORCH_VERSION << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  const auvnav::apps::ProcessGroup group(argc, argv);  // MPI ranks under mpirun, else one
  CLI::App app{
      "auvnav: AUV navigation, classical planners and learned controllers on one simulator"};
  app.require_subcommand(1);
  TrialOptions trial_options;
  std::string out_dir = "out/trial";
  std::vector<double> current, current_sigma, disturbance;
  add_trial_command(app, trial_options, out_dir, current, current_sigma, disturbance);
  auvnav::apps::RunOptions run_options;
  auvnav::apps::add_run_command(app, run_options);
  auvnav::apps::ControllersOptions controllers_options;
  auvnav::apps::add_controllers_command(app, controllers_options);
  auvnav::apps::CompareOptions compare_options;
  auvnav::apps::add_compare_command(app, compare_options);
  auvnav::apps::MergeOptions merge_options;
  auvnav::apps::add_merge_command(app, merge_options);
  std::string plot_dir;
  auvnav::apps::add_plot_command(app, plot_dir);
  auvnav::apps::ReportOptions report_options;
  auvnav::apps::add_report_command(app, report_options);
  auvnav::apps::PlanOptions plan_options;
  auvnav::apps::add_plan_command(app, plan_options);
  auvnav::apps::TrainOptions train_options;
  auvnav::apps::EvaluateOptions evaluate_options;
  auvnav::apps::TrainOfflineOptions offline_options;
  auvnav::apps::ExportOptions export_options;
  auvnav::apps::add_learning_commands(app, train_options, offline_options, export_options,
                                      evaluate_options);
  auvnav::apps::CollectOptions collect_options;
  auvnav::apps::DatasetOptions dataset_options;
  auvnav::apps::add_dataset_commands(app, collect_options, dataset_options);
  auvnav::apps::SweepOptions sweep_options;
  auvnav::apps::add_sweep_command(app, sweep_options);
  auvnav::apps::MapOptions map_options;
  auvnav::apps::add_map_commands(app, map_options);
  auto* version = app.add_subcommand("version", "Print the versions of auvnav and its libraries");
  CLI11_PARSE(app, argc, argv);

  try {
    if (version->parsed()) {
      print_version();
      return 0;
    }
    if (app.got_subcommand("run")) return auvnav::apps::run_mission_command(run_options);
    if (app.got_subcommand("controllers"))
      return auvnav::apps::run_controllers_command(controllers_options);
    if (app.got_subcommand("plan")) return auvnav::apps::run_plan_command(plan_options);
    if (app.got_subcommand("plot")) return auvnav::apps::run_plot_command(plot_dir);
    if (app.got_subcommand("report")) return auvnav::apps::run_report_command(report_options);
    if (const int rc = auvnav::apps::run_map_commands(app, map_options); rc >= 0) return rc;
    auvnav::learning::keep_freed_memory_for_reuse();
    std::string command_line;
    for (int i = 0; i < argc; ++i)
      command_line += (i ? " " : "") + std::string(argv[i]);
    if (app.got_subcommand("compare"))
      return auvnav::apps::run_compare_command(compare_options, command_line, group);
    if (app.got_subcommand("compare-merge"))
      return auvnav::apps::run_merge_command(merge_options, command_line);
    if (app.got_subcommand("sweep"))
      return auvnav::apps::run_sweep_command(sweep_options, command_line, group);
    if (app.got_subcommand("train-sac"))
      return auvnav::apps::run_train_sac(train_options, command_line);
    if (const int rc = auvnav::apps::run_dataset_commands(app, collect_options, dataset_options,
                                                          command_line, group);
        rc >= 0)
      return rc;
    if (auvnav::apps::got_offline_command(app))
      return auvnav::apps::run_train_offline(app, offline_options, command_line);
    if (app.got_subcommand("export")) return auvnav::apps::run_export(export_options);
    if (app.got_subcommand("evaluate")) return auvnav::apps::run_evaluate(evaluate_options);
    return run_trial_command(trial_options, out_dir, current, current_sigma, disturbance);
  } catch (const std::exception& e) {
    std::cerr << "auvnav: " << e.what() << "\n";
    return 1;
  }
}
