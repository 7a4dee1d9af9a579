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
  src/dataset_commands.cpp src/sweep_command.cpp src/map_commands.cpp src/scene.cpp)
set_target_properties(auvnav_cli PROPERTIES OUTPUT_NAME auvnav RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(auvnav_cli PRIVATE auvnav::auvnav auvnav_scaleout CLI11::CLI11 nlohmann_json::nlohmann_json
                                         yaml-cpp)
target_compile_definitions(auvnav_cli PRIVATE AUVNAV_OCTOMAP_VERSION="${octomap_VERSION}")
auvnav_set_warnings(auvnav_cli)
install(TARGETS auvnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
