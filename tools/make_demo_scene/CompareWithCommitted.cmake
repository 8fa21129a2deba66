# Runs the demo scene generator into OUTPUT_DIR and fails unless every file it writes is
# byte-for-byte the copy in COMMITTED_DIR. Usage:
#   cmake -DGENERATOR=... -DOUTPUT_DIR=... -DCOMMITTED_DIR=... -P CompareWithCommitted.cmake

foreach(variable GENERATOR OUTPUT_DIR COMMITTED_DIR)
    if(NOT ${variable})
        message(FATAL_ERROR "${variable} is not set")
    endif()
endforeach()

file(REMOVE_RECURSE "${OUTPUT_DIR}")
execute_process(COMMAND "${GENERATOR}" "${OUTPUT_DIR}" RESULT_VARIABLE generator_result)
if(NOT generator_result EQUAL 0)
    message(FATAL_ERROR "${GENERATOR} failed: ${generator_result}")
endif()

set(mismatches "")
foreach(name demo.gltf demo.bin checker.png)
    execute_process(
        COMMAND ${CMAKE_COMMAND} -E compare_files "${OUTPUT_DIR}/${name}" "${COMMITTED_DIR}/${name}"
        RESULT_VARIABLE compare_result)
    if(NOT compare_result EQUAL 0)
        list(APPEND mismatches "${name}")
    endif()
endforeach()

if(mismatches)
    message(FATAL_ERROR "Generated ${mismatches} differ from ${COMMITTED_DIR}. If the generator "
        "changed on purpose, regenerate: penumbra-make-demo-scene ${COMMITTED_DIR}")
endif()
message(STATUS "All demo scene files match ${COMMITTED_DIR}")
