add_executable(penumbra-render main.cpp)
target_link_libraries(penumbra-render PRIVATE render render_platform scenegraph CLI11::CLI11)
target_compile_definitions(penumbra-render PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
