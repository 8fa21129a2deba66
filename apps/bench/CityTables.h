#pragma once
// penumbra-bench --city-tables: the generated city (render/benchmark/BenchmarkScenes.h) measured
// for cost against what the scene needs: street lights 0..1024 (clustered light lists, and the
// loop over every light up to --city-full-loop-max), buildings 1k..100k (view-frustum culling on
// and off), and the main pass of the full city against a scene holding only its visible
// buildings, and 0..16 shadowed street lamps (the point shadows' cube maps, or past four the cube
// array, rendered every frame). Prints the Markdown tables and writes them to city.md, city.csv
// and (the shadowed lamps) city-shadows.csv.

#include "BenchmarkRun.h"

#include "render/Renderer.h"

namespace penumbra::bench {

[[nodiscard]] int runCityTables(const BenchOptions& options, Renderer& renderer);

} // namespace penumbra::bench
