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
