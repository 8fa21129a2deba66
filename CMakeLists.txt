cmake_minimum_required(VERSION 3.25)
project(Penumbra VERSION 0.1.0 LANGUAGES CXX)

# Dependencies come from Debian packages only, through their CMake config or find modules.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin") # every program in one place
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PENUMBRA_WERROR "Treat compiler warnings as errors" OFF)
option(PENUMBRA_BUILD_TESTS "Build the test suite" ON)
option(PENUMBRA_BUILD_RENDERER "Build render/ and the programs that need OpenGL (off: scene library, penumbra-info)" ON)
option(PENUMBRA_BUILD_FUZZERS "Build the libFuzzer harnesses (clang; see scripts/fuzz-loader.sh)" OFF)
option(PENUMBRA_BUILD_GL_TESTS "Build tests that need an OpenGL context (Mesa's EGL in CI)" ON)
set(PENUMBRA_SAMPLE_ASSETS "$ENV{PENUMBRA_SAMPLE_ASSETS}" CACHE PATH
    "Folder laid out like Khronos glTF-Sample-Assets (Models/<Model>/<variant>/...); empty: skip")

add_compile_options(-Wall -Wextra)
if(PENUMBRA_WERROR)
    add_compile_options(-Werror)
endif()

include(GNUInstallDirs)
# Where `cmake --install` puts the headers; the libraries' INSTALL_INTERFACE include folder.
set(PENUMBRA_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/penumbra")

# The installed libraries (scenegraph, render_image, render_core, render_platform, render) are
# static archives unless BUILD_SHARED_LIBS is on; the programs' own parts (render_sequence,
# render_reference, render_benchmark) stay static either way. cmake/Install.cmake names them
# libpenumbra-*.{a,so} and gives the shared ones their SONAME.
option(BUILD_SHARED_LIBS "Build the installed libraries as shared objects (libpenumbra-*.so)" OFF)
if(BUILD_SHARED_LIBS)
    # An installed program or library finds the others in the same prefix, wherever it was
    # moved (the build tree keeps CMake's absolute build RPATH).
    set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

include(cmake/Dependencies.cmake)

# Where the programs find their data when run from the build tree; installed copies look next
# to the executable first (see render/ShaderLibrary and apps/).
set(PENUMBRA_SHADER_DIR "${CMAKE_CURRENT_SOURCE_DIR}/shaders")
set(PENUMBRA_ASSET_DIR "${CMAKE_CURRENT_SOURCE_DIR}/assets")
set(PENUMBRA_DEFAULT_SCENE "${PENUMBRA_ASSET_DIR}/demo/demo.gltf")

if(PENUMBRA_BUILD_TESTS)
    enable_testing() # before the subfolders, so tests defined next to their code register
endif()

add_subdirectory(scenegraph)
if(PENUMBRA_BUILD_RENDERER AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/render/CMakeLists.txt")
    add_subdirectory(render)
endif()
add_subdirectory(apps)
add_subdirectory(tools)

if(PENUMBRA_BUILD_TESTS)
    add_subdirectory(tests)
endif()

include(cmake/Install.cmake) # install rules, the exported CMake package, CPack
include(cmake/SuiteSummary.cmake) # last: which test suites are off, and why
