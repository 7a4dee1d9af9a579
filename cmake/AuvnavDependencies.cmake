# The libraries auvnav's components link. Used by the build and, installed, by auvnavConfig.cmake,
# so that a project that does find_package(auvnav) finds the same dependencies the same way.
# OMPL and LibTorch give variables rather than complete imported targets: wrap them in imported
# interface targets here, once, so components just link auvnav_dep::ompl and auvnav_dep::torch.

include(CMakeFindDependencyMacro)

# The layers whose dependencies are looked for: every layer for the build and for
# find_package(auvnav); the requested components and the layers under them for
# find_package(auvnav COMPONENTS ...), so that a controller plugin needs no LibTorch or HDF5.
if(NOT DEFINED AUVNAV_DEPENDENCY_LAYERS)
  set(AUVNAV_DEPENDENCY_LAYERS sim maps planners controllers missions learning)
endif()

find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(Threads)
if("maps" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  find_dependency(octomap)
  find_dependency(dynamicEDT3D)
  find_dependency(fcl)
endif()
if("planners" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  find_dependency(ompl)
endif()
if("missions" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  find_dependency(yaml-cpp)
  find_dependency(nlohmann_json 3)
endif()
if("learning" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  find_dependency(Torch)
  # HDF5: CMake's FindHDF5 needs the C language enabled, so take Debian's pkg-config file instead.
  find_dependency(PkgConfig)
  pkg_check_modules(AUVNAV_HDF5 REQUIRED IMPORTED_TARGET hdf5)
endif()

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

if("maps" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  auvnav_wrap_dependency(octomap INCLUDES ${OCTOMAP_INCLUDE_DIRS} LIBRARIES ${OCTOMAP_LIBRARIES})
  auvnav_wrap_dependency(dynamicedt3d INCLUDES ${DYNAMICEDT3D_INCLUDE_DIRS} LIBRARIES ${DYNAMICEDT3D_LIBRARIES})
endif()
if("planners" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  auvnav_wrap_dependency(ompl INCLUDES ${OMPL_INCLUDE_DIRS} LIBRARIES ${OMPL_LIBRARIES})
endif()
if("learning" IN_LIST AUVNAV_DEPENDENCY_LAYERS)
  auvnav_wrap_dependency(hdf5 LIBRARIES PkgConfig::AUVNAV_HDF5)
  if(NOT TARGET auvnav_dep::torch)
    add_library(auvnav_dep::torch INTERFACE IMPORTED)
    separate_arguments(_auvnav_torch_flags UNIX_COMMAND "${TORCH_CXX_FLAGS}")
    set_target_properties(auvnav_dep::torch PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${TORCH_INCLUDE_DIRS}"
      INTERFACE_LINK_LIBRARIES "${TORCH_LIBRARIES}"
      INTERFACE_COMPILE_OPTIONS "${_auvnav_torch_flags}")
  endif()
endif()
