# run(COMMAND ... [EXPECT regex]): the install checks' one way to run a step. A failing step
# stops the check with its command, exit code and both streams; EXPECT also requires stdout to
# match. The step's stdout is left in `output` in the caller's scope.
function(run)
    cmake_parse_arguments(PARSE_ARGV 0 arg "" "EXPECT" "COMMAND")
    execute_process(COMMAND ${arg_COMMAND} RESULT_VARIABLE code OUTPUT_VARIABLE out
        ERROR_VARIABLE err)
    if(NOT code EQUAL 0)
        message(FATAL_ERROR "failed (${code}): ${arg_COMMAND}\n${out}\n${err}")
    endif()
    if(arg_EXPECT AND NOT out MATCHES "${arg_EXPECT}")
        message(FATAL_ERROR "${arg_COMMAND}: output does not match '${arg_EXPECT}':\n${out}")
    endif()
    set(output "${out}" PARENT_SCOPE)
endfunction()
