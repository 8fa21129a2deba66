# `cmake --install build --prefix PREFIX` lays Penumbra out as
#   PREFIX/bin/penumbra-{info,render,view,bench,make-demo-scene,slurm}
#   PREFIX/share/penumbra/{shaders,assets}       found by the programs relative to themselves
#   PREFIX/include/penumbra/{scenegraph,render,shaders/common}/...
#   PREFIX/lib/libpenumbra-{scenegraph,render,render-core,render-image,render-platform}.a
#                                                (.so.MAJOR.MINOR with BUILD_SHARED_LIBS=ON)
#   PREFIX/lib/cmake/Penumbra/                   find_package(Penumbra): Penumbra::scenegraph,
#                                                Penumbra::render, Penumbra::render_image,
#                                                penumbra_add_scene_suite()
#   PREFIX/lib/pkgconfig/penumbra{,-scenegraph}.pc  the same libraries for pkg-config
# and `cpack -G DEB` (in the build folder) packs the same tree into a Debian package.
include(CMakePackageConfigHelpers)

set(penumbra_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Penumbra")
set(penumbra_data_dir "${CMAKE_INSTALL_DATADIR}/penumbra")

set(penumbra_libraries scenegraph)
if(PENUMBRA_BUILD_RENDERER)
    list(APPEND penumbra_libraries render_image render_core render_platform render)
endif()
# The files carry the project's name (libpenumbra-render-core.a, not librender_core.a), so they
# sit in /usr/lib beside any other project's; the CMake targets keep their short names
# (Penumbra::render_core). While the major version is 0 the ABI may change with each minor
# version, so the SONAME holds both (libpenumbra-scenegraph.so.0.1), as find_package accepts
# the same minor version only (SameMinorVersion below).
if(PROJECT_VERSION_MAJOR EQUAL 0)
    set(penumbra_soversion "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")
else()
    set(penumbra_soversion "${PROJECT_VERSION_MAJOR}")
endif()
foreach(library IN LISTS penumbra_libraries)
    string(REPLACE "_" "-" file_name "penumbra-${library}")
    set_target_properties(${library} PROPERTIES EXPORT_NAME ${library} OUTPUT_NAME ${file_name}
        VERSION "${PROJECT_VERSION}" SOVERSION "${penumbra_soversion}")
    if(BUILD_SHARED_LIBS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
        # Each shared library names every library it uses (a missing link dependency fails
        # here, not in a consumer's link); sanitizer runtimes are resolved by the program.
        target_link_options(${library} PRIVATE LINKER:--no-undefined)
    endif()
endforeach()

install(TARGETS ${penumbra_libraries} penumbra-info EXPORT PenumbraTargets
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
if(PENUMBRA_BUILD_RENDERER)
    # penumbra-render is exported too: penumbra_add_scene_suite() runs it as a CTest command.
    install(TARGETS penumbra-render EXPORT PenumbraTargets
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
    install(TARGETS penumbra-view penumbra-bench RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
    install(PROGRAMS apps/render/penumbra-slurm DESTINATION "${CMAKE_INSTALL_BINDIR}")
endif()
install(TARGETS penumbra-make-demo-scene RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

# Headers keep their source layout, so `#include "scenegraph/Scene.h"` works the same installed.
install(DIRECTORY scenegraph/ DESTINATION "${PENUMBRA_INSTALL_INCLUDEDIR}/scenegraph"
    FILES_MATCHING PATTERN "*.h")
if(PENUMBRA_BUILD_RENDERER)
    install(DIRECTORY render/ DESTINATION "${PENUMBRA_INSTALL_INCLUDEDIR}/render"
        FILES_MATCHING PATTERN "*.h")
    # The binding numbers C++ and GLSL share (render headers include it).
    install(DIRECTORY shaders/common/ DESTINATION "${PENUMBRA_INSTALL_INCLUDEDIR}/shaders/common")
    install(DIRECTORY shaders/ DESTINATION "${penumbra_data_dir}/shaders")
endif()
install(DIRECTORY assets/ DESTINATION "${penumbra_data_dir}/assets")

install(EXPORT PenumbraTargets NAMESPACE Penumbra:: DESTINATION "${penumbra_cmake_dir}")
set(PENUMBRA_CONFIG_WITH_RENDERER ${PENUMBRA_BUILD_RENDERER})
configure_package_config_file(cmake/PenumbraConfig.cmake.in
    "${CMAKE_CURRENT_BINARY_DIR}/PenumbraConfig.cmake" INSTALL_DESTINATION "${penumbra_cmake_dir}"
    PATH_VARS penumbra_data_dir)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/PenumbraConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/PenumbraConfig.cmake"
    "${CMAKE_CURRENT_BINARY_DIR}/PenumbraConfigVersion.cmake" cmake/PenumbraSceneTests.cmake
    DESTINATION "${penumbra_cmake_dir}")

# pkg-config files beside the CMake package. Their prefix is found from the file's own folder,
# so a moved prefix (and the .deb's /usr) needs no edit. A static library's own dependencies go
# in Requires.private (Debian ships .pc files for them) or Libs.private (meshoptimizer has none),
# which `pkg-config --static` adds (a shared build needs neither: its libraries name their own).
file(RELATIVE_PATH penumbra_pc_prefix "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
string(REGEX REPLACE "/$" "" penumbra_pc_prefix "${penumbra_pc_prefix}")
set(penumbra_pc_files penumbra-scenegraph)
if(PENUMBRA_BUILD_RENDERER)
    list(APPEND penumbra_pc_files penumbra)
endif()
foreach(pc IN LISTS penumbra_pc_files)
    configure_file(cmake/${pc}.pc.in "${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc" @ONLY)
    install(FILES "${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
endforeach()

# A Debian package of the installed tree: `cpack -G DEB` in the build folder.
set(CPACK_PACKAGE_NAME penumbra)
set(CPACK_PACKAGE_VENDOR "The Penumbra developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "glTF 2.0 renderer: shadow maps, Phong shading, motion blur; headless scene tests")
set(CPACK_PACKAGE_CONTACT "Penumbra developers <penumbra@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
# dpkg-shlibdeps (dpkg-dev) finds the run-time library packages from the programs themselves;
# headless rendering needs an EGL driver besides (Mesa's, or a GPU vendor's).
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libegl-mesa0, libgl1-mesa-dri")
# Building against the libraries (find_package or pkg-config) needs their dependencies' headers.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "pkgconf, libglm-dev, libtinygltf-dev, nlohmann-json3-dev, \
libdraco-dev, libmeshoptimizer-dev, libopenimageio-dev, libwebp-dev, libheif-dev, libzstd-dev, \
libglew-dev, libglfw3-dev, libegl-dev, libgl-dev")
set(CPACK_GENERATOR DEB)
include(CPack)
