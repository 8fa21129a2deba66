# `cmake --install build --prefix PREFIX` lays Penumbra out as
#   PREFIX/bin/penumbra-{info,render,view,bench,make-demo-scene,slurm}
#   PREFIX/share/penumbra/{shaders,assets}       found by the programs relative to themselves
#   PREFIX/include/penumbra/{scenegraph,render,shaders/common}/...
#   PREFIX/lib/libscenegraph.a, librender*.a
#   PREFIX/lib/cmake/Penumbra/                   find_package(Penumbra): Penumbra::scenegraph,
#                                                Penumbra::render, Penumbra::render_image,
#                                                penumbra_add_scene_suite()
# and `cpack -G DEB` (in the build folder) packs the same tree into a Debian package.
include(CMakePackageConfigHelpers)

set(penumbra_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/Penumbra")
set(penumbra_data_dir "${CMAKE_INSTALL_DATADIR}/penumbra")

set(penumbra_libraries scenegraph)
if(PENUMBRA_BUILD_RENDERER)
    list(APPEND penumbra_libraries render_image render_core render_platform render)
endif()
foreach(library IN LISTS penumbra_libraries)
    set_target_properties(${library} PROPERTIES EXPORT_NAME ${library})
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
set(CPACK_GENERATOR DEB)
include(CPack)
