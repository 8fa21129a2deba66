# penumbra-bench: the speed/accuracy benchmark. The parts (timing, scenes, statistics, tables,
# charts) live in render/benchmark; this folder holds the run's configuration and reports.
add_executable(penumbra-bench
    main.cpp
    BalancedCandidates.cpp
    BenchConfig.cpp
    BlurFront.cpp
    BenchmarkRun.cpp
    CascadeTable.cpp
    CityLightLists.cpp
    CityTables.cpp
    QualityProbe.cpp
)
target_link_libraries(penumbra-bench PRIVATE render_benchmark render_reference render
    render_platform render_sequence scenegraph penumbra_cli allocation_counter)
target_compile_definitions(penumbra-bench PRIVATE
    PENUMBRA_DEFAULT_SCENE="${PENUMBRA_DEFAULT_SCENE}")
