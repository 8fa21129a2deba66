# One viewer test (cmake -P): run penumbra-view under Xvfb in batch mode, run penumbra-render
# with the same scene, camera, size and time, compare.
#
# MODE png:      the rendered screenshot equals the headless PNG, and the window screenshot
#                (panel included) equals it right of the panel and differs on the panel.
# MODE exr:      the EXR screenshot (linear HDR) equals the headless EXR.
# MODE bad-file: a missing scene gives exit code 1 and a message naming the file.
# MODE shader-error: a broken shader is reported (stderr, window), no crash, exit code 1.
# EXTRA_ARGS (optional, a ;-list) go to both programs (e.g. --animation;Turn); WINDOW=OFF skips
# the window screenshot and its checks (for scenes whose background the panel does not change
# enough).
#
# Tolerance (8-bit levels per channel). Xvfb's GLX is always Mesa's software rasteriser; when
# penumbra-render's EGL context is llvmpipe too, both run the same driver code on the same
# commands and the measured difference is 0, so the limit is max 1, mean 0.01 level: tight
# enough to catch a frame without motion blur (measured against the demo at t = 1: max 11,
# mean 0.08) or one frame of time off (max 182, mean 2.2). When EGL picks a GPU instead, the
# golden tests' limits apply (max 80, mean 0.3, docs/rendering.md): silhouettes and
# shadow-texel edges may land on the other side of a pixel centre on another driver.
foreach(variable XVFB_RUN VIEWER RENDER COMPARE SCENE SHADERS WIDTH HEIGHT PANEL_WIDTH MODE
                 CAMERA TIME WORK)
    if(NOT DEFINED ${variable})
        message(FATAL_ERROR "RunViewerTest.cmake: -D${variable}=... is missing")
    endif()
endforeach()
if(NOT EXISTS "${XVFB_RUN}")
    message(FATAL_ERROR "xvfb-run was not found (install the packages xvfb and xauth): the "
        "viewer test needs an X display and does not skip without one")
endif()
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

set(frames 3)
# Our own authority file (-f): xvfb-run then has no temporary folder to remove, and its
# clean-up failing ("problem while cleaning up temporary directory", exit 5, seen once under
# load) can no longer replace the viewer's exit code.
set(xvfb ${XVFB_RUN} -a -f "${WORK}/Xauthority" -s "-screen 0 1024x768x24")

function(run_checked description)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out
                    ERROR_VARIABLE err TIMEOUT 240)
    message(STATUS "${description}: exit ${result}\n${out}${err}")
    if(NOT result EQUAL 0)
        message(FATAL_ERROR "${description} failed (exit ${result})")
    endif()
endfunction()

if(MODE STREQUAL "bad-file")
    execute_process(
        COMMAND ${xvfb} "${VIEWER}" "${WORK}/missing.gltf" --width ${WIDTH} --height ${HEIGHT}
                --frames 1 --screenshot "${WORK}/never.png"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
    message(STATUS "viewer on a missing file: exit ${result}\n${out}${err}")
    if(NOT result EQUAL 1)
        message(FATAL_ERROR "expected exit code 1 for a missing scene, got ${result}")
    endif()
    if(NOT err MATCHES "cannot open .*missing.gltf")
        message(FATAL_ERROR "expected 'cannot open ...missing.gltf' on stderr")
    endif()
    if(EXISTS "${WORK}/never.png")
        message(FATAL_ERROR "a screenshot was written although the scene did not load")
    endif()
    return()
endif()

if(MODE STREQUAL "shader-error")
    # A copy of the shaders with a syntax error in the main pass: the viewer must keep running,
    # show the driver's message (file and line) in the window and on stderr, and exit 1.
    file(COPY "${SHADERS}/" DESTINATION "${WORK}/shaders")
    file(APPEND "${WORK}/shaders/phong.frag" "\nthis is not GLSL;\n")
    execute_process(
        COMMAND ${xvfb} "${VIEWER}" "${SCENE}" --width ${WIDTH} --height ${HEIGHT} --frames 3
                --shaders "${WORK}/shaders" --window-screenshot "${WORK}/window.png"
        RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
    message(STATUS "viewer with a broken shader: exit ${result}\n${out}${err}")
    if(NOT result EQUAL 1)
        message(FATAL_ERROR "expected exit code 1 after a shader error, got ${result}")
    endif()
    if(NOT err MATCHES "phong\\.frag:[0-9]+: .*error")
        message(FATAL_ERROR "expected the driver's error located as phong.frag:LINE on stderr")
    endif()
    if(NOT EXISTS "${WORK}/window.png")
        message(FATAL_ERROR "the window (with the error in the panel) was not saved")
    endif()
    return()
endif()

set(extension ${MODE})
set(viewer_args "${SCENE}" --width ${WIDTH} --height ${HEIGHT} --camera ${CAMERA}
    --time ${TIME} --frames ${frames} --screenshot "${WORK}/view.${extension}" ${EXTRA_ARGS})
if(NOT DEFINED WINDOW)
    set(WINDOW ON)
endif()
if(MODE STREQUAL "png" AND WINDOW)
    list(APPEND viewer_args --window-screenshot "${WORK}/window.png")
endif()
run_checked("penumbra-view under Xvfb" ${xvfb} "${VIEWER}" ${viewer_args})
# penumbra-render's default --fps 30 is the viewer's: its previous frame is 1/30 s earlier.
execute_process(COMMAND "${RENDER}" "${SCENE}" --width ${WIDTH} --height ${HEIGHT}
    --camera ${CAMERA} --time ${TIME} --stats -o "${WORK}/headless.${extension}" ${EXTRA_ARGS}
    RESULT_VARIABLE result OUTPUT_VARIABLE render_out ERROR_VARIABLE render_err TIMEOUT 240)
message(STATUS "penumbra-render: exit ${result}\n${render_out}${render_err}")
if(NOT result EQUAL 0)
    message(FATAL_ERROR "penumbra-render failed (exit ${result})")
endif()
if(render_out MATCHES "llvmpipe")
    set(max_levels 1)
    set(mean_levels 0.01)
else()
    set(max_levels 80)
    set(mean_levels 0.3)
endif()
message(STATUS "tolerance: max ${max_levels}, mean ${mean_levels} levels")

if(MODE STREQUAL "exr")
    # Linear values; the compare tool counts 1/255 as one level, so the same limits apply.
    run_checked("EXR screenshot vs headless" "${COMPARE}" "${WORK}/view.exr"
        "${WORK}/headless.exr" --max ${max_levels} --mean ${mean_levels})
    return()
endif()

run_checked("screenshot vs headless" "${COMPARE}" "${WORK}/view.png" "${WORK}/headless.png"
    --max ${max_levels} --mean ${mean_levels})
if(NOT WINDOW)
    return()
endif()
math(EXPR right_of_panel "${PANEL_WIDTH} + 6")
run_checked("window right of the panel vs headless" "${COMPARE}" "${WORK}/window.png"
    "${WORK}/headless.png" --max ${max_levels} --mean ${mean_levels}
    --region ${right_of_panel} 0 ${WIDTH} ${HEIGHT})
# The panel covers the left PANEL_WIDTH pixels with a dark, 85% opaque window and text: it must
# change those pixels by far more than the tolerance above (measured: mean 51-73 levels).
run_checked("window on the panel differs from headless (the panel is drawn)" "${COMPARE}"
    "${WORK}/window.png" "${WORK}/headless.png" --expect-different 10
    --region 0 0 ${PANEL_WIDTH} ${HEIGHT})
