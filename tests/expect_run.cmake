# Runs a command and checks its exit code and output, for tests where "it failed" is not enough.
# -DCOMMAND="a|b|c" (arguments separated by |) -DEXPECT_CODE=N -DEXPECT_OUTPUT=REGEX [-DWORKING_DIRECTORY=D]
string(REPLACE "|" ";" command "${COMMAND}")
if(NOT WORKING_DIRECTORY)
  set(WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
execute_process(COMMAND ${command} WORKING_DIRECTORY ${WORKING_DIRECTORY}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT "${rc}" STREQUAL "${EXPECT_CODE}")
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_CODE}: ${command}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT out MATCHES "${EXPECT_OUTPUT}")
  message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}': ${command}")
endif()
