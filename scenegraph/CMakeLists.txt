# The scene library: pure data and math. It must not include or link OpenGL, GLEW, GLFW or EGL
# (tests/check_scenegraph_no_gl.cmake enforces the include side; the link line below the rest).
add_library(scenegraph
    Animation.cpp
    AnimationImport.cpp
    AnimationSelection.cpp
    Bounds.cpp
    Camera.cpp
    CameraImport.cpp
    CameraPath.cpp
    CameraPathJson.cpp
    DataFolders.cpp
    CatmullRomSpline.cpp
    AccessorReader.cpp
    AssetPath.cpp
    AvifImageCodec.cpp
    DataUri.cpp
    Etc1sDecoder.cpp
    DracoBoundedDecode.cpp
    GlbContainer.cpp
    GltfLoader.cpp
    GltfPrecheck.cpp
    ImageDecoder.cpp
    ImageFormat.cpp
    IntegralNumbers.cpp
    Ktx2Container.cpp
    Ktx2Decoder.cpp
    Ktx2ImageCodec.cpp
    InstancingImport.cpp
    LightImport.cpp
    LoadProgress.cpp
    Material.cpp
    MaterialImport.cpp
    MaterialVariants.cpp
    MeshDecompression.cpp
    MeshImport.cpp
    PrimitiveTopology.cpp
    NodeImport.cpp
    OiioImageCodec.cpp
    PhongMapping.cpp
    ReferenceCheck.cpp
    Scene.cpp
    UniqueSerial.cpp
    SceneAssembly.cpp
    SceneSummary.cpp
    SkinImport.cpp
    PosedBounds.cpp
    VertexBounds.cpp
    TangentGenerator.cpp
    TextureImport.cpp
    TinygltfInput.cpp
    TinygltfParse.cpp
    Transform.cpp
    UastcBlock.cpp
    WebpImageCodec.cpp
)
target_include_directories(scenegraph PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>" "$<INSTALL_INTERFACE:${PENUMBRA_INSTALL_INCLUDEDIR}>")
target_link_libraries(scenegraph
    PUBLIC glm::glm
    PRIVATE TinyGLTF::TinyGLTF OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
        draco::draco meshoptimizer::meshoptimizer PkgConfig::PENUMBRA_WEBP PkgConfig::PENUMBRA_HEIF
        PkgConfig::PENUMBRA_ZSTD)
# GLM_FORCE_CTOR_INIT would zero-initialise silently; we initialise explicitly instead.
target_compile_definitions(scenegraph PUBLIC GLM_ENABLE_EXPERIMENTAL)
