# Camera-path sequences and scene tests. penumbra-scenetest-tests needs no GL context (metrics,
# heat maps, suites, JUnit, frame ranges); penumbra-sequence-gl-tests and the penumbra-render
# runs below do (Mesa's EGL in CI: no context is a failure, never a skip).
set(scenetest_data "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(run_scene_test "${CMAKE_CURRENT_SOURCE_DIR}/RunSceneTest.cmake")
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")

add_executable(penumbra-scenetest-tests ${PROJECT_SOURCE_DIR}/tests/cpu/main.cpp
    RenderingDocsTest.cpp
    SceneTestLibraryTest.cpp
    SettingsSchemaTest.cpp)
target_link_libraries(penumbra-scenetest-tests PRIVATE render_sequence scenegraph penumbra_cli
    doctest::doctest nlohmann_json::nlohmann_json)
target_compile_definitions(penumbra-scenetest-tests PRIVATE
    PENUMBRA_ASSET_DIR="${PENUMBRA_ASSET_DIR}"
    PENUMBRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    PENUMBRA_SCENETEST_DATA="${scenetest_data}"
    PENUMBRA_RENDERING_DOC="${PROJECT_SOURCE_DIR}/docs/rendering.md")
doctest_discover_tests(penumbra-scenetest-tests TEST_PREFIX "scenetest: ")

add_executable(penumbra-sequence-gl-tests ${PROJECT_SOURCE_DIR}/tests/cpu/main.cpp
    SequenceGLTest.cpp
    ${PROJECT_SOURCE_DIR}/apps/render/SequenceRenderer.cpp)
target_include_directories(penumbra-sequence-gl-tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/render)
target_link_libraries(penumbra-sequence-gl-tests PRIVATE render render_platform render_sequence
    scenegraph doctest::doctest)
target_compile_definitions(penumbra-sequence-gl-tests PRIVATE
    PENUMBRA_ASSET_DIR="${PENUMBRA_ASSET_DIR}"
    PENUMBRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}"
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
if(PENUMBRA_SAMPLE_ASSETS)
    target_compile_definitions(penumbra-sequence-gl-tests PRIVATE PENUMBRA_HAVE_SAMPLE_ASSETS)
endif()
doctest_discover_tests(penumbra-sequence-gl-tests TEST_PREFIX "sequence: ")

# --frames A:B through the CLI: the same names and bytes as the full run, for a JSON path and
# for the glTF camera's own animation.
add_test(NAME "penumbra-render path frames 5 to 8 equal the full run"
    COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:penumbra-render> -DOUT=${out}/path-json
            "-DARGS=--path;${PENUMBRA_ASSET_DIR}/paths/demo_orbit.json;--fps;1;--width;96;--height;54;--quiet"
            -DFIRST=5 -DLAST=8 -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareSequenceRuns.cmake)
add_test(NAME "penumbra-render gltf camera animation frames 3 to 4 equal the full run"
    COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:penumbra-render> -DOUT=${out}/path-gltf
            "-DARGS=--path;gltf;--fps;2;--width;96;--height;54;--quiet"
            -DFIRST=3 -DLAST=4 -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareSequenceRuns.cmake)
add_test(NAME "penumbra-render path reports a bad path file with its keyframe and field"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--path;${scenetest_data}/bad_path.json;-o;${out}/bad/f_%d.png"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=error: .*bad_path.json: keyframe 1: field 'yfov'"
            -P ${run_scene_test})
add_test(NAME "penumbra-render path says clearly when ffmpeg is missing"
    COMMAND ${CMAKE_COMMAND} -DENV_PATH=/nonexistent
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--path;gltf;--fps;1;--width;32;--height;18;--quiet;-o;${out}/video/f_%02d.png;--video;${out}/video/v.mp4"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=ffmpeg is not on PATH, so no video was made"
            "-DEXPECT_FILES=${out}/video/f_00.png" -DCLEAN=${out}/video -P ${run_scene_test})

# --animation (docs/animation.md): an unknown clip is a usage error listing the clips; the
# suite's "animation" field renders what the command line renders (the references of
# data/clips_suite.json are `penumbra-render --animation ... --compare REF --update` frames), and
# a frame with other clips differs from the reference.
set(clips_scene "${PROJECT_SOURCE_DIR}/tests/data/animation/clips.gltf")
set(clips_frame --camera;-1;--time;1;--width;64;--height;48;--shadow-size;256)
add_test(NAME "penumbra-render animation refuses an unknown clip and lists the clips"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;${clips_scene};--animation;Rise,Jump;-o;${out}/never.png"
            -DEXPECT_EXIT=2
            "-DEXPECT_OUTPUT=^error: --animation Rise,Jump: no animation named 'Jump' \\(the scene's animations: 0: Rise, 1 s; 1: Turn, 2 s; 2: Sink, 1 s; or all, none\\)\n$"
            -P ${run_scene_test})
add_test(NAME "penumbra-render animation is refused with a suite"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${scenetest_data}/clips_suite.json;--animation;0"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --animation is not used with --suite"
            -P ${run_scene_test})
add_test(NAME "penumbra-render animation Turn matches the suite's reference"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;${clips_scene};${clips_frame};--animation;1;--max-rmse;0;--compare;${scenetest_data}/clips_suite/turn.png;-o;${out}/clips-turn/render.png"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=PASS .*RMSE 0.00000" -DCLEAN=${out}/clips-turn
            -P ${run_scene_test})
add_test(NAME "penumbra-render all animations differ from the Turn reference"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;${clips_scene};${clips_frame};--compare;${scenetest_data}/clips_suite/turn.png;-o;${out}/clips-all/render.png"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=FAIL .*fail: RMSE" -DCLEAN=${out}/clips-all
            -P ${run_scene_test})
add_test(NAME "penumbra-render suite plays each case's clips"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${scenetest_data}/clips_suite.json;--output-dir;${out}/clips-suite"
            -DEXPECT_EXIT=2
            "-DEXPECT_OUTPUT=PASS  turn t=1: RMSE 0.00000.*PASS  sink-rise t=1: RMSE 0.00000.*PASS  all t=1: RMSE 0.00000.*ERROR unknown t=1: animation: no animation named 'Jump' \\(the scene's animations: 0: Rise, 1 s; 1: Turn, 2 s; 2: Sink, 1 s; or all, none\\).*suite clips: 3 passed, 0 failed, 1 errors"
            -DCLEAN=${out}/clips-suite -P ${run_scene_test})
# The job-script helpers penumbra-slurm uses (docs/farms.md): the range, the check that names
# missing frames, the merge that turns a missing task report into an error. No GL needed.
add_test(NAME "penumbra-render print-frames gives the range of the sequence"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--path;${PENUMBRA_ASSET_DIR}/paths/demo_orbit.json;--fps;4;--frames;40:;-o;${out}/print/f_%02d.png;--print-frames"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=^40 47\n$" -P ${run_scene_test})
add_test(NAME "penumbra-render check-frames names the missing frames and exits 1"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--path;${PENUMBRA_ASSET_DIR}/paths/demo_orbit.json;--fps;1;--frames;2:4;-o;${out}/check-missing/f_%02d.png;--check-frames"
            -DEXPECT_EXIT=1
            "-DEXPECT_OUTPUT=error: 3 of the 3 frames 2..4 are missing, e.g. [^ ]*check-missing/f_02.png; missing frames: 2 3 4"
            -DCLEAN=${out}/check-missing -P ${run_scene_test})
add_test(NAME "penumbra-render merge-junit counts a missing task report as an error"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--merge-junit;${out}/merge/task_0.xml;--junit;${out}/merge/junit.xml"
            -DEXPECT_EXIT=2
            "-DEXPECT_OUTPUT=ERROR task_0 report: [^\n]*task_0.xml: cannot read the JUnit report.*suite merged: 0 passed, 0 failed, 1 errors"
            -DMATCH_FILE=${out}/merge/junit.xml "-DMATCH_REGEX=tests=\"1\" failures=\"0\" errors=\"1\""
            -DCLEAN=${out}/merge -P ${run_scene_test})

# --compare: a passing frame, a failing one (heat map written, exit 1), a corrupt reference.
set(reference0 "${PENUMBRA_ASSET_DIR}/suites/demo_suite/file-camera_0.png")
add_test(NAME "penumbra-render compare passes against its own reference"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--width;160;--height;90;--shadow-size;512;--compare;${reference0};-o;${out}/compare-pass/render.png"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=PASS .*RMSE 0.00000"
            "-DEXPECT_FILES=${out}/compare-pass/render.png;${out}/compare-pass/render.diff.png"
            -DCLEAN=${out}/compare-pass -P ${run_scene_test})
add_test(NAME "penumbra-render compare fails a moved frame with a heat map and exit 1"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--width;160;--height;90;--shadow-size;512;--time;1.0;--compare;${reference0};-o;${out}/compare-fail/render.png;--diff;${out}/compare-fail/heat.png"
            -DEXPECT_EXIT=1 "-DEXPECT_OUTPUT=FAIL .*fail: RMSE [0-9.]+ > 0.01000"
            "-DEXPECT_FILES=${out}/compare-fail/heat.png" -DCLEAN=${out}/compare-fail
            -P ${run_scene_test})
add_test(NAME "penumbra-render compare reports a corrupt reference and exits 2"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--width;160;--height;90;--compare;${scenetest_data}/corrupt.png;-o;${out}/compare-corrupt/render.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=corrupt.png: cannot read the reference image"
            -P ${run_scene_test})

# Suites: our own demo suite passes (dogfooding); a suite with one case per outcome reports
# them in the summary and the JUnit file.
add_test(NAME "penumbra-render runs the demo suite and it passes"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${PENUMBRA_ASSET_DIR}/suites/demo_suite.json;--output-dir;${out}/demo-suite;--junit;${out}/demo-suite/junit.xml"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=suite demo: 4 passed, 0 failed, 0 errors"
            "-DEXPECT_FILES=${out}/demo-suite/orbit-path.png;${out}/demo-suite/orbit-path.diff.png"
            -DMATCH_FILE=${out}/demo-suite/junit.xml
            "-DMATCH_REGEX=<testsuite name=\"demo\" tests=\"4\" failures=\"0\" errors=\"0\""
            -DCLEAN=${out}/demo-suite -P ${run_scene_test})
# The animation suite: skinned, morphed and instanced sample models (outside the repository,
# found through PENUMBRA_SAMPLE_ASSETS) against their references.
if(PENUMBRA_SAMPLE_ASSETS)
    add_test(NAME "penumbra-render runs the animation suite and it passes"
        COMMAND ${CMAKE_COMMAND}
                "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${PENUMBRA_ASSET_DIR}/suites/animation_suite.json;--output-dir;${out}/animation-suite"
                -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=suite animation: 7 passed, 0 failed, 0 errors"
                -DCLEAN=${out}/animation-suite -P ${run_scene_test})
    set_tests_properties("penumbra-render runs the animation suite and it passes" PROPERTIES
        ENVIRONMENT "PENUMBRA_SAMPLE_ASSETS=${PENUMBRA_SAMPLE_ASSETS}")
endif()
add_test(NAME "penumbra-render suite reports a pass, a failure and an error in JUnit"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${scenetest_data}/failing_suite.json;--output-dir;${out}/failing-suite;--junit;${out}/failing-suite/junit.xml"
            -DEXPECT_EXIT=2
            "-DEXPECT_OUTPUT=PASS  passes t=0.*FAIL  moved t=1: RMSE.*ERROR corrupt t=0: .*corrupt.png: cannot read the reference image.*suite failing: 1 passed, 1 failed, 1 errors"
            "-DEXPECT_FILES=${out}/failing-suite/moved.diff.png"
            -DMATCH_FILE=${out}/failing-suite/junit.xml
            "-DMATCH_REGEX=tests=\"3\" failures=\"1\" errors=\"1\".*<failure message=\"RMSE.*<error message=\"[^\"]*corrupt.png"
            -DCLEAN=${out}/failing-suite -P ${run_scene_test})
# --update writes references into the build tree, so the suite is generated there.
file(WRITE "${out}/update_suite.json" "{\"cases\": [{\"name\": \"still\", \"scene\": \"${PENUMBRA_DEFAULT_SCENE}\", \"settings\": {\"width\": 64, \"height\": 36}, \"reference\": \"update-refs/still.png\"}]}\n")
add_test(NAME "penumbra-render suite update rewrites the references"
    COMMAND ${CMAKE_COMMAND}
            "-DCOMMAND=$<TARGET_FILE:penumbra-render>;--suite;${out}/update_suite.json;--update;--output-dir;${out}/update-suite"
            -DEXPECT_EXIT=0 "-DEXPECT_OUTPUT=updated .*update-refs/still.png.*references updated"
            "-DEXPECT_FILES=${out}/update-refs/still.png" -DCLEAN=${out}/update-refs
            -P ${run_scene_test})

# CTest splits names at ';' (see tests/cpu): refuse them here too.
foreach(source IN ITEMS RenderingDocsTest.cpp SceneTestLibraryTest.cpp SequenceGLTest.cpp)
    file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/${source}" bad REGEX "TEST_CASE\\(\"[^\"]*\\;")
    if(bad)
        message(FATAL_ERROR "${source}: a test name contains ';': ${bad}")
    endif()
endforeach()

# render/sequence is the GL-free half: no GL header, directly or through a render/ header.
add_test(NAME "render/sequence has no GL includes"
    COMMAND ${CMAKE_COMMAND} -DDIR=${PROJECT_SOURCE_DIR}/render/sequence
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckGlFree.cmake)

# The settings table in docs/rendering.md is the schema's (penumbra-render --settings-markdown).
# The limits its prose quotes (shadow maps, point shadows, cluster grid, cascades, constant light
# count) are checked against the code's constants by RenderingDocsTest.cpp ("scenetest: docs/...").
add_test(NAME "docs/rendering.md's settings table matches the settings schema"
    COMMAND ${CMAKE_COMMAND} -DRENDER=$<TARGET_FILE:penumbra-render>
            -DDOC=${PROJECT_SOURCE_DIR}/docs/rendering.md
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSettingsDocs.cmake)
