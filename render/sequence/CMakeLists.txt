# GL-free parts of rendering camera paths and running scene tests: which camera a frame sees,
# frame ranges and file names, image comparison, suite files and JUnit reports. Testable without
# a context (tests/scenetests), shared by penumbra-render and the viewer.
add_library(render_sequence STATIC # the programs' own part: not installed, never shared
    CameraSource.cpp
    FrameSequence.cpp
    ImageComparison.cpp
    JUnitReport.cpp
    SceneTestSuite.cpp
)
target_include_directories(render_sequence PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(render_sequence
    PUBLIC render_core render_image scenegraph
    PRIVATE OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json)
