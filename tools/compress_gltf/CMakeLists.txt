# Compresses a small glTF's meshes with the Draco and meshoptimizer encoders, to make the
# loader's compressed test files (tests/data/compressed/, see its README.md).
add_executable(penumbra-compress-gltf main.cpp)
target_link_libraries(penumbra-compress-gltf PRIVATE
    scenegraph nlohmann_json::nlohmann_json penumbra_cli draco::draco
    meshoptimizer::meshoptimizer)

if(PENUMBRA_BUILD_TESTS)
    # The committed files must be exactly what the tool writes from the committed source.
    foreach(method IN ITEMS draco draco-sequential meshopt)
        add_test(NAME "compressed test file ${method} is generated"
            COMMAND ${CMAKE_COMMAND}
                "-DCOMMAND=$<TARGET_FILE:penumbra-compress-gltf>;--method;${method};${PROJECT_SOURCE_DIR}/tests/data/compressed/grid.gltf;${CMAKE_CURRENT_BINARY_DIR}/grid-${method}.gltf"
                -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/grid-${method}.gltf
                -DCOMMITTED=${PROJECT_SOURCE_DIR}/tests/data/compressed/grid-${method}.gltf
                -P ${CMAKE_CURRENT_SOURCE_DIR}/CompareOutput.cmake)
    endforeach()
endif()
