# Helpers shared by every component: warnings, sanitizers, and the one-target-per-folder pattern.

function(auvnav_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                           -Wold-style-cast -Wcast-align -Woverloaded-virtual
                                           -Wconversion -Wno-sign-conversion)
endfunction()

set(AUVNAV_SANITIZER_FLAGS -fsanitize=address,undefined)
if(AUVNAV_SANITIZE)
  add_compile_options(${AUVNAV_SANITIZER_FLAGS} -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(${AUVNAV_SANITIZER_FLAGS})
endif()

# auvnav_component(NAME name SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds the library auvnav_<name>, exported and aliased as auvnav::<name>, with its public
# headers under <folder>/include/auvnav/<name>/.
function(auvnav_component)
  cmake_parse_arguments(C "" "NAME" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  set(target auvnav_${C_NAME})
  if(C_SOURCES)
    add_library(${target} ${C_SOURCES})
    target_include_directories(${target} PUBLIC
      $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${C_PUBLIC_DEPS} PRIVATE ${C_PRIVATE_DEPS})
    auvnav_set_warnings(${target})
    if(AUVNAV_SANITIZE)
      # Carried into the installed package, so that programs built against it link the runtimes.
      target_link_options(${target} INTERFACE ${AUVNAV_SANITIZER_FLAGS})
    endif()
  else()
    # A component whose code is still to come: it carries its dependencies already, so that the
    # toolchain is settled before the code arrives.
    add_library(${target} INTERFACE)
    target_link_libraries(${target} INTERFACE ${C_PUBLIC_DEPS})
  endif()
  add_library(auvnav::${C_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${C_NAME})
  install(TARGETS ${target} EXPORT auvnavTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/include)
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endif()
endfunction()
