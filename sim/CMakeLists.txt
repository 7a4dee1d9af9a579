auvnav_component(NAME sim
  SOURCES src/remus100.cpp src/ocean.cpp src/simulator.cpp src/files.cpp
  PUBLIC_DEPS Eigen3::Eigen)
