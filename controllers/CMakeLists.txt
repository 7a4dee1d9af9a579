# The Controller interface, the registry and plugin loader, and the classic controllers.
auvnav_component(NAME controllers
  SOURCES src/parameters.cpp src/registry.cpp src/guidance.cpp src/autopilot.cpp src/classic.cpp
          src/ompl_los.cpp src/action_noise.cpp
  PUBLIC_DEPS auvnav_planners auvnav_maps ${CMAKE_DL_LIBS})
