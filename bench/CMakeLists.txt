find_package(benchmark REQUIRED)
add_executable(bench_vehicle bench_vehicle.cpp)
target_link_libraries(bench_vehicle PRIVATE auvnav::sim benchmark::benchmark)
auvnav_set_warnings(bench_vehicle)
set_target_properties(bench_vehicle PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(bench_maps bench_maps.cpp)
target_link_libraries(bench_maps PRIVATE auvnav::maps fcl benchmark::benchmark)
target_compile_options(bench_maps PRIVATE -Wno-old-style-cast)
auvnav_set_warnings(bench_maps)
set_target_properties(bench_maps PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# The sonar's scan through the ray grid beside OctoMap's castRay, and the harbour's build time.
add_executable(bench_sonar bench_sonar.cpp)
target_link_libraries(bench_sonar PRIVATE auvnav::maps benchmark::benchmark)
auvnav_set_warnings(bench_sonar)
set_target_properties(bench_sonar PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(bench_controllers bench_controllers.cpp)
target_link_libraries(bench_controllers PRIVATE auvnav::missions benchmark::benchmark)
target_compile_definitions(bench_controllers PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
auvnav_set_warnings(bench_controllers)
set_target_properties(bench_controllers PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(bench_planners bench_planners.cpp)
target_link_libraries(bench_planners PRIVATE auvnav::missions benchmark::benchmark)
target_compile_definitions(bench_planners PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
auvnav_set_warnings(bench_planners)
set_target_properties(bench_planners PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

add_executable(bench_learning bench_learning.cpp)
target_link_libraries(bench_learning PRIVATE auvnav::learning benchmark::benchmark)
target_include_directories(bench_learning PRIVATE ${AUVNAV_LEARNING_PRIVATE_INCLUDE})
target_compile_definitions(bench_learning PRIVATE AUVNAV_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
                                                  AUVNAV_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_options(bench_learning PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
auvnav_set_warnings(bench_learning)
set_target_properties(bench_learning PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
