# Writes OUTPUT, a header naming the git commit of SOURCE_DIR (`git describe --always --dirty`), at
# every build, rewriting it only when the commit changed (so nothing rebuilds needlessly). A tree
# without git says "unknown". `starfish batch` stores it in a batch's manifest (docs/batch.md).
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --always --dirty --abbrev=12
                OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE result)
if(NOT result EQUAL 0 OR commit STREQUAL "")
  set(commit "unknown")
endif()
set(text "#pragma once\n// Written at build time by cmake/build_commit.cmake.\n#define STARFISH_BUILD_COMMIT \"${commit}\"\n")
set(old "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
