# penumbra-bench --sections balanced --error-images on a tiny motion scene (no sample models):
# the candidates' table has the preset's row and every candidate (32 rows), and each measured
# PSNR (the plain Phong baseline and the 32 rows) wrote its error image.
file(REMOVE_RECURSE "${OUTPUT}")
execute_process(
    COMMAND "${BENCH}" --scenes motion --sections balanced --error-images --width 64 --height 36
            --warmup 0 --frames 1 --accumulation 4 -o "${OUTPUT}"
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
    message(FATAL_ERROR "penumbra-bench failed (${status}):\n${out}\n${err}")
endif()
file(READ "${OUTPUT}/results.md" markdown)
if(NOT markdown MATCHES "### The balanced preset's candidates")
    message(FATAL_ERROR "results.md has no balanced-candidates section:\n${markdown}")
endif()
if(NOT markdown MATCHES "\n\\| \\*\\*the preset\\*\\*: 512 hw, 8 bilinear, 0.50/px \\| [0-9.]+ \\| 1 \\| 4 \\| 0.25 \\|")
    message(FATAL_ERROR "no row for the preset (512 hw, 8 bilinear: 1 tap of 4 texels, 0.25 M):\n${markdown}")
endif()
string(REGEX MATCHALL "\n\\| [^|\n]*[0-9]+ bilinear[^\n]*" rows "${markdown}")
list(LENGTH rows count)
if(NOT count EQUAL 32)
    message(FATAL_ERROR "the candidates' table has ${count} rows, expected 32:\n${markdown}")
endif()
file(GLOB images "${OUTPUT}/errors/motion-*.png")
list(LENGTH images imageCount)
if(NOT imageCount EQUAL 33)
    message(FATAL_ERROR "${imageCount} error images in ${OUTPUT}/errors, expected 33")
endif()
message(STATUS "penumbra-bench balanced section: 32 rows, 33 error images")
