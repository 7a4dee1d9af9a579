auvnav_component(NAME sim
  SOURCES src/remus100.cpp src/ocean.cpp src/simulator.cpp src/files.cpp src/data_files.cpp
  PUBLIC_DEPS Eigen3::Eigen)
# Where the shipped data is found at run time (data_files.hpp): beside the program, as a path
# relative to its folder, and at the configured install prefix. No source path: a build tree
# finds the sources' data through the links that cmake/AuvnavData.cmake makes.
file(RELATIVE_PATH _auvnav_program_to_data ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/auvnav)
target_compile_definitions(auvnav_sim PRIVATE
  AUVNAV_PROGRAM_TO_DATA="${_auvnav_program_to_data}"
  AUVNAV_INSTALLED_DATA="${CMAKE_INSTALL_FULL_DATADIR}/auvnav")
set(AUVNAV_PROGRAM_TO_DATA ${_auvnav_program_to_data} CACHE INTERNAL "")
