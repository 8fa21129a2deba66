# Generator of the bundled demo scene in assets/demo/ (see assets/demo/README.md).
add_executable(penumbra-make-demo-scene main.cpp)
target_link_libraries(penumbra-make-demo-scene PRIVATE
    nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO penumbra_cli)

if(PENUMBRA_BUILD_TESTS)
    # The committed assets must be exactly what the generator writes.
    add_test(NAME demo_scene_is_generated
        COMMAND ${CMAKE_COMMAND}
            -DGENERATOR=$<TARGET_FILE:penumbra-make-demo-scene>
            -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/demo
            -DCOMMITTED_DIR=${PENUMBRA_ASSET_DIR}/demo
            -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareWithCommitted.cmake)
endif()
