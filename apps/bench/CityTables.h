#pragma once
// penumbra-bench --city-tables: the generated city (render/benchmark/BenchmarkScenes.h) measured
// for cost against what the scene needs: street lights 0..1024 (clustered light lists, and the
// loop over every light up to --city-full-loop-max), buildings 1k..100k (view-frustum culling on
// and off), and the main pass of the full city against a scene holding only its visible
// buildings. Prints the three Markdown tables and writes them to city.md and city.csv.

#include "BenchmarkRun.h"

#include "render/Renderer.h"

namespace penumbra::bench {

[[nodiscard]] int runCityTables(const BenchOptions& options, Renderer& renderer);

} // namespace penumbra::bench
