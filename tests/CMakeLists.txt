# Tests. tests/cpu needs no GL context; tests/gl does (Mesa's EGL in CI: a GL test that gets no
# context fails, it never skips). Tests that read ../shared-style sample models get the folder
# from PENUMBRA_SAMPLE_ASSETS.
include(doctest)

if(PENUMBRA_SAMPLE_ASSETS AND NOT IS_DIRECTORY "${PENUMBRA_SAMPLE_ASSETS}")
    message(FATAL_ERROR "PENUMBRA_SAMPLE_ASSETS is set to '${PENUMBRA_SAMPLE_ASSETS}', "
        "which is not a folder. Point it at a clone of KhronosGroup/glTF-Sample-Assets "
        "or leave it empty.")
endif()

add_subdirectory(cpu)
add_subdirectory(fuzz)
add_subdirectory(hostile)
if(PENUMBRA_BUILD_RENDERER AND PENUMBRA_BUILD_GL_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/gl/CMakeLists.txt")
    add_subdirectory(gl)
    add_subdirectory(robustness)
endif()
if(PENUMBRA_BUILD_RENDERER AND PENUMBRA_BUILD_GL_TESTS AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/view/CMakeLists.txt")
    add_subdirectory(view)
endif()
if(PENUMBRA_BUILD_RENDERER)
    add_subdirectory(image) # GL-free, but render/image is built with the renderer
    add_subdirectory(reference) # GL-free, but render/reference is built with the renderer
endif()
if(PENUMBRA_BUILD_RENDERER AND PENUMBRA_BUILD_GL_TESTS)
    add_subdirectory(scenetests)
    add_subdirectory(benchmark)
    add_subdirectory(install) # the installed package, used by a consumer project
    add_subdirectory(publishing) # glTF Transform and gltfpack outputs against their originals
    add_subdirectory(slurm) # penumbra-slurm on a one-node Slurm cluster started for the test
endif()
