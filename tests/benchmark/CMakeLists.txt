# The benchmark's GL-free parts (render/benchmark): statistics, Pareto fronts, tables, gnuplot
# charts, benchmark scenes. gnuplot comes from scripts/setup.sh (gnuplot-nox).
add_executable(penumbra-benchmark-tests ${PROJECT_SOURCE_DIR}/tests/cpu/main.cpp
    BenchmarkPartsTest.cpp BenchmarkSceneDigestTest.cpp SceneDigest.cpp)
target_link_libraries(penumbra-benchmark-tests PRIVATE render_benchmark render_image
    doctest::doctest)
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
add_test(NAME "penumbra-bench --city-tables writes the city's rows with culled draws and ratios"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-city
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckCityTables.cmake)
add_test(NAME "penumbra-bench --sections blur writes the motion scene's blur-knob table"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-blur
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBlurFront.cmake)
add_test(NAME "penumbra-bench --sections balanced writes the candidates' table and error images"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-balanced
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBalancedCandidates.cmake)
add_test(NAME "penumbra-bench: the balanced preset holds its floor on the motion scene (38 dB with the Fox)"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-balanced-motion
            "-DSAMPLES=${PENUMBRA_SAMPLE_ASSETS}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckBalancedMotion.cmake)
add_test(NAME "penumbra-bench: the presets and tuned defaults hold on the held-out motion scene"
    COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:penumbra-bench>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/bench-heldout-motion
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckHeldOutMotion.cmake)
add_test(NAME "penumbra-bench refuses an unknown name in --presets"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-bench>;--presets;bogus"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--presets: bogus not in \\{fast,balanced,accurate\\}"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-bench refuses a sample folder that does not exist"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-bench>;--samples;/nonexistent/samples"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=penumbra-bench: the sample folder /nonexistent/samples does not exist"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)

# Presets: the named knobs are set, and a flag given explicitly overrides the preset's value.
add_test(NAME "penumbra-render --preset sets its knobs and explicit flags win"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--preset;accurate;--pcf;grid64;--width;32;--height;18;--stats;-o;${CMAKE_CURRENT_BINARY_DIR}/preset.png"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=settings: shadow map 4096, pcf grid64, blur samples 16 bilinear \\(1 per pixel of blur\\), velocity object"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-render --preset balanced: 512 map, one bilinear hw tap, 8 bilinear blur taps at 0.5 per pixel"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--preset;balanced;--width;32;--height;18;--stats;-o;${CMAKE_CURRENT_BINARY_DIR}/preset-balanced.png"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=settings: shadow map 512, pcf hw, blur samples 8 bilinear \\(0.5 per pixel of blur\\), velocity object"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-render refuses an unknown preset"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--preset;bogus"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--preset: bogus not in \\{accurate,balanced,fast\\}"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-view refuses an unknown preset before opening a window"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-view>;--preset;bogus"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--preset: bogus not in \\{accurate,balanced,fast\\}"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
# Usage errors: CLI11's message and exit code 2 in every program (apps/common/CommandLine.h).
add_test(NAME "penumbra-render: a usage error exits 2 with CLI11's message"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--time;abc"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=Could not convert: --time = abc"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-info: an unknown flag exits 2 with CLI11's message"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-info>;--bogus"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=The following argument was not expected: --bogus"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-soak: a usage error exits 2 with CLI11's message"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-soak>;--width;8"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--width: Value 8 not in range 16 to 4096"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-view: --frames without a screenshot path is a usage error (exit 2)"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-view>;--frames;1"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --frames needs --screenshot and/or --window-screenshot"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-bench: --help exits 0"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-bench>;--help"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=Usage: .*penumbra-bench"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
