# GL-free images: the 8-bit and float RGBA types, the row flip GL read-backs need, and the one
# reader and writer of image files (OpenImageIO). render/, render/sequence, render/reference, the
# programs and the tests all use it; it links OpenImageIO only (tests/cpu checks its includes).
add_library(render_image
    FlipRows.cpp
    ImageIo.cpp
)
target_include_directories(render_image PUBLIC
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>" "$<INSTALL_INTERFACE:${PENUMBRA_INSTALL_INCLUDEDIR}>")
target_link_libraries(render_image PRIVATE OpenImageIO::OpenImageIO)
