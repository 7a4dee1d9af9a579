# The installed package: find_package(auvnav) then target_link_libraries(... auvnav::auvnav).
include(CMakePackageConfigHelpers)

set(AUVNAV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/auvnav)
install(EXPORT auvnavTargets NAMESPACE auvnav:: DESTINATION ${AUVNAV_CMAKE_DIR})
set(AUVNAV_INSTALL_DATA ${CMAKE_INSTALL_DATADIR}/auvnav)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/auvnavConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/auvnavConfig.cmake
                              INSTALL_DESTINATION ${AUVNAV_CMAKE_DIR}
                              PATH_VARS AUVNAV_INSTALL_DATA)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/auvnavConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/auvnavConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/auvnavConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/AuvnavDependencies.cmake
        DESTINATION ${AUVNAV_CMAKE_DIR})
