# What penumbra-bench is built from: timing many frames (GL), the benchmark scenes, statistics,
# Pareto fronts, result tables and gnuplot charts (GL-free, unit-tested in tests/benchmark).
add_library(render_benchmark STATIC # the programs' own part: not installed, never shared
    BenchmarkScenes.cpp
    BlurTapCost.cpp
    ShadowTapCost.cpp
    FrameMeasurement.cpp
    GnuplotChart.cpp
    ParetoFront.cpp
    ResultTable.cpp
    Statistics.cpp
)
target_include_directories(render_benchmark PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(render_benchmark PUBLIC render render_sequence scenegraph)

# The counting operator new/delete, as objects (not an archive member the linker might skip):
# a program that links it counts its allocations (AllocationCounter.h).
add_library(allocation_counter OBJECT AllocationCounter.cpp)
target_include_directories(allocation_counter PUBLIC "${PROJECT_SOURCE_DIR}")
