# The publishing-tools suite (docs/publishing.md): the sample models through glTF Transform and
# gltfpack (pinned in tools/publishing, installed by `npm ci` there: scripts/setup.sh), each
# output loaded and drawn against its original, and the Khronos glTF-Validator over tests/data
# and the outputs. Only with PENUMBRA_SAMPLE_ASSETS. The tests carry the label `publishing`:
# scripts/setup.sh leaves them out of the ASan run (instrumented llvmpipe renders of every model
# and configuration would take far longer, and the C++ they exercise is the loader and renderer
# the ASan suite already covers). Missing tools are a failure with a message, never a skip.

# Renders originals and outputs in one process (one GL context) and prints the figures.
add_executable(penumbra-publishing-check PublishingCheck.cpp
    ${PROJECT_SOURCE_DIR}/tests/gl/PeerScene.cpp)
target_include_directories(penumbra-publishing-check PRIVATE ${PROJECT_SOURCE_DIR}/tests/gl)
target_link_libraries(penumbra-publishing-check PRIVATE render render_platform scenegraph
    penumbra_cli)

if(NOT PENUMBRA_SAMPLE_ASSETS)
    return()
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(suite ${PROJECT_SOURCE_DIR}/scripts/publishing-suite.py)
set(suite_args --samples ${PENUMBRA_SAMPLE_ASSETS} --build ${CMAKE_BINARY_DIR}
    --penumbra-info $<TARGET_FILE:penumbra-info>
    --check-program $<TARGET_FILE:penumbra-publishing-check> -j 2)

# One test per configuration, so `ctest -j` can run them side by side; each makes (or reuses)
# its optimized files, then loads and draws every pair against its bound.
set(config_tests)
foreach(config meshopt-webp quantize draco-webp gltfpack-cc-mi-kn gltfpack-cc-mi)
    set(name "publishing: ${config} outputs load and draw as their originals")
    add_test(NAME ${name} COMMAND ${Python3_EXECUTABLE} ${suite} check --config ${config} ${suite_args})
    set_tests_properties(${name} PROPERTIES LABELS "publishing;no-asan" TIMEOUT 900)
    list(APPEND config_tests ${name})
endforeach()

# glTF-Validator + penumbra-info over tests/data (tests/data/bad: each must have a validator
# error, but for the valid ones listed in valid-in-bad.txt) and every pipeline output.
add_test(NAME "publishing: files the glTF-Validator passes load in penumbra-info"
    COMMAND ${Python3_EXECUTABLE} ${suite} validate ${suite_args})
# After the configurations (DEPENDS orders, it does not require them to pass), so that its own
# pipeline run finds every output made.
set_tests_properties("publishing: files the glTF-Validator passes load in penumbra-info"
    PROPERTIES LABELS "publishing;no-asan" TIMEOUT 900 DEPENDS "${config_tests}")
