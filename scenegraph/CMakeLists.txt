# The scene library: pure data and math. It must not include or link OpenGL, GLEW, GLFW or EGL
# (tests/check_scenegraph_no_gl.cmake enforces the include side; the link line below the rest).
add_library(scenegraph
    Animation.cpp
    Bounds.cpp
    Camera.cpp
    CameraPath.cpp
    CameraPathJson.cpp
    CatmullRomSpline.cpp
    AccessorReader.cpp
    AssetPath.cpp
    GltfLoader.cpp
    GltfPrecheck.cpp
    ImageDecoder.cpp
    InstancingImport.cpp
    Material.cpp
    PhongMapping.cpp
    Scene.cpp
    SceneAssembly.cpp
    SceneSummary.cpp
    SkinImport.cpp
    PosedBounds.cpp
    Transform.cpp
)
target_include_directories(scenegraph PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/..")
target_link_libraries(scenegraph
    PUBLIC glm::glm
    PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
# GLM_FORCE_CTOR_INIT would zero-initialise silently; we initialise explicitly instead.
target_compile_definitions(scenegraph PUBLIC GLM_ENABLE_EXPERIMENTAL)
