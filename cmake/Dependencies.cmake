# Every third-party library, found once for the whole tree. All of them are Debian packages
# (see scripts/setup.sh for the package names).

find_package(glm REQUIRED)            # libglm-dev
find_package(TinyGLTF REQUIRED)       # libtinygltf-dev (Debian builds it as a shared library)
# libopenimageio-dev: its CMake config (2.4.7 on Debian 12) lists /usr/include/opencv4, which
# only exists when OpenCV's headers are installed, so use its pkg-config file instead and keep
# the usual target name.
find_package(PkgConfig REQUIRED)      # pkgconf
pkg_check_modules(PENUMBRA_OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
if(NOT TARGET OpenImageIO::OpenImageIO)
    add_library(OpenImageIO::OpenImageIO INTERFACE IMPORTED)
    target_link_libraries(OpenImageIO::OpenImageIO INTERFACE PkgConfig::PENUMBRA_OIIO)
endif()
# EXT_texture_webp and EXT_texture_avif (scenegraph/WebpImageCodec.cpp, AvifImageCodec.cpp):
# OpenImageIO 2.4 links both libraries but premultiplies WebP's alpha and reads HEIF/AVIF only
# from named files, so the loader calls them itself.
pkg_check_modules(PENUMBRA_WEBP REQUIRED IMPORTED_TARGET libwebp)  # libwebp-dev
pkg_check_modules(PENUMBRA_HEIF REQUIRED IMPORTED_TARGET libheif)  # libheif-dev
# KHR_texture_basisu: KTX2 levels supercompressed with Zstandard (scenegraph/Ktx2Container.cpp).
pkg_check_modules(PENUMBRA_ZSTD REQUIRED IMPORTED_TARGET libzstd)  # libzstd-dev
find_package(CLI11 REQUIRED)          # libcli11-dev
find_package(nlohmann_json REQUIRED)  # nlohmann-json3-dev
# Compressed meshes (scenegraph/MeshDecompression.cpp): KHR_draco_mesh_compression and
# EXT/KHR_meshopt_compression.
find_package(draco REQUIRED)          # libdraco-dev (target draco::draco)
find_package(meshoptimizer REQUIRED)  # libmeshoptimizer-dev
find_package(Threads REQUIRED)

if(PENUMBRA_BUILD_TESTS)
    find_package(doctest REQUIRED)    # doctest-dev
endif()

# GL side, used by render/ and apps/ only (scenegraph/ must never link these). Without the
# renderer (PENUMBRA_BUILD_RENDERER=OFF) none of these packages is needed.
if(PENUMBRA_BUILD_RENDERER)
    set(OpenGL_GL_PREFERENCE GLVND)
    find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)  # libegl-dev, libgl-dev (GLVND)
    find_package(GLEW REQUIRED)           # libglew-dev
    find_package(glfw3 REQUIRED)          # libglfw3-dev
    # The ray-cast shadow reference (render/reference, GL-free but built with the renderer).
    find_package(embree 3 REQUIRED)       # libembree-dev (target `embree`)
endif()
