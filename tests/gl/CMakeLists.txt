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
    DeformationModelsGLTest.cpp
    AdaptivePcfGLTest.cpp
    ReferenceGLTest.cpp
    ReferenceImagesGLTest.cpp
    ClusteredLightsGLTest.cpp
    ContextGLTest.cpp
    CullingGLTest.cpp
    DepthPrecisionGLTest.cpp
    StabilityGLTest.cpp
    StabilityBlurShadowGLTest.cpp
    GoldenGLTest.cpp
    ImageOutputGLTest.cpp
    MaterialGLTest.cpp
    MaterialLayersGLTest.cpp
    MaterialTexturesGLTest.cpp
    SpecularTailGLTest.cpp
    TextureMipLevelsGLTest.cpp
    PeerScene.cpp
    PeerTargets.cpp
    ThreeJsComparison.cpp
    PeerFiguresTest.cpp
    PeerTargetsTest.cpp
    BlurTestScene.cpp
    MotionBlurGLTest.cpp
    MotionBlurTilesGLTest.cpp
    MotionSceneGLTest.cpp
    PhongGLTest.cpp
    PointsLinesGLTest.cpp
    RenderSettingsTest.cpp
    ShaderGLTest.cpp
    ShaderVariantGLTest.cpp
    LightClustersTest.cpp
    LightTableTest.cpp
    GpuSceneHandleGLTest.cpp
    ShadowFrustumTest.cpp
    ShadowCascadesTest.cpp
    ShadowGLTest.cpp
    ShadowCascadesGLTest.cpp
    PointShadowsGLTest.cpp
    WorkSkippingGLTest.cpp
    DirectOutputGLTest.cpp
    FrameMeasurementGLTest.cpp
    AnisotropyGLTest.cpp
    QuantizedGLTest.cpp
)
target_link_libraries(penumbra-gl-tests PRIVATE render render_benchmark render_reference render_platform render_sequence scenegraph
    nlohmann_json::nlohmann_json
    doctest::doctest)
target_compile_definitions(penumbra-gl-tests PRIVATE
    PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}"
    PENUMBRA_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    PENUMBRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
# The tests over Khronos sample models are only built with the folder (configure's summary
# lists them when it is not set); DeformationGLTest compiles its cases out the same way, and
# DeformationModelsGLTest covers skinning, morphing and instancing on committed models either way.
if(PENUMBRA_SAMPLE_ASSETS)
    target_sources(penumbra-gl-tests PRIVATE PeerComparisonGLTest.cpp TextureTransformGLTest.cpp)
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

# Settings the command line cannot use are usage errors (exit 2) with a message, never ignored.
set(run_and_expect ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
add_test(NAME "penumbra-render refuses two values for the ambient colour"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--ambient;0.1;0.2"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--ambient: expected 1 value \\(grey\\) or 3 \\(r g b\\), got 2"
            -P ${run_and_expect})
add_test(NAME "penumbra-render refuses a shadow size for a light the scene does not have"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--light-shadow-size;9=512;-o;${CMAKE_CURRENT_BINARY_DIR}/light9.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --light-shadow-size: shadows.mapSizePerLight: light 9 but the scene has 2 lights \\(0..1\\)"
            -P ${run_and_expect})
add_test(NAME "penumbra-render refuses --still with --path"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--still;--path;gltf"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --still renders a single frame without motion; --path renders"
            -P ${run_and_expect})
add_test(NAME "penumbra-render refuses --still with --compare"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--still;--compare;ref.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --still renders a single frame without motion; --compare renders"
            -P ${run_and_expect})
add_test(NAME "penumbra-render refuses settings flags with --suite"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;suite.json;--pcf;hw"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --pcf is not used with --suite: each case takes its settings from the suite file"
            -P ${run_and_expect})
add_test(NAME "penumbra-render lists an enum flag's choices by name"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--pcf;grid5"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--pcf: grid5 not in \\{hw,grid4,grid16,grid64,poisson,nearest\\}"
            -P ${run_and_expect})
add_test(NAME "penumbra-view takes the same settings flags and ranges"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-view>;--blur-tile;2"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=--blur-tile: motionBlur.tileSize = 2 is outside 4..256"
            -P ${run_and_expect})

# The shutter-exact velocity source from the command line, and the reference report.
add_test(NAME penumbra_render_shutter_velocity
    COMMAND penumbra-render --width 160 --height 90 --time 1.3 --velocity shutter
            -o "${CMAKE_CURRENT_BINARY_DIR}/render-shutter.png")
add_test(NAME penumbra_render_reference_report
    COMMAND penumbra-render --width 96 --height 54 --time 1.3 --reference --accumulate 8
            -o "${CMAKE_CURRENT_BINARY_DIR}/render-reference.png")
set_tests_properties(penumbra_render_reference_report PROPERTIES
    PASS_REGULAR_EXPRESSION "shadow all lights: [0-9]+ px compared, misclassified [0-9.]+ %.*PSNR final \\(blurred\\): display [0-9.]+ dB")

# KHR_materials_variants on the command line: an unknown name lists the file's variants (before
# any GL context is made).
add_test(NAME "penumbra-render --variant: an unknown name lists the file's variants"
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:penumbra-render>;${PROJECT_SOURCE_DIR}/tests/data/materials/VariantsSphere.gltf;--variant;purple;-o;${CMAKE_CURRENT_BINARY_DIR}/variant.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --variant: .*VariantsSphere.gltf: material variant 'purple' is not in the file \\(its variants: 'red', 'green', 'blue'\\)"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
