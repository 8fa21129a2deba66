# A project that uses an installed Penumbra (tests/install/CheckInstall.cmake builds it): the
# libraries through find_package, and the scene-test function on a two-case suite.
cmake_minimum_required(VERSION 3.25)
project(PenumbraConsumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(Penumbra 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE Penumbra::render Penumbra::render_image)
target_compile_definitions(consumer PRIVATE SHADERS="${Penumbra_SHADER_DIR}")

enable_testing()
penumbra_add_scene_suite(demo "${CMAKE_CURRENT_SOURCE_DIR}/suite.json" EXPECT_FAIL file-camera)
