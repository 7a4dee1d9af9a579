# The libraries auvnav's components link. Used by the build and, installed, by auvnavConfig.cmake,
# so that a project that does find_package(auvnav) finds the same dependencies the same way.
# OMPL and LibTorch give variables rather than complete imported targets: wrap them in imported
# interface targets here, once, so components just link auvnav_dep::ompl and auvnav_dep::torch.

include(CMakeFindDependencyMacro)

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Threads)
find_dependency(octomap)
find_dependency(dynamicEDT3D)
find_dependency(fcl)
find_dependency(ompl)
find_dependency(yaml-cpp)
find_dependency(nlohmann_json 3)
find_dependency(Torch)
# HDF5: CMake's FindHDF5 needs the C language enabled, so take Debian's pkg-config file instead.
find_dependency(PkgConfig)
pkg_check_modules(AUVNAV_HDF5 REQUIRED IMPORTED_TARGET hdf5)

# auvnav_wrap_dependency(name INCLUDES ... LIBRARIES ...): an imported interface target
# auvnav_dep::<name> over a package's variables.
function(auvnav_wrap_dependency name)
  cmake_parse_arguments(W "" "" "INCLUDES;LIBRARIES" ${ARGN})
  if(NOT TARGET auvnav_dep::${name})
    add_library(auvnav_dep::${name} INTERFACE IMPORTED)
    set_target_properties(auvnav_dep::${name} PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${W_INCLUDES}" INTERFACE_LINK_LIBRARIES "${W_LIBRARIES}")
  endif()
endfunction()

auvnav_wrap_dependency(octomap INCLUDES ${OCTOMAP_INCLUDE_DIRS} LIBRARIES ${OCTOMAP_LIBRARIES})
auvnav_wrap_dependency(dynamicedt3d INCLUDES ${DYNAMICEDT3D_INCLUDE_DIRS} LIBRARIES ${DYNAMICEDT3D_LIBRARIES})
auvnav_wrap_dependency(ompl INCLUDES ${OMPL_INCLUDE_DIRS} LIBRARIES ${OMPL_LIBRARIES})
auvnav_wrap_dependency(hdf5 LIBRARIES PkgConfig::AUVNAV_HDF5)

if(NOT TARGET auvnav_dep::torch)
  add_library(auvnav_dep::torch INTERFACE IMPORTED)
  separate_arguments(_auvnav_torch_flags UNIX_COMMAND "${TORCH_CXX_FLAGS}")
  set_target_properties(auvnav_dep::torch PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${TORCH_INCLUDE_DIRS}"
    INTERFACE_LINK_LIBRARIES "${TORCH_LIBRARIES}"
    INTERFACE_COMPILE_OPTIONS "${_auvnav_torch_flags}")
endif()
