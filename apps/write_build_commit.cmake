# Writes OUT: #define AUVNAV_BUILD_COMMIT "<git describe --always --dirty of SOURCE>", or
# "unknown" outside a git checkout; leaves OUT alone when it would not change.
execute_process(COMMAND git -C "${SOURCE}" describe --always --dirty --abbrev=7
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "#pragma once\n#define AUVNAV_BUILD_COMMIT \"${commit}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
  if(old STREQUAL text)
    return()
  endif()
endif()
file(WRITE "${OUT}" "${text}")
