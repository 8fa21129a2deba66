# Tests that need an OpenGL 4.5 context (Mesa's EGL on llvmpipe in CI). A test that cannot get
# a context fails; none of them skips.
add_executable(penumbra-gl-tests
    main.cpp
    GlTestContext.cpp
    TestScenes.cpp
    PhongReference.cpp
    ContextGLTest.cpp
    GoldenGLTest.cpp
    MotionBlurGLTest.cpp
    PhongGLTest.cpp
    ShaderGLTest.cpp
    ShadowFrustumTest.cpp
    ShadowGLTest.cpp
)
target_link_libraries(penumbra-gl-tests PRIVATE render render_platform scenegraph doctest::doctest)
target_compile_definitions(penumbra-gl-tests PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}"
    PENUMBRA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
# Each test case runs in its own process (its own EGL context), so one failure cannot hide others.
doctest_discover_tests(penumbra-gl-tests)
