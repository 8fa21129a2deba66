# The installed Penumbra, as a user gets it: `cmake --install` into a temporary prefix, moved
# elsewhere (programs must find their data relative to themselves), a consumer project built
# against it with find_package(Penumbra), its scene suite run through penumbra_add_scene_suite(),
# and the same consumer built with pkg-config and make; the Debian package, unpacked into a
# scratch root and run from there; the shared-library build; and a scene-library-only configure
# that needs no GL package.
set(install_work "${CMAKE_CURRENT_BINARY_DIR}/work")

add_test(NAME "install: a consumer project builds and runs against the installed package"
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${install_work}/consumer
        -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
        -DCXX_FLAGS=${CMAKE_CXX_FLAGS} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
        "-DCXX=${CMAKE_CXX_COMPILER_LAUNCHER} ${CMAKE_CXX_COMPILER}"
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckInstall.cmake)

add_test(NAME "install: cpack makes a Debian package with the programs and shaders"
    COMMAND ${CMAKE_COMMAND}
        -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${install_work}/deb
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckDebianPackage.cmake)

# The shared-library build (BUILD_SHARED_LIBS=ON), in a build folder of its own that is kept
# between runs: the five libraries' SONAMEs and links, penumbra-info on the shared scene library,
# installed and moved (CheckSharedLibraries.cmake). A fresh tree compiles about 80 files for it
# at -O0; -DRENDERER=OFF would check the scene library alone, for about half of that.
add_test(NAME "install: the shared libraries have versioned SONAMEs and run installed and moved"
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${install_work}/shared
        -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSharedLibraries.cmake)

add_test(NAME "install: the scene library alone configures without any GL package"
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${install_work}/scene-only
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSceneLibraryOnly.cmake)
# They share nothing on disk, but each builds or packs a whole tree: not beside the GL tests.
set_tests_properties(
    "install: a consumer project builds and runs against the installed package"
    "install: cpack makes a Debian package with the programs and shaders"
    "install: the shared libraries have versioned SONAMEs and run installed and moved"
    PROPERTIES RUN_SERIAL TRUE)
# Packaging is checked once, in the plain build: under AddressSanitizer these tests exercise
# CMake, cpack and dpkg rather than our code (the installed programs' code runs under ASan in
# every other test), and packing the instrumented tree cost minutes. scripts/setup.sh leaves
# the label out of the ASan run.
set_tests_properties(
    "install: a consumer project builds and runs against the installed package"
    "install: cpack makes a Debian package with the programs and shaders"
    "install: the shared libraries have versioned SONAMEs and run installed and moved"
    "install: the scene library alone configures without any GL package"
    PROPERTIES LABELS no-asan)
