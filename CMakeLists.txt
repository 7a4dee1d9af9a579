cmake_minimum_required(VERSION 3.22)
project(auvnav VERSION 0.1.0 DESCRIPTION "AUV navigation: planners and learned controllers on one simulator"
        LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(AUVNAV_BUILD_TESTS "Build the test suite" ON)
option(AUVNAV_BUILD_BENCH "Build the benchmarks" ON)
option(AUVNAV_BUILD_EXAMPLES "Build the examples (run as tests)" ON)
option(AUVNAV_WITH_MPI "Run collect, compare and sweep across MPI ranks (used when MPI is found)" ON)
option(AUVNAV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(AuvnavTargets)
include(AuvnavDependencies)

add_subdirectory(sim)
add_subdirectory(maps)
add_subdirectory(planners)
add_subdirectory(controllers)
add_subdirectory(missions)
add_subdirectory(learning)
add_subdirectory(apps)

# The umbrella target: everything a user program links.
add_library(auvnav INTERFACE)
add_library(auvnav::auvnav ALIAS auvnav)
target_link_libraries(auvnav INTERFACE auvnav_sim auvnav_maps auvnav_planners auvnav_controllers
                                       auvnav_missions auvnav_learning)
set_target_properties(auvnav PROPERTIES EXPORT_NAME auvnav)
install(TARGETS auvnav EXPORT auvnavTargets)

include(AuvnavPackage)
include(AuvnavData)

if(AUVNAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AUVNAV_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(AUVNAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
