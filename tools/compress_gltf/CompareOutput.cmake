# Runs COMMAND and fails unless the file it writes, OUTPUT, equals COMMITTED byte for byte.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the tool failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUTPUT} ${COMMITTED} RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
    message(FATAL_ERROR "${OUTPUT} differs from the committed ${COMMITTED}: regenerate it")
endif()
