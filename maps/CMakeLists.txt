# The world map: OctoMap for static obstacles, FCL for collision, DynamicEDT3D for distances to
# map-only content, moving obstacles; a forward-looking sonar that casts into it.
auvnav_component(NAME maps
  SOURCES src/geometry.cpp src/motion.cpp src/shapes.cpp src/octree_io.cpp src/world_map.cpp
          src/occupancy_grid.cpp src/seabed.cpp src/sonar.cpp src/survey_import.cpp
  PUBLIC_DEPS auvnav_sim auvnav_dep::octomap
  PRIVATE_DEPS fcl auvnav_dep::dynamicedt3d)
