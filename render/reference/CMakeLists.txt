# Ground truth for the renderer's approximations, GL-free: the shadow reference ray-casts the
# scene with Intel Embree 3 (libembree-dev); the error metrics compare read-back images with
# references. The accumulated motion-blur reference needs the Renderer and lives in render/.
add_library(render_reference
    ErrorMetrics.cpp
    ShadowReference.cpp
)
target_include_directories(render_reference PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(render_reference
    PUBLIC render_core render_image scenegraph
    PRIVATE embree Threads::Threads)
