# The libraries auvnav's components link. Used by the build and, installed, by auvnavConfig.cmake,
# so that a project that does find_package(auvnav) finds the same dependencies the same way.
# OMPL and LibTorch give variables rather than complete imported targets: wrap them in imported
# interface targets here, once, so components just link auvnav_dep::ompl and auvnav_dep::torch.

include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(octomap)
find_dependency(fcl)
find_dependency(ompl)
find_dependency(Torch)

if(NOT TARGET auvnav_dep::octomap)
  add_library(auvnav_dep::octomap INTERFACE IMPORTED)
  set_target_properties(auvnav_dep::octomap PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OCTOMAP_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OCTOMAP_LIBRARIES}")
endif()

if(NOT TARGET auvnav_dep::ompl)
  add_library(auvnav_dep::ompl INTERFACE IMPORTED)
  set_target_properties(auvnav_dep::ompl PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OMPL_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${OMPL_LIBRARIES}")
endif()

if(NOT TARGET auvnav_dep::torch)
  add_library(auvnav_dep::torch INTERFACE IMPORTED)
  separate_arguments(_auvnav_torch_flags UNIX_COMMAND "${TORCH_CXX_FLAGS}")
  set_target_properties(auvnav_dep::torch PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${TORCH_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${TORCH_LIBRARIES}"
    INTERFACE_COMPILE_OPTIONS "${_auvnav_torch_flags}")
endif()
