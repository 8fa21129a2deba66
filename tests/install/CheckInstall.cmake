# cmake -DBUILD_DIR=... -DWORK=... -DCONSUMER_SOURCE=... -DLIBDIR=lib [-DCXX_FLAGS=...]
#   [-DCXX="ccache c++"] -P CheckInstall.cmake
include("${CMAKE_CURRENT_LIST_DIR}/RunChecked.cmake") # run(COMMAND ... [EXPECT regex])

file(REMOVE_RECURSE "${WORK}")
set(staged "${WORK}/staged")
set(prefix "${WORK}/prefix")
run(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${staged}")
# Moved after installing: nothing may point back at the install location or the source tree.
file(RENAME "${staged}" "${prefix}")

# The libraries carry the project's name: nothing in lib/ that another project's could replace.
file(GLOB libraries RELATIVE "${prefix}/${LIBDIR}" "${prefix}/${LIBDIR}/lib*")
list(SORT libraries)
set(expected libpenumbra-render-core.a libpenumbra-render-image.a libpenumbra-render-platform.a
    libpenumbra-render.a libpenumbra-scenegraph.a)
if(NOT libraries STREQUAL expected)
    message(FATAL_ERROR "${prefix}/${LIBDIR} holds '${libraries}', expected '${expected}'")
endif()

run(COMMAND "${prefix}/bin/penumbra-render" --version
    EXPECT "shaders: ${prefix}/share/penumbra/shaders\nbundled scene: ${prefix}/share/penumbra/assets/demo/demo.gltf")
run(COMMAND "${prefix}/bin/penumbra-info" --version
    EXPECT "bundled scene: ${prefix}/share/penumbra/assets/demo/demo.gltf")
run(COMMAND "${prefix}/bin/penumbra-render" --width 64 --height 36 -o "${WORK}/installed.png"
    EXPECT "wrote ${WORK}/installed.png")
if(NOT EXISTS "${WORK}/installed.png")
    message(FATAL_ERROR "the installed penumbra-render wrote no image")
endif()

set(consumer "${WORK}/consumer-build")
run(COMMAND ${CMAKE_COMMAND} -S "${CONSUMER_SOURCE}" -B "${consumer}"
    "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}"
    "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}")
run(COMMAND ${CMAKE_COMMAND} --build "${consumer}" -j 2)
run(COMMAND "${consumer}/consumer" "${prefix}/share/penumbra/assets/demo/demo.gltf"
    "${WORK}/consumer/frame.png"
    EXPECT "consumer: [1-9][0-9]* draws, 64x36 image, read back from ${WORK}/consumer/frame.png")
# The consumer's suite: one case that matches its reference, one that must fail by a tolerance.
run(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir "${consumer}" --output-on-failure
    EXPECT "demo/framed [.]+ +Passed.*demo/file-camera [.]+ +Passed.*100% tests passed, 0 tests failed out of 2")
foreach(report framed file-camera)
    set(file "${consumer}/demo-scene-tests/${report}.junit.xml")
    if(NOT EXISTS "${file}")
        message(FATAL_ERROR "penumbra_add_scene_suite wrote no JUnit report ${file}")
    endif()
endforeach()
file(READ "${consumer}/demo-scene-tests/file-camera.junit.xml" junit)
if(NOT junit MATCHES "<failure")
    message(FATAL_ERROR "the file-camera report records no failure:\n${junit}")
endif()

# pkg-config, from the moved prefix: its folders resolve there, the scene library's link line
# has no GL library, and the same consumer builds with make and renders.
set(ENV{PKG_CONFIG_PATH} "${prefix}/${LIBDIR}/pkgconfig")
foreach(variable includedir shaderdir)
    run(COMMAND pkg-config --variable=${variable} penumbra)
    string(STRIP "${output}" folder)
    file(REAL_PATH "${folder}" folder)
    set(${variable} "${folder}")
endforeach()
if(NOT includedir STREQUAL "${prefix}/include/penumbra" OR NOT EXISTS "${shaderdir}/phong.frag")
    message(FATAL_ERROR "penumbra.pc points elsewhere than ${prefix}: includedir '${includedir}', "
        "shaderdir '${shaderdir}'")
endif()
run(COMMAND pkg-config --libs --static penumbra-scenegraph EXPECT "-lpenumbra-scenegraph")
if(output MATCHES "-l(GL|EGL|GLEW|OpenGL|glfw)[ \n]")
    message(FATAL_ERROR "penumbra-scenegraph.pc links a GL library: ${output}")
endif()
set(made "${WORK}/consumer-make")
file(MAKE_DIRECTORY "${made}")
run(COMMAND make -f "${CONSUMER_SOURCE}/Makefile" "OUT=${made}" "CXX=${CXX}"
    "CXXFLAGS=${CXX_FLAGS} -O2")
run(COMMAND "${made}/consumer" "${prefix}/share/penumbra/assets/demo/demo.gltf"
    "${WORK}/consumer-make/frame.png"
    EXPECT "consumer: [1-9][0-9]* draws, 64x36 image, read back from ${WORK}/consumer-make/frame.png")
message(STATUS "installed into ${prefix}, consumer built with find_package and its two scene "
    "tests behaved; built with pkg-config, it rendered")
