# cmake -DBUILD_DIR=... -DWORK=... -P CheckDebianPackage.cmake: `cpack -G DEB` on the build
# folder, then the package's file list must hold the programs, the shaders and the CMake package.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND cpack -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK}"
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT code EQUAL 0)
    message(FATAL_ERROR "cpack failed (${code}):\n${out}\n${err}")
endif()
file(GLOB debs "${WORK}/penumbra_*.deb")
list(LENGTH debs count)
if(NOT count EQUAL 1)
    message(FATAL_ERROR "expected one penumbra_*.deb in ${WORK}, found ${count}:\n${out}")
endif()
execute_process(COMMAND dpkg-deb --contents ${debs} OUTPUT_VARIABLE contents RESULT_VARIABLE code)
execute_process(COMMAND dpkg-deb --field ${debs} Depends OUTPUT_VARIABLE depends)
foreach(path ./usr/bin/penumbra-render ./usr/bin/penumbra-view ./usr/bin/penumbra-info
        ./usr/share/penumbra/shaders/phong.frag ./usr/share/penumbra/assets/demo/demo.gltf
        ./usr/lib/cmake/Penumbra/PenumbraConfig.cmake ./usr/include/penumbra/scenegraph/Scene.h)
    string(FIND "${contents}" "${path}" at)
    if(at EQUAL -1)
        message(FATAL_ERROR "${debs} lacks ${path}:\n${contents}")
    endif()
endforeach()
# dpkg-shlibdeps found the run-time libraries (GLEW at least, which every renderer program uses).
if(NOT depends MATCHES "libglew")
    message(FATAL_ERROR "${debs}: Depends has no libglew: '${depends}'")
endif()
message(STATUS "${debs}: programs, shaders, assets and the CMake package; Depends: ${depends}")
