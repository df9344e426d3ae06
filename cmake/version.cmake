# Writes the git description of the code into a header, only when it changes. The version names
# the code a binary was built from: "-dirty" when lib/, stages/ or the build files differ from
# the commit (an edit of a study, profile, figure script or doc changes no binary, and so
# relinks none).
execute_process(COMMAND git -C "${SRC}" describe --always --tags
                OUTPUT_VARIABLE v OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR v STREQUAL "")
  set(v "unknown")
else()
  execute_process(COMMAND git -C "${SRC}" status --porcelain -- lib stages cmake CMakeLists.txt
                  OUTPUT_VARIABLE changed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT changed STREQUAL "")
    set(v "${v}-dirty")
  endif()
endif()
set(text "#pragma once\nnamespace rbc { inline constexpr const char* git_version = \"${v}\"; }\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT "${old}" STREQUAL "${text}")
  file(WRITE "${OUT}" "${text}")
endif()
