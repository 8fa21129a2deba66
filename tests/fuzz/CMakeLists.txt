# The loader fuzzer. With PENUMBRA_BUILD_FUZZERS (clang, the `fuzz` preset) it is a libFuzzer
# binary; in every build the same entry point is linked with ReplayMain.cpp and CTest replays
# the saved corpus and the hand-made bad files through it.
add_executable(penumbra-fuzz-replay ReplayMain.cpp LoaderFuzzer.cpp)
target_link_libraries(penumbra-fuzz-replay PRIVATE scenegraph)
add_test(NAME "loader fuzz corpus replays without a crash"
    COMMAND penumbra-fuzz-replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus
            ${PROJECT_SOURCE_DIR}/tests/data)

# The payload fuzzer (PayloadFuzzer.cpp): compressed payloads spliced into valid containers.
add_executable(penumbra-fuzz-payload-replay ReplayMain.cpp PayloadFuzzer.cpp)
target_link_libraries(penumbra-fuzz-payload-replay PRIVATE scenegraph nlohmann_json::nlohmann_json)
target_compile_definitions(penumbra-fuzz-payload-replay PRIVATE
    PENUMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME "payload fuzz corpus replays without a crash"
    COMMAND penumbra-fuzz-payload-replay ${CMAKE_CURRENT_SOURCE_DIR}/payload-corpus)

if(PENUMBRA_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "PENUMBRA_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
    endif()
    add_executable(penumbra-fuzz-loader LoaderFuzzer.cpp)
    target_compile_options(penumbra-fuzz-loader PRIVATE -fsanitize=fuzzer)
    target_link_libraries(penumbra-fuzz-loader PRIVATE scenegraph -fsanitize=fuzzer)
    add_executable(penumbra-fuzz-payload PayloadFuzzer.cpp)
    target_compile_options(penumbra-fuzz-payload PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(penumbra-fuzz-payload PRIVATE
        PENUMBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PENUMBRA_LIBFUZZER)
    target_link_libraries(penumbra-fuzz-payload PRIVATE scenegraph nlohmann_json::nlohmann_json
        -fsanitize=fuzzer)
endif()
