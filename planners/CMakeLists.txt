# Global planning with OMPL behind a small Planner interface.
auvnav_component(NAME planners
  SOURCES src/ompl_planner.cpp src/benchmark.cpp
  PUBLIC_DEPS auvnav_maps
  PRIVATE_DEPS auvnav_dep::ompl)
# OMPL's headers are not ours to keep warning-free.
target_compile_options(auvnav_planners PRIVATE -Wno-shadow -Wno-old-style-cast -Wno-conversion -Wno-overloaded-virtual)
