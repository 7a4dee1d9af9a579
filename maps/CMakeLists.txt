# The world map: OctoMap for static obstacles, FCL for collision and clearance, moving obstacles.
auvnav_component(NAME maps
  SOURCES src/geometry.cpp src/motion.cpp src/octree_io.cpp
  PUBLIC_DEPS auvnav_sim auvnav_dep::octomap fcl)
