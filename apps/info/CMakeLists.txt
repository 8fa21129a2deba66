add_executable(penumbra-info main.cpp)
target_link_libraries(penumbra-info PRIVATE scenegraph penumbra_cli)
target_compile_definitions(penumbra-info PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}"
    PENUMBRA_VERSION="${PROJECT_VERSION}")
