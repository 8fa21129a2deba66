# cmake -DSOURCE_DIR=... -DWORK=... [-DLAUNCHER=ccache] [-DRENDERER=OFF] -P CheckSharedLibraries.cmake
# The shared-library build (BUILD_SHARED_LIBS=ON) in WORK/build, built only as far as the check
# needs: the five libraries and penumbra-info, at -O0 without debug information (this checks
# linking, not speed). Each library must be a shared object whose SONAME carries the project's
# name and version, linked with every symbol resolved (--no-undefined), and penumbra-info must
# load the bundled scene through libpenumbra-scenegraph.so. Installing the renderer would mean
# building every program, so the same folder is then configured without it (nothing compiles
# again: the scene library's flags do not change), installed, moved and run from there.
# RENDERER=OFF checks the scene library alone (about half the compiling of a fresh build).
if(NOT DEFINED RENDERER)
    set(RENDERER ON)
endif()
include("${CMAKE_CURRENT_LIST_DIR}/RunChecked.cmake") # run(COMMAND ... [EXPECT regex])

# readelf's dynamic section of FILE must hold each "Kind: [value]" given.
function(expect_dynamic file)
    run(COMMAND readelf --dynamic "${file}")
    foreach(entry IN LISTS ARGN)
        string(FIND "${output}" "${entry}" at)
        if(at EQUAL -1)
            message(FATAL_ERROR "${file}: no '${entry}' in its dynamic section:\n${output}")
        endif()
    endforeach()
endfunction()

# The build folder is kept between runs, so only the first build of a fresh tree compiles the
# libraries; every option is passed each time, so no old cache entry leaks in.
set(build "${WORK}/build")
set(options -DBUILD_SHARED_LIBS=ON -DPENUMBRA_BUILD_TESTS=OFF -DPENUMBRA_WERROR=ON
    -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=" "-DCMAKE_CXX_FLAGS=")
if(LAUNCHER)
    list(APPEND options "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
set(libraries scenegraph)
if(RENDERER)
    list(APPEND libraries render-image render-core render-platform render)
    run(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build}" ${options}
        -DPENUMBRA_BUILD_RENDERER=ON)
    run(COMMAND ${CMAKE_COMMAND} --build "${build}" -j 2 --target render penumbra-info)
endif()
# Without the renderer, for the install below (and the only build when RENDERER is off).
run(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build}" ${options}
    -DPENUMBRA_BUILD_RENDERER=OFF)
run(COMMAND ${CMAKE_COMMAND} --build "${build}" -j 2
    --target scenegraph penumbra-info penumbra-make-demo-scene)

file(READ "${SOURCE_DIR}/CMakeLists.txt" top)
if(NOT top MATCHES "project\\(Penumbra VERSION ([0-9]+)\\.([0-9]+)\\.([0-9]+)")
    message(FATAL_ERROR "no project version in ${SOURCE_DIR}/CMakeLists.txt")
endif()
set(version "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}")
if(CMAKE_MATCH_1 EQUAL 0) # the ABI may change with each minor version before 1.0
    set(soversion "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}")
else()
    set(soversion "${CMAKE_MATCH_1}")
endif()

foreach(library IN LISTS libraries)
    file(GLOB_RECURSE found "${build}/libpenumbra-${library}.so.${version}")
    file(GLOB_RECURSE archives "${build}/libpenumbra-${library}.a")
    if(NOT found OR archives)
        message(FATAL_ERROR "expected ${build}/**/libpenumbra-${library}.so.${version} and no "
            ".a, found '${found}' '${archives}'")
    endif()
    expect_dynamic("${found}" "Library soname: [libpenumbra-${library}.so.${soversion}]")
endforeach()
set(info "${build}/bin/penumbra-info")
expect_dynamic("${info}" "Shared library: [libpenumbra-scenegraph.so.${soversion}]")
run(COMMAND "${info}" EXPECT "triangles: +3116\n")
run(COMMAND ldd "${info}" EXPECT "libpenumbra-scenegraph.so.${soversion} => ${build}/")

# Installed and moved: the program finds the library beside it through $ORIGIN.
set(staged "${WORK}/staged")
set(prefix "${WORK}/prefix")
file(REMOVE_RECURSE "${staged}" "${prefix}")
run(COMMAND ${CMAKE_COMMAND} --install "${build}" --prefix "${staged}")
file(RENAME "${staged}" "${prefix}")
file(GLOB installed RELATIVE "${prefix}/lib" "${prefix}/lib/lib*")
list(SORT installed)
set(expected libpenumbra-scenegraph.so libpenumbra-scenegraph.so.${soversion}
    libpenumbra-scenegraph.so.${version})
if(NOT installed STREQUAL expected)
    message(FATAL_ERROR "${prefix}/lib holds '${installed}', expected '${expected}'")
endif()
expect_dynamic("${prefix}/bin/penumbra-info" "Library runpath: [$ORIGIN/../lib]")
run(COMMAND "${prefix}/bin/penumbra-info" EXPECT "triangles: +3116\n")
run(COMMAND ldd "${prefix}/bin/penumbra-info"
    EXPECT "libpenumbra-scenegraph.so.${soversion} => ${prefix}/bin/../lib/")
message(STATUS "shared build: ${libraries} have SONAME libpenumbra-*.so.${soversion} and link "
    "with no undefined symbol; penumbra-info runs on libpenumbra-scenegraph.so, installed too")
