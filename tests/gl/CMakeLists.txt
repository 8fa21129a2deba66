# Tests that need an OpenGL 4.5 context (Mesa's EGL on llvmpipe in CI). A test that cannot get
# a context fails; none of them skips.
add_executable(penumbra-gl-tests
    main.cpp
    GlTestContext.cpp
    TestScenes.cpp
    PhongReference.cpp
    StabilityHelpers.cpp
    DeformationHelpers.cpp
    DeformationGLTest.cpp
    AdaptivePcfGLTest.cpp
    ReferenceGLTest.cpp
    ClusteredLightsGLTest.cpp
    ContextGLTest.cpp
    CullingGLTest.cpp
    DepthPrecisionGLTest.cpp
    StabilityGLTest.cpp
    StabilityBlurShadowGLTest.cpp
    GoldenGLTest.cpp
    ImageOutputGLTest.cpp
    MaterialGLTest.cpp
    MaterialTexturesGLTest.cpp
    PeerScene.cpp
    PeerComparisonGLTest.cpp
    TextureTransformGLTest.cpp
    BlurTestScene.cpp
    MotionBlurGLTest.cpp
    MotionBlurTilesGLTest.cpp
    PhongGLTest.cpp
    RenderSettingsTest.cpp
    ShaderGLTest.cpp
    ShaderVariantGLTest.cpp
    LightClustersTest.cpp
    ShadowFrustumTest.cpp
    ShadowGLTest.cpp
    WorkSkippingGLTest.cpp
)
target_link_libraries(penumbra-gl-tests PRIVATE render render_reference render_platform scenegraph
    doctest::doctest)
target_compile_definitions(penumbra-gl-tests PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}"
    PENUMBRA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    PENUMBRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
if(PENUMBRA_SAMPLE_ASSETS)
    target_compile_definitions(penumbra-gl-tests PRIVATE PENUMBRA_HAVE_SAMPLE_ASSETS)
endif()
# Each test case runs in its own process (its own EGL context), so one failure cannot hide others.
doctest_discover_tests(penumbra-gl-tests)

# The headless renderer end to end: the bundled scene to a PNG and an EXR.
add_test(NAME penumbra_render_png
    COMMAND penumbra-render --width 160 --height 90 -o "${CMAKE_CURRENT_BINARY_DIR}/render-smoke.png")
add_test(NAME penumbra_render_exr_stats
    COMMAND penumbra-render --width 160 --height 90 --stats
            -o "${CMAKE_CURRENT_BINARY_DIR}/render-smoke.exr")
set_tests_properties(penumbra_render_exr_stats PROPERTIES
    PASS_REGULAR_EXPRESSION "gpu main +[0-9.]+ ms")
add_test(NAME penumbra_render_rejects_bad_extension
    COMMAND penumbra-render --width 16 --height 16 -o "${CMAKE_CURRENT_BINARY_DIR}/render.bmpx")
set_tests_properties(penumbra_render_rejects_bad_extension PROPERTIES WILL_FAIL TRUE)

# The shutter-exact velocity source from the command line, and the reference report.
add_test(NAME penumbra_render_shutter_velocity
    COMMAND penumbra-render --width 160 --height 90 --time 1.3 --velocity shutter
            -o "${CMAKE_CURRENT_BINARY_DIR}/render-shutter.png")
add_test(NAME penumbra_render_reference_report
    COMMAND penumbra-render --width 96 --height 54 --time 1.3 --reference --accumulate 8
            -o "${CMAKE_CURRENT_BINARY_DIR}/render-reference.png")
set_tests_properties(penumbra_render_reference_report PROPERTIES
    PASS_REGULAR_EXPRESSION "shadow all lights: [0-9]+ px compared, misclassified [0-9.]+ %.*PSNR final \\(blurred\\): display [0-9.]+ dB")
