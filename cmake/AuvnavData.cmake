# The shipped data: the trained policies (models/), the suites, missions and training configs the
# tools default to or the docs fly (examples/{suites,missions,training}), and the plotting scripts
# (apps/plot, as plot/). Installed under share/auvnav/; in the build tree,
# <build>/bin/<AUVNAV_PROGRAM_TO_DATA> links to the sources, so programs of the build tree find
# them as an installed program finds its own (sim/data_files.hpp).
set(_auvnav_data models:models examples/suites:examples/suites
    examples/missions:examples/missions examples/training:examples/training apps/plot:plot)
get_filename_component(_auvnav_build_data ${CMAKE_BINARY_DIR}/bin/${AUVNAV_PROGRAM_TO_DATA}
                       ABSOLUTE)
foreach(pair IN LISTS _auvnav_data)
  string(REPLACE ":" ";" pair ${pair})
  list(GET pair 0 source)
  list(GET pair 1 inside)
  get_filename_component(parent ${_auvnav_build_data}/${inside} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  if(NOT EXISTS ${_auvnav_build_data}/${inside})
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${source} ${_auvnav_build_data}/${inside} SYMBOLIC)
  endif()
  get_filename_component(dest ${CMAKE_INSTALL_DATADIR}/auvnav/${inside} DIRECTORY)
  get_filename_component(name ${inside} NAME)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${source}/ DESTINATION ${dest}/${name}
          USE_SOURCE_PERMISSIONS PATTERN "__pycache__" EXCLUDE)
endforeach()
