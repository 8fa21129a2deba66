# Ground truth for the renderer's approximations, GL-free: the shadow reference and the surface
# points ray-cast the scene with Intel Embree 3 (libembree-dev; EmbreeScene.h); the light-list
# coverage counts the lights the clustered lists hand each fragment against those reaching it;
# the error metrics compare read-back images with references. The accumulated motion-blur reference needs the Renderer and lives in render/.
add_library(render_reference STATIC # the programs' own part: not installed, never shared
    EmbreeScene.cpp
    ErrorMetrics.cpp
    LightListCoverage.cpp
    ShadowReference.cpp
    SurfacePoints.cpp
)
target_include_directories(render_reference PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(render_reference
    PUBLIC render_core render_image scenegraph
    PRIVATE embree Threads::Threads)
