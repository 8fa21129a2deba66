# The loader fuzzer. With PENUMBRA_BUILD_FUZZERS (clang, the `fuzz` preset) it is a libFuzzer
# binary; in every build the same entry point is linked with ReplayMain.cpp and CTest replays
# the saved corpus and the hand-made bad files through it.
add_executable(penumbra-fuzz-replay ReplayMain.cpp LoaderFuzzer.cpp)
target_link_libraries(penumbra-fuzz-replay PRIVATE scenegraph)
add_test(NAME "loader fuzz corpus replays without a crash"
    COMMAND penumbra-fuzz-replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus
            ${PROJECT_SOURCE_DIR}/tests/data)

if(PENUMBRA_BUILD_FUZZERS)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "PENUMBRA_BUILD_FUZZERS needs clang (use the `fuzz` preset)")
    endif()
    add_executable(penumbra-fuzz-loader LoaderFuzzer.cpp)
    target_compile_options(penumbra-fuzz-loader PRIVATE -fsanitize=fuzzer)
    target_link_libraries(penumbra-fuzz-loader PRIVATE scenegraph -fsanitize=fuzzer)
endif()
