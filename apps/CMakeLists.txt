find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_executable(auvnav_cli src/main.cpp src/trials.cpp src/output.cpp src/run_command.cpp src/learning_commands.cpp src/plan_command.cpp src/compare_command.cpp
  src/dataset_commands.cpp)
set_target_properties(auvnav_cli PROPERTIES OUTPUT_NAME auvnav RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(auvnav_cli PRIVATE auvnav::auvnav CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(auvnav_cli PRIVATE AUVNAV_OCTOMAP_VERSION="${octomap_VERSION}"
                                              AUVNAV_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
auvnav_set_warnings(auvnav_cli)
install(TARGETS auvnav_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
