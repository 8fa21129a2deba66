# Robustness checks that need a GL context: GL object accounting over every model, and a soak
# run of the bundled scene. (The hostile-file and fuzz-corpus tests need none: tests/cpu,
# tests/fuzz.)
add_executable(penumbra-robustness-tests main.cpp GlObjectCensus.cpp RobustnessContext.cpp
    ResourceAccountingGLTest.cpp)
target_link_libraries(penumbra-robustness-tests PRIVATE render render_platform scenegraph
    doctest::doctest GLEW::GLEW)
target_compile_definitions(penumbra-robustness-tests PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}")
doctest_discover_tests(penumbra-robustness-tests)

add_executable(penumbra-soak SoakRun.cpp)
target_link_libraries(penumbra-soak PRIVATE render render_platform scenegraph penumbra_cli)
target_compile_definitions(penumbra-soak PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
# The short version: 600 frames at 160x90 after a 100-frame warm-up.
add_test(NAME "soak: 600 frames of the bundled scene keep resident memory flat"
    COMMAND penumbra-soak --frames 600 --warmup 100 --width 160 --height 90
            --max-growth-mib 8)
# Under AddressSanitizer freed memory sits in a quarantine (up to 256 MiB), which reads as
# growth (24.6 MiB over these 500 frames); with the quarantine off the ASan build grows 0.00
# MiB. Leak detection is off for GL programs anyway (see scripts/setup.sh). Ignored elsewhere.
set_tests_properties("soak: 600 frames of the bundled scene keep resident memory flat"
    PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:quarantine_size_mb=0:thread_local_quarantine_size_kb=0")

# Steady-state frames allocate nothing: its own program, since it replaces operator new/delete.
add_executable(penumbra-steady-state-tests main.cpp GlObjectCensus.cpp RobustnessContext.cpp
    SteadyStateAllocationTest.cpp)
target_link_libraries(penumbra-steady-state-tests PRIVATE render render_benchmark
    render_platform scenegraph allocation_counter doctest::doctest GLEW::GLEW)
target_compile_definitions(penumbra-steady-state-tests PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}")
if(PENUMBRA_SAMPLE_ASSETS)
    target_compile_definitions(penumbra-steady-state-tests PRIVATE PENUMBRA_HAVE_SAMPLE_ASSETS)
endif()
doctest_discover_tests(penumbra-steady-state-tests)
