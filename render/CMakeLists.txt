# The renderer. Four libraries, so each dependency edge is visible on the link line:
#   render_image     GL-free images: RGBA types and image files (OpenImageIO), in image/
#   render_core      GL-free helpers (shader text with #include/#line, settings, framing math)
#   render_platform  GL contexts (EGL headless, GLFW windowed) and GLEW entry-point loading
#   render           GL objects, passes and the Renderer; depends on scenegraph and render_core
add_subdirectory(image)

add_library(render_core
    core/CameraView.cpp
    core/PeerComparison.cpp
    core/RenderPresets.cpp
    core/RenderSettings.cpp
    core/SettingsSchema.cpp
    core/ShaderSource.cpp
    core/ToneMap.cpp
    core/LightClusters.cpp
    core/LightTable.cpp
    core/DefaultLight.cpp
    core/ShadowFrustum.cpp
    core/ShadowCascades.cpp
    core/ViewFrustum.cpp
)
target_include_directories(render_core PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>" "$<INSTALL_INTERFACE:${PENUMBRA_INSTALL_INCLUDEDIR}>")
target_link_libraries(render_core PUBLIC render_image scenegraph)

add_library(render_platform
    platform/EglContext.cpp
    platform/GlfwContext.cpp
    platform/GlDebugLog.cpp
    platform/GlLoader.cpp
)
target_include_directories(render_platform PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>" "$<INSTALL_INTERFACE:${PENUMBRA_INSTALL_INCLUDEDIR}>")
target_link_libraries(render_platform
    PUBLIC GLEW::GLEW OpenGL::OpenGL glm::glm
    PRIVATE OpenGL::EGL glfw)

add_library(render
    gl/Program.cpp
    gl/ShaderLibrary.cpp
    passes/DisplayPass.cpp
    passes/ForwardPhongPass.cpp
    passes/MaterialLayerUniforms.cpp
    passes/PhongVariant.cpp
    passes/MotionBlurPass.cpp
    passes/ShadowPass.cpp
    FrameTimer.cpp
    DeformationBuffers.cpp
    DrawList.cpp
    GpuScene.cpp
    GpuSceneHandle.cpp
    AccumulationReference.cpp
    Renderer.cpp
    RenderTargets.cpp
)
target_include_directories(render PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>" "$<INSTALL_INTERFACE:${PENUMBRA_INSTALL_INCLUDEDIR}>")
target_link_libraries(render
    PUBLIC render_core render_image render_platform scenegraph GLEW::GLEW OpenGL::OpenGL)
# Where ShaderLibrary looks when the caller gives no folder (the source tree's shaders/).
target_compile_definitions(render PRIVATE PENUMBRA_SHADER_DIR="${PENUMBRA_SHADER_DIR}")
add_subdirectory(sequence) # GL-free: camera sources, frame ranges, image comparison, suites
add_subdirectory(reference) # GL-free: Embree shadow reference, error metrics
add_subdirectory(benchmark) # penumbra-bench parts: timing, scenes, statistics, tables, charts
