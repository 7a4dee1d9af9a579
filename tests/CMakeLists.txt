find_package(GTest REQUIRED)
include(GoogleTest)

# auvnav_test(name source... LIBS ...): one gtest binary, its tests registered with CTest.
function(auvnav_test name)
  cmake_parse_arguments(T "" "" "LIBS" ${ARGN})
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  auvnav_set_warnings(${name})
  # One BLAS thread: small LibTorch ops on a busy second core are much slower with more.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                       ENVIRONMENT "OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=1")
endfunction()

auvnav_test(test_remus100_physics test_remus100_physics.cpp LIBS auvnav::sim)
auvnav_test(test_ocean_determinism test_ocean_determinism.cpp LIBS auvnav::sim)
auvnav_test(test_files test_files.cpp LIBS auvnav::sim)
auvnav_test(test_maps_geometry test_maps_geometry.cpp LIBS auvnav::maps)
auvnav_test(test_maps_octree_io test_maps_octree_io.cpp LIBS auvnav::maps)
auvnav_test(test_world_map test_world_map.cpp LIBS auvnav::maps fcl)
auvnav_test(test_sonar test_sonar.cpp LIBS auvnav::maps)
auvnav_test(test_guidance test_guidance.cpp LIBS auvnav::controllers)
auvnav_test(test_action_noise test_action_noise.cpp LIBS auvnav::controllers)
add_library(test_bad_version_plugin MODULE plugin/bad_version_plugin.cpp)
add_library(test_throwing_plugin MODULE plugin/throwing_plugin.cpp)
target_link_libraries(test_throwing_plugin PRIVATE auvnav::controllers)
auvnav_test(test_missions test_missions.cpp LIBS auvnav::missions)
add_dependencies(test_missions test_bad_version_plugin test_throwing_plugin)
target_compile_definitions(test_missions PRIVATE
  AUVNAV_BAD_VERSION_PLUGIN="$<TARGET_FILE:test_bad_version_plugin>"
  AUVNAV_THROWING_PLUGIN="$<TARGET_FILE:test_throwing_plugin>"
  AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# The sonar in mission files, the episode loop and trajectory.csv.
auvnav_test(test_sonar_missions test_sonar_missions.cpp LIBS auvnav::missions)
target_compile_definitions(test_sonar_missions PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
auvnav_test(test_controller_contract test_controller_contract.cpp LIBS auvnav::learning)
target_compile_options(test_controller_contract PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
auvnav_test(test_paper_scenes test_paper_scenes.cpp LIBS auvnav::missions)
target_compile_definitions(test_paper_scenes PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
auvnav_test(test_learning test_learning.cpp LIBS auvnav::learning)
target_include_directories(test_learning PRIVATE ${AUVNAV_LEARNING_PRIVATE_INCLUDE})
target_compile_definitions(test_learning PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_options(test_learning PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
auvnav_test(test_planners test_planners.cpp LIBS auvnav::planners)
auvnav_test(test_toolchain test_toolchain.cpp LIBS auvnav::auvnav auvnav_dep::ompl fcl)
# The third-party headers are not ours to keep warning-free.
target_compile_options(test_toolchain PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)

# The command line, as a user runs it.
add_test(NAME cli_trial_turn
         COMMAND ${CMAKE_COMMAND} -DAUVNAV=$<TARGET_FILE:auvnav_cli> -DOUT=${CMAKE_CURRENT_BINARY_DIR}/cli_trial
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_trial.cmake)
add_test(NAME cli_rejects_bad_option COMMAND auvnav_cli trial turn --fin-angle 45)
set_tests_properties(cli_rejects_bad_option PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_version COMMAND auvnav_cli version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "OMPL 1\\.5")
set_tests_properties(cli_trial_turn cli_rejects_bad_option cli_version PROPERTIES LABELS cli)
# Values CLI11 would take silently wrong (a seed beyond 2^63 - 1 saturated; 0 or fewer tasks
# meant the suite's count; --runs -3 hung the benchmark) are refused naming the option.
set(AUVNAV_SUITE ${PROJECT_SOURCE_DIR}/examples/suites/boxes100.yaml)
foreach(bad "seed_overflow;compare;--seed;99999999999999999999;is beyond 9223372036854775807"
            "seed_negative;compare;--seed;-5;expected a seed"
            "episodes_zero;compare;--episodes;0;--episodes: Value 0 not in range 1 to 1000000"
            "episodes_huge;collect;--episodes;1000000000;--episodes: Value 1000000000 not in range")
  list(GET bad 0 name)
  list(GET bad 1 command)
  list(GET bad 2 option)
  list(GET bad 3 value)
  list(GET bad 4 message)
  add_test(NAME cli_refuses_${name}
           COMMAND auvnav_cli ${command} --suite ${AUVNAV_SUITE} ${option}=${value}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/cli_refuses)
  set_tests_properties(cli_refuses_${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}" LABELS cli)
endforeach()
add_test(NAME cli_refuses_nan_planning_time
         COMMAND auvnav_cli plan ${PROJECT_SOURCE_DIR}/examples/missions/fig08_six_static.yaml
                 --time=nan)
set_tests_properties(cli_refuses_nan_planning_time PROPERTIES
  PASS_REGULAR_EXPRESSION "--time: Value nan not in range" LABELS cli TIMEOUT 30)
add_test(NAME cli_refuses_negative_runs
         COMMAND auvnav_cli plan ${PROJECT_SOURCE_DIR}/examples/missions/fig08_six_static.yaml
                 --benchmark --runs=-3)
set_tests_properties(cli_refuses_negative_runs PROPERTIES
  PASS_REGULAR_EXPRESSION "--runs: Value -3 not in range 1 to 100000" LABELS cli TIMEOUT 30)
# Dubins curves of a radius the workspace cannot hold (fig08's is 72 m across) leave straight
# pieces with sharp corners: the leg is named not flyable at the radius, not reported as solved.
add_test(NAME cli_plan_names_corners_sharper_than_the_turning_radius
         COMMAND auvnav_cli plan ${PROJECT_SOURCE_DIR}/examples/missions/fig08_six_static.yaml
                 --turning-radius 50 --out ${CMAKE_CURRENT_BINARY_DIR}/plan_wide_turns)
set_tests_properties(cli_plan_names_corners_sharper_than_the_turning_radius PROPERTIES
  PASS_REGULAR_EXPRESSION
  "fig08-six-static leg 0: exact but not flyable at the 50 m turning radius \\(--turning-radius\\): [0-9]+ pieces? (is a|are) straight"
  LABELS cli TIMEOUT 60)
# A sweep variant's seed (replaced by seeds:), a setting given twice and a seed listed twice are
# refused naming the file, the line, the variant and the key, before any run is written.
add_test(NAME cli_sweep_refusals
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_sweep_refusals.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/sweep_refusals)
set_tests_properties(cli_sweep_refusals PROPERTIES LABELS cli TIMEOUT 60)

# The HTML report of a small comparison, opened in Debian's headless Chromium.
add_test(NAME cli_report_in_browser
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_report.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml ${CMAKE_CURRENT_BINARY_DIR}/report)
set_tests_properties(cli_report_in_browser PROPERTIES LABELS cli TIMEOUT 300)

# An outside project builds against the installed package with find_package(auvnav).
add_test(NAME install_find_package
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer ${CMAKE_CURRENT_BINARY_DIR}/install_check
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(install_find_package PROPERTIES LABELS install TIMEOUT 900)

# A controller plugin built out of tree against the installed package, loaded with --plugin.
add_test(NAME plugin_out_of_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugin/check_plugin.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} $<TARGET_FILE:auvnav_cli> ${CMAKE_CURRENT_BINARY_DIR}/plugin_check)
set_tests_properties(plugin_out_of_tree PROPERTIES LABELS install TIMEOUT 900)

add_test(NAME cli_run_mission
         COMMAND auvnav_cli run ${PROJECT_SOURCE_DIR}/examples/missions/fig10_dynamic.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_run)
add_test(NAME cli_run_reports_bad_mission
         COMMAND auvnav_cli run ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_mission.yaml)
set_tests_properties(cli_run_reports_bad_mission PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_mission.yaml:4:[0-9]+: targets\\[0\\].capture_radius")
add_test(NAME cli_run_names_a_bad_controller_parameter
         COMMAND auvnav_cli run ${PROJECT_SOURCE_DIR}/examples/missions/fig10_dynamic.yaml
                 --controller pid_apf:influnce=3 --quiet)
set_tests_properties(cli_run_names_a_bad_controller_parameter PROPERTIES
  PASS_REGULAR_EXPRESSION "controller pid_apf: unknown parameter 'influnce'")
set_tests_properties(cli_run_mission cli_run_reports_bad_mission
                     cli_run_names_a_bad_controller_parameter PROPERTIES LABELS cli)

add_test(NAME cli_plan_benchmark_log_parses
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_plan_benchmark.sh $<TARGET_FILE:auvnav_cli>
                 ${CMAKE_CURRENT_BINARY_DIR}/plan_benchmark
                 ${PROJECT_SOURCE_DIR}/examples/missions/fig14_single_disturbance.yaml
                 ${PROJECT_SOURCE_DIR}/examples/missions/fig08_six_static.yaml)
add_test(NAME cli_plan_mission
         COMMAND auvnav_cli plan ${PROJECT_SOURCE_DIR}/examples/missions/fig08_six_static.yaml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/plan)
set_tests_properties(cli_plan_benchmark_log_parses cli_plan_mission PROPERTIES LABELS cli)
# map build -> map info --json on a mission's wall (.bt and .ot); cut, foreign and missing map
# files and a wrong extension refused by name; map import of a bathymetry grid.
add_test(NAME cli_map
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_map.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/missions/wall_window_sonar.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/map)
set_tests_properties(cli_map PROPERTIES LABELS cli)

add_test(NAME cli_compare_and_figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_compare_plots.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml
                 ${PROJECT_SOURCE_DIR}/apps/plot/plot_compare.py ${CMAKE_CURRENT_BINARY_DIR}/compare_figures)
set_tests_properties(cli_compare_and_figures PROPERTIES LABELS cli)
# Ten controllers' tables within 120 columns, the paired view by labels, a legend of full specs.
add_test(NAME cli_compare_terminal_width
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_compare_terminal.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml ${PROJECT_SOURCE_DIR}/models
                 ${CMAKE_CURRENT_BINARY_DIR}/compare_terminal)
set_tests_properties(cli_compare_terminal_width PROPERTIES LABELS cli)
auvnav_test(test_dataset test_dataset.cpp LIBS auvnav::learning auvnav_dep::hdf5)
target_compile_definitions(test_dataset PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_options(test_dataset PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
# collect -> shards -> merge -> dataset info, and the file read back with Python's h5py.
add_test(NAME cli_collect_dataset_h5py
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_collect.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/collect)
set_tests_properties(cli_collect_dataset_h5py PROPERTIES LABELS cli)
add_test(NAME cli_torchscript_policies
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_torchscript.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/missions/fig10_dynamic.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/torchscript ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_sac.yaml)
set_tests_properties(cli_torchscript_policies PROPERTIES LABELS cli)
add_test(NAME cli_train_offline
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_train_offline.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/train_offline ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_offline.yaml)
set_tests_properties(cli_train_offline PROPERTIES LABELS cli)
auvnav_test(test_cql test_cql.cpp LIBS auvnav::learning)
target_include_directories(test_cql PRIVATE ${AUVNAV_LEARNING_PRIVATE_INCLUDE})
target_compile_definitions(test_cql PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
target_compile_options(test_cql PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
auvnav_test(test_cql_heads test_cql_heads.cpp LIBS auvnav::learning)
target_include_directories(test_cql_heads PRIVATE ${AUVNAV_LEARNING_PRIVATE_INCLUDE})
target_compile_definitions(test_cql_heads PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                  AUVNAV_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(test_cql_heads PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
# A switching policy exported to TorchScript chooses as select flies it: select_decisions records
# select:model=models/cql_heads' decisions over a mission and replays them through the module in
# LibTorch, then Python's torch runs the module over the same observations; the torchscript
# controller flies it as select.
add_executable(select_decisions select_decisions.cpp)
target_link_libraries(select_decisions PRIVATE auvnav::learning)
auvnav_set_warnings(select_decisions)
target_compile_options(select_decisions PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
add_test(NAME cli_export_switching_policy
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_export_switching.sh $<TARGET_FILE:auvnav_cli>
                 $<TARGET_FILE:select_decisions> ${PROJECT_SOURCE_DIR}/models/cql_heads
                 ${PROJECT_SOURCE_DIR}/examples/missions/fig13_multi_target_a.yaml
                 ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/export_switching)
set_tests_properties(cli_export_switching_policy PROPERTIES LABELS cli
                     ENVIRONMENT "OPENBLAS_NUM_THREADS=1;OMP_NUM_THREADS=1")
add_test(NAME cli_plot_training_curves
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_plot_training.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/models/sac ${CMAKE_CURRENT_BINARY_DIR}/plot_training)
set_tests_properties(cli_plot_training_curves PROPERTIES LABELS cli)

# The process group as a build without MPI has it (a group of one), and run_parts' bookkeeping.
auvnav_test(test_process_group test_process_group.cpp ${PROJECT_SOURCE_DIR}/apps/scaleout/process_group.cpp)
target_include_directories(test_process_group PRIVATE ${PROJECT_SOURCE_DIR}/apps/scaleout)
# collect, compare and sweep under mpirun -n 2, against single-process runs; resume after a
# failed and after a killed rank.
get_property(AUVNAV_HAVE_MPI GLOBAL PROPERTY AUVNAV_HAVE_MPI)
find_program(AUVNAV_MPIRUN mpirun)
if(AUVNAV_HAVE_MPI AND AUVNAV_MPIRUN)
  add_test(NAME cli_mpi_scaleout
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mpi.sh $<TARGET_FILE:auvnav_cli>
                   ${PROJECT_SOURCE_DIR}/examples/suites/dynamic100.yaml
                   ${CMAKE_CURRENT_SOURCE_DIR}/cli/tiny_sac.yaml ${CMAKE_CURRENT_BINARY_DIR}/mpi)
  set_tests_properties(cli_mpi_scaleout PROPERTIES LABELS "cli;mpi" PROCESSORS 2)
  if(AUVNAV_SANITIZE)
    # Open MPI's own components leak at MPI_Finalize (LeakSanitizer finds only libmpi and
    # unloaded MCA plugins in the stacks); keep every other AddressSanitizer check.
    set_tests_properties(cli_mpi_scaleout PROPERTIES
                         ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
else()
  message(STATUS "auvnav: no MPI or no mpirun: the MPI scale-out test is not built")
endif()
auvnav_test(test_iql test_iql.cpp LIBS auvnav::learning)
target_include_directories(test_iql PRIVATE ${AUVNAV_LEARNING_PRIVATE_INCLUDE})
target_compile_definitions(test_iql PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                            AUVNAV_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
target_compile_options(test_iql PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
# The world families of the suite generator, suites of mission files, ompl_los on the examples.
auvnav_test(test_world_families test_world_families.cpp LIBS auvnav::missions)
auvnav_test(test_survey_import test_survey_import.cpp LIBS auvnav::missions)
target_compile_definitions(test_world_families PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# Mission files as a suite, and one task of a suite flown alone.
add_test(NAME cli_compare_mission_files
         COMMAND auvnav_cli compare --missions ${PROJECT_SOURCE_DIR}/examples/missions/window_wall.yaml
                 ${PROJECT_SOURCE_DIR}/examples/missions/pillar_field.yaml --controllers ompl_los,los_pid
                 --out ${CMAKE_CURRENT_BINARY_DIR}/compare_missions)
set_tests_properties(cli_compare_mission_files PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "missions, 2 tasks.*ompl_los +2 +100%")
add_test(NAME cli_run_suite_task
         COMMAND auvnav_cli run "${PROJECT_SOURCE_DIR}/examples/suites/walls100.yaml#3" --controller los_pid
                 --out ${CMAKE_CURRENT_BINARY_DIR}/run_suite_task)
set_tests_properties(cli_run_suite_task PROPERTIES LABELS cli
  PASS_REGULAR_EXPRESSION "walls100/3 with los_pid: collision")
# The world under the figures: maps::occupied_cubes; auvnav run's scene.json (obstacles against
# the mission file, map-file cells as voxels) and auvnav plot on a run folder.
auvnav_test(test_scene_figures test_scene_figures.cpp LIBS auvnav::maps)
add_test(NAME cli_run_scene_figures
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_scene_figures.sh $<TARGET_FILE:auvnav_cli>
                 ${PROJECT_SOURCE_DIR}/examples/missions/survey.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/scene_figures)
set_tests_properties(cli_run_scene_figures PROPERTIES LABELS cli)
# The seabed: depth, slope and distance against independent numbers, in the world map, in mission
# files and as the suite generator's family (examples/suites/seabed100.yaml).
auvnav_test(test_seabed test_seabed.cpp LIBS auvnav::missions)
target_compile_definitions(test_seabed PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# Every command of README.md, docs/*.md and models/**/README.md runs as written: the short ones
# from the source folder (outputs to a scratch folder, placeholders given values), the long ones
# (training, MPI, 1000-task compares) checked for their subcommand, options, controllers and files
# (tests/docs/check_doc_commands.py). Not in the sanitizer build, where they would take too long.
if(NOT AUVNAV_SANITIZE)
  add_test(NAME docs_commands_run
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_doc_commands.py
                   $<TARGET_FILE:auvnav_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/docs_commands
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(docs_commands_run PROPERTIES LABELS cli TIMEOUT 300 PROCESSORS 2)
endif()
