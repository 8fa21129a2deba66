# The benchmark's GL-free parts (render/benchmark): statistics, Pareto fronts, tables, gnuplot
# charts, benchmark scenes. gnuplot comes from scripts/setup.sh (gnuplot-nox).
add_executable(penumbra-benchmark-tests ${PROJECT_SOURCE_DIR}/tests/cpu/main.cpp
    BenchmarkPartsTest.cpp)
target_link_libraries(penumbra-benchmark-tests PRIVATE render_benchmark doctest::doctest)
target_compile_definitions(penumbra-benchmark-tests PRIVATE
    PENUMBRA_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
if(PENUMBRA_SAMPLE_ASSETS)
    target_compile_definitions(penumbra-benchmark-tests PRIVATE
        PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}")
endif()
doctest_discover_tests(penumbra-benchmark-tests TEST_PREFIX "benchmark: ")

# The benchmark itself on one tiny configuration (the full sweep is not a test: docs/benchmark.md).
add_test(NAME "penumbra-bench smoke run writes its tables and charts"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-smoke
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSmokeRun.cmake)
add_test(NAME "penumbra-bench refuses a sample folder that does not exist"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-bench>;--samples;/nonexistent/samples"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=penumbra-bench: the sample folder /nonexistent/samples does not exist"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
