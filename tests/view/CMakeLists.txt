# The viewer in a real window: penumbra-view under Xvfb (GLX on Mesa's llvmpipe) renders a few
# frames of a sample scene, saves them through its own screenshot path, and the images are
# compared with penumbra-render's (EGL) of the same camera, size and time. A run that gets no
# display or context fails; nothing here skips.
add_executable(penumbra-view-image-compare ImageCompare.cpp)
target_link_libraries(penumbra-view-image-compare PRIVATE render_image CLI11::CLI11)

# The viewer's GL-free parts (clock, camera controller, path recorder, the background scene
# load, the settings panel's model and widgets), no display needed.
add_executable(penumbra-view-parts-tests
    ViewerPartsTest.cpp
    SceneLoadJobTest.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/AnimationClock.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/CameraController.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/ClipMenu.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/PathRecorder.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/SceneLoadJob.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/SettingsPanelModel.cpp
    # The settings widgets drawn into a headless Dear ImGui frame (no backend, no GL).
    SettingsWidgetsTest.cpp
    ${PROJECT_SOURCE_DIR}/apps/view/SettingsWidgets.cpp)
target_include_directories(penumbra-view-parts-tests PRIVATE ${PROJECT_SOURCE_DIR}/apps/view)
target_include_directories(penumbra-view-parts-tests SYSTEM PRIVATE "${PENUMBRA_IMGUI_INCLUDE}")
target_link_libraries(penumbra-view-parts-tests PRIVATE render_core scenegraph doctest::doctest
    Threads::Threads
    "${PENUMBRA_IMGUI_LIBRARY}" "${PENUMBRA_STB_LIBRARY}")
target_compile_definitions(penumbra-view-parts-tests PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    PENUMBRA_SAMPLE_ASSETS="${PENUMBRA_SAMPLE_ASSETS}")
if(PENUMBRA_SAMPLE_ASSETS)
    target_compile_definitions(penumbra-view-parts-tests PRIVATE PENUMBRA_HAVE_SAMPLE_ASSETS)
endif()
add_test(NAME view_parts COMMAND penumbra-view-parts-tests)

find_program(PENUMBRA_XVFB_RUN xvfb-run) # packages xvfb and xauth
if(NOT PENUMBRA_XVFB_RUN)
    set(PENUMBRA_XVFB_RUN "xvfb-run-not-found") # the tests then fail and say so
endif()

# Small windows: llvmpipe is slow. 400 wide leaves 150 pixels right of the 250-pixel panel.
set(view_test_common
    -DXVFB_RUN=${PENUMBRA_XVFB_RUN}
    -DVIEWER=$<TARGET_FILE:penumbra-view>
    -DRENDER=$<TARGET_FILE:penumbra-render>
    -DCOMPARE=$<TARGET_FILE:penumbra-view-image-compare>
    -DSCENE=${PENUMBRA_DEFAULT_SCENE}
    -DSHADERS=${PENUMBRA_SHADER_DIR}
    -DWIDTH=400 -DHEIGHT=240 -DPANEL_WIDTH=250)
set(view_test_script "${CMAKE_CURRENT_SOURCE_DIR}/RunViewerTest.cmake")

# The file's camera at t = 1 s (animated objects, so motion blur is part of the match).
add_test(NAME view_matches_headless_file_camera
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=png -DCAMERA=0 -DTIME=1
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/file-camera -P ${view_test_script})
# The viewer's own camera framing the bounds, against penumbra-render --camera -1.
add_test(NAME view_matches_headless_framing
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=png -DCAMERA=-1 -DTIME=0.5
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/framing -P ${view_test_script})
# The EXR screenshot (linear HDR) against penumbra-render's EXR.
add_test(NAME view_exr_screenshot_matches_headless
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=exr -DCAMERA=0 -DTIME=1
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/exr -P ${view_test_script})
# A file that does not load: a message naming it and exit code 1, no crash.
add_test(NAME view_reports_bad_file
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=bad-file -DCAMERA=0 -DTIME=0
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad-file -P ${view_test_script})
# A shader that does not compile: shown in the window and on stderr, exit code 1, no crash.
add_test(NAME view_reports_shader_error
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=shader-error -DCAMERA=0 -DTIME=0
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shader-error -P ${view_test_script})
# Keys, mouse and a window resize through synthetic X input (xdotool): frame, orbit, resize.
add_test(NAME view_keys_mouse_resize
    COMMAND ${PENUMBRA_XVFB_RUN} -a -f ${CMAKE_CURRENT_BINARY_DIR}/input-Xauthority
            -s "-screen 0 800x600x24" bash ${CMAKE_CURRENT_SOURCE_DIR}/input_test.sh $<TARGET_FILE:penumbra-view>
            $<TARGET_FILE:penumbra-render> $<TARGET_FILE:penumbra-view-image-compare>
            ${PENUMBRA_DEFAULT_SCENE} ${CMAKE_CURRENT_BINARY_DIR}/input)
# A shadow size for a light the start-up scene does not have: refused once it is loaded (exit 2).
add_test(NAME view_refuses_light_shadow_size_for_missing_light
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${PENUMBRA_XVFB_RUN};-a;-f;${CMAKE_CURRENT_BINARY_DIR}/light9-Xauthority;-s;-screen 0 640x480x24;$<TARGET_FILE:penumbra-view>;--width;64;--height;64;--light-shadow-size;9=512;--frames;1;--screenshot;${CMAKE_CURRENT_BINARY_DIR}/light9.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --light-shadow-size: shadows.mapSizePerLight: light 9 but the scene has 2 lights \\(0..1\\)"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
# --animation: the viewer plays the chosen clip as penumbra-render does (with all clips the
# frame differs: the node Left has sunk, so the framing differs too); an unknown clip is refused
# once the scene is loaded, listing the clips (exit 2).
add_test(NAME view_plays_chosen_clip
    COMMAND ${CMAKE_COMMAND} ${view_test_common} -DMODE=png -DCAMERA=-1 -DTIME=1
            -DSCENE=${PROJECT_SOURCE_DIR}/tests/data/animation/clips.gltf
            "-DEXTRA_ARGS=--animation;Turn" -DWINDOW=OFF
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/clip -P ${view_test_script})
add_test(NAME view_refuses_unknown_clip
    COMMAND ${CMAKE_COMMAND} "-DCOMMAND=${PENUMBRA_XVFB_RUN};-a;-f;${CMAKE_CURRENT_BINARY_DIR}/clip-Xauthority;-s;-screen 0 640x480x24;$<TARGET_FILE:penumbra-view>;${PROJECT_SOURCE_DIR}/tests/data/animation/clips.gltf;--width;64;--height;64;--animation;Walk;--frames;1;--screenshot;${CMAKE_CURRENT_BINARY_DIR}/clip-never.png"
            -DEXPECT_EXIT=2 "-DEXPECT_OUTPUT=error: --animation Walk: no animation named 'Walk' \\(the scene's animations: 0: Rise, 1 s; 1: Turn, 2 s; 2: Sink, 1 s; or all, none\\)"
            -P ${PROJECT_SOURCE_DIR}/tests/RunAndExpect.cmake)
# One Xvfb at a time: two `xvfb-run -a` starting together can pick the same display number.
set_tests_properties(view_plays_chosen_clip view_refuses_unknown_clip
    view_matches_headless_file_camera view_matches_headless_framing
    view_refuses_light_shadow_size_for_missing_light
    view_exr_screenshot_matches_headless view_reports_bad_file view_reports_shader_error
    view_keys_mouse_resize PROPERTIES TIMEOUT 300 RESOURCE_LOCK penumbra_xvfb)
