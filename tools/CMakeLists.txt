# Developer tools that produce the project's own data. Each lives in its own folder.
if(PENUMBRA_BUILD_TESTS)
    # This folder is added before the top level turns testing on; without this its tests
    # would not be registered with CTest.
    enable_testing()
endif()
add_subdirectory(make_demo_scene)
