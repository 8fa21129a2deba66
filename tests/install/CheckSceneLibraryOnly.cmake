# cmake -DSOURCE_DIR=... -DWORK=... -P CheckSceneLibraryOnly.cmake: configuring with
# PENUMBRA_BUILD_RENDERER=OFF must work with every GL package hidden from CMake (OpenGL, EGL,
# GLEW, GLFW, Embree), and must define the scene library and penumbra-info but no renderer.
file(REMOVE_RECURSE "${WORK}")
execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${WORK}"
        -DPENUMBRA_BUILD_RENDERER=OFF -DPENUMBRA_BUILD_TESTS=OFF
        -DCMAKE_DISABLE_FIND_PACKAGE_OpenGL=ON -DCMAKE_DISABLE_FIND_PACKAGE_GLEW=ON
        -DCMAKE_DISABLE_FIND_PACKAGE_glfw3=ON -DCMAKE_DISABLE_FIND_PACKAGE_embree=ON
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "scene-library-only configure failed (${code}):\n${out}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build "${WORK}" --target help OUTPUT_VARIABLE targets)
foreach(target scenegraph penumbra-info)
    if(NOT targets MATCHES "\\.\\.\\. ${target}\n")
        message(FATAL_ERROR "no ${target} target in the scene-library-only build:\n${targets}")
    endif()
endforeach()
foreach(target render penumbra-render penumbra-view)
    if(targets MATCHES "\\.\\.\\. ${target}\n")
        message(FATAL_ERROR "the scene-library-only build defines ${target}")
    endif()
endforeach()
message(STATUS "scene library and penumbra-info configure with no GL package")
