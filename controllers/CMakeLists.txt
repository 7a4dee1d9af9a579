# The Controller interface, the registry and plugin loader, and the classic controllers.
auvnav_component(NAME controllers PUBLIC_DEPS auvnav_planners ${CMAKE_DL_LIBS})
