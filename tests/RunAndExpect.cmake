# Runs COMMAND (a ;-list) and checks its exit code (EXPECT_EXIT) and that its combined output
# matches the regular expression EXPECT_OUTPUT. A crash is never an expected exit code.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                TIMEOUT 120)
set(all "${out}${err}")
if(NOT "${rc}" STREQUAL "${EXPECT_EXIT}")
    message(FATAL_ERROR "exit code '${rc}', expected '${EXPECT_EXIT}'. Output:\n${all}")
endif()
if(DEFINED EXPECT_OUTPUT AND NOT all MATCHES "${EXPECT_OUTPUT}")
    message(FATAL_ERROR "output does not match '${EXPECT_OUTPUT}':\n${all}")
endif()
message(STATUS "exit ${rc}, output as expected")
