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

# The shared-library build (BUILD_SHARED_LIBS=ON), each in a build folder of its own, kept
# between runs. The scene library alone is installed, moved and run; the renderer's four
# libraries are built and inspected only, since installing them means building every program.
# Both folders lie at the same depth, so the second compiles the scene library from the cache.
add_test(NAME "install: the shared scene library has its SONAME and runs installed and moved"
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${install_work}/shared-scene -DRENDERER=OFF
        -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckSharedLibraries.cmake)
add_test(NAME "install: the shared renderer libraries link with every symbol and have SONAMEs"
    COMMAND ${CMAKE_COMMAND}
        -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK=${install_work}/shared-all -DRENDERER=ON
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
    "install: the shared scene library has its SONAME and runs installed and moved"
    "install: the shared renderer libraries link with every symbol and have SONAMEs"
    PROPERTIES RUN_SERIAL TRUE)
# Packaging is checked once, in the plain build: under AddressSanitizer these tests exercise
# CMake, cpack and dpkg rather than our code (the installed programs' code runs under ASan in
# every other test), and packing the instrumented tree cost minutes. scripts/setup.sh leaves
# the label out of the ASan run.
set_tests_properties(
    "install: a consumer project builds and runs against the installed package"
    "install: cpack makes a Debian package with the programs and shaders"
    "install: the shared scene library has its SONAME and runs installed and moved"
    "install: the shared renderer libraries link with every symbol and have SONAMEs"
    "install: the scene library alone configures without any GL package"
    PROPERTIES LABELS no-asan)
