# The last lines of configure: which test suites this build has, and for each one that is off
# (or will fail for a missing tool) why, so that a plain clone knows what it does not test.
# Included at the end of the top-level CMakeLists.txt.

set(_lines "")
macro(_suite name state reason)
    if("${reason}" STREQUAL "")
        string(APPEND _lines "  ${name}: ${state}\n")
    else()
        string(APPEND _lines "  ${name}: ${state} (${reason})\n")
    endif()
endmacro()

if(NOT PENUMBRA_BUILD_TESTS)
    _suite("Tests" OFF "PENUMBRA_BUILD_TESTS is off")
else()
    _suite("CPU tests (loader, scene graph, fuzz corpus replay)" ON "")
    set(_gl OFF)
    if(NOT PENUMBRA_BUILD_RENDERER)
        _suite("GL tests, benchmark, scene tests, viewer tests" OFF "PENUMBRA_BUILD_RENDERER is off")
    elseif(NOT PENUMBRA_BUILD_GL_TESTS)
        _suite("GL tests, benchmark, scene tests, viewer tests" OFF "PENUMBRA_BUILD_GL_TESTS is off")
    else()
        set(_gl ON)
        _suite("GL tests (committed models, tests/data/deformation included), benchmark, scene tests" ON
            "a GL test that gets no EGL context fails, it never skips")
        if(PENUMBRA_XVFB_RUN)
            _suite("Viewer tests" ON "xvfb-run: ${PENUMBRA_XVFB_RUN}")
        else()
            _suite("Viewer tests" "ON, but xvfb-run was not found" "they will fail: install xvfb and xauth (scripts/setup.sh)")
        endif()
    endif()
    if(PENUMBRA_SAMPLE_ASSETS)
        _suite("Sample-asset suites" ON "PENUMBRA_SAMPLE_ASSETS=${PENUMBRA_SAMPLE_ASSETS}")
    else()
        set(_left "penumbra-sample-tests (every sample model against its JSON)")
        if(_gl)
            string(APPEND _left "; GL: DeformationGLTest's 13 cases (the Khronos layer of skinning, "
                "morphing and instancing; DeformationModelsGLTest still runs), PeerComparisonGLTest, "
                "TextureTransformGLTest, the golden test's sample cases, the independent checks of the "
                "sample references (ReferenceImagesGLTest), the steady-state and "
                "resource-accounting sample models, the viewer's DamagedHelmet load; the animation "
                "scene-test suite; the publishing suite; the benchmark's lamp and stress scenes and "
                "the motion scene's Fox; penumbra-info's Fox clips and the camera path over "
                "MetalRoughSpheresNoTextures (the committed clips.gltf and 7 mm box still run)")
        endif()
        _suite("Sample-asset suites" OFF "PENUMBRA_SAMPLE_ASSETS not set. Not built or not run: ${_left}. Clone KhronosGroup/glTF-Sample-Assets and pass its folder, see README")
    endif()
    if(NOT _gl)
        _suite("Publishing suite" OFF "needs the GL tests")
    elseif(NOT PENUMBRA_SAMPLE_ASSETS)
        _suite("Publishing suite" OFF "PENUMBRA_SAMPLE_ASSETS not set")
    else()
        find_program(_node node)
        set(_tools "${PROJECT_SOURCE_DIR}/tools/publishing/node_modules")
        if(NOT _node)
            _suite("Publishing suite" "ON, but node was not found" "its tests will fail: scripts/setup.sh installs nodejs and npm")
        elseif(NOT IS_DIRECTORY "${_tools}/gltf-validator" OR NOT EXISTS "${_tools}/.bin/gltf-transform"
               OR NOT EXISTS "${_tools}/.bin/gltfpack")
            _suite("Publishing suite" "ON, but its npm tools are missing"
                "its tests will fail: run `npm ci` in tools/publishing (scripts/setup.sh does)")
        else()
            _suite("Publishing suite" ON "glTF Transform, gltfpack and glTF-Validator in tools/publishing")
        endif()
    endif()
    if(PENUMBRA_BUILD_FUZZERS)
        _suite("libFuzzer harnesses" ON "")
    else()
        _suite("libFuzzer harnesses" OFF "PENUMBRA_BUILD_FUZZERS is off: the saved corpora still replay; the `fuzz` preset builds them")
    endif()
endif()
message(STATUS "Test suites:\n${_lines}")
unset(_lines)
