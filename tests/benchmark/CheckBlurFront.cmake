# penumbra-bench --sections blur on a tiny motion scene (no sample models): the blur knobs' table
# is written with every configuration of the grid (48 at the defaults' shading, 6 under other
# shading), each with its counted texel reads, and the front is marked.
execute_process(
    COMMAND "${BENCH}" --scenes motion --sections blur --width 64 --height 36 --warmup 0
            --frames 1 --accumulation 4 -o "${OUTPUT}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "penumbra-bench failed (${status}):\n${out}\n${err}")
endif()
file(READ "${OUTPUT}/results.md" markdown)
if(NOT markdown MATCHES "### Motion blur knobs: PSNR against cost")
    message(FATAL_ERROR "results.md has no blur-knob section:\n${markdown}")
endif()
if(NOT markdown MATCHES "Velocities of the evaluated frame: [0-9.]+% of pixels blur")
    message(FATAL_ERROR "results.md does not say how far the pixels move:\n${markdown}")
endif()
string(REGEX MATCHALL "\n\\| [0-9]+ (nearest|bilinear)[^\n]*" rows "${markdown}")
list(LENGTH rows count)
if(NOT count EQUAL 54)
    message(FATAL_ERROR "the blur table has ${count} rows, expected 54:\n${markdown}")
endif()
string(REGEX MATCHALL "\\| yes \\|" marks "${markdown}")
if(NOT marks)
    message(FATAL_ERROR "no row of the blur table is marked on a front:\n${markdown}")
endif()
message(STATUS "penumbra-bench blur section: 54 rows, fronts marked")
