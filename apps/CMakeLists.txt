find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Scale-out over MPI ranks, an optional part of the command line only: no library depends on it.
add_library(auvnav_scaleout STATIC scaleout/process_group.cpp)
target_include_directories(auvnav_scaleout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scaleout)
auvnav_set_warnings(auvnav_scaleout)
if(AUVNAV_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(auvnav_scaleout PRIVATE MPI::MPI_CXX)
    target_compile_definitions(auvnav_scaleout PRIVATE AUVNAV_WITH_MPI)
    set_property(GLOBAL PROPERTY AUVNAV_HAVE_MPI ON)
    message(STATUS "auvnav: MPI ${MPI_CXX_VERSION} found, collect/compare/sweep run across ranks")
  else()
    message(STATUS "auvnav: MPI not found, building without it (one process per job)")
  endif()
endif()

add_executable(auvnav_cli src/main.cpp src/trials.cpp src/output.cpp src/run_command.cpp src/controllers_command.cpp src/learning_commands.cpp src/plan_command.cpp src/compare_command.cpp
  src/dataset_commands.cpp src/sweep_command.cpp src/map_commands.cpp src/scene.cpp src/tracks.cpp
  src/report_command.cpp src/report_assets.cpp)
set_target_properties(auvnav_cli PROPERTIES OUTPUT_NAME auvnav RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(auvnav_cli PRIVATE auvnav::auvnav auvnav_scaleout CLI11::CLI11 nlohmann_json::nlohmann_json
                                         yaml-cpp)
target_compile_definitions(auvnav_cli PRIVATE AUVNAV_OCTOMAP_VERSION="${octomap_VERSION}")
auvnav_set_warnings(auvnav_cli)

# The report page (auvnav report) is built into the binary: its own files and three.js r111 with
# OrbitControls from Debian's libjs-three, so that a report opens with no network.
find_file(AUVNAV_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(AUVNAV_THREE_ORBIT_CONTROLS OrbitControls.js
          PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(NOT AUVNAV_THREE_JS OR NOT AUVNAV_THREE_ORBIT_CONTROLS)
  message(FATAL_ERROR "auvnav: three.js not found in /usr/share/javascript/three "
                      "(apt-get install libjs-three, or scripts/install-deps.sh)")
endif()
set(report_dir ${CMAKE_CURRENT_SOURCE_DIR}/report)
set_source_files_properties(src/report_assets.cpp PROPERTIES
  OBJECT_DEPENDS "${report_dir}/report.html;${report_dir}/report.css;${report_dir}/report.js;${AUVNAV_THREE_JS};${AUVNAV_THREE_ORBIT_CONTROLS}"
  COMPILE_DEFINITIONS "AUVNAV_REPORT_PAGE=\"${report_dir}/report.html\";AUVNAV_REPORT_STYLE=\"${report_dir}/report.css\";AUVNAV_REPORT_SCRIPT=\"${report_dir}/report.js\";AUVNAV_THREE_JS=\"${AUVNAV_THREE_JS}\";AUVNAV_THREE_ORBIT_CONTROLS=\"${AUVNAV_THREE_ORBIT_CONTROLS}\"")

# The commit the binary was built from (git describe --always --dirty), for results' provenance;
# refreshed at every build, rewritten only when it changed.
add_custom_target(auvnav_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_build_commit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/generated/build_commit.hpp)
add_dependencies(auvnav_cli auvnav_build_commit)
target_include_directories(auvnav_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
install(TARGETS auvnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
