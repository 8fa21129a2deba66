add_executable(penumbra-info main.cpp)
target_link_libraries(penumbra-info PRIVATE scenegraph CLI11::CLI11)
target_compile_definitions(penumbra-info PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
