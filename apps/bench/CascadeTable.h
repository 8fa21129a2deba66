#pragma once
// penumbra-bench --cascade-table: the generated city's street camera under its sun, shadow
// cascades 1..4 x map sizes 1024..4096 (and the split lambda at 4 cascades): the sun's
// misclassified pixels against the Embree hard-shadow reference, measured at the still street
// camera, and the shadow and main pass times of a camera driving down the street (so every
// frame renders its maps). Prints the Markdown table and writes cascades.md and cascades.csv.

#include "BenchmarkRun.h"

#include "render/Renderer.h"

namespace penumbra::bench {

[[nodiscard]] int runCascadeTable(const BenchOptions& options, Renderer& renderer);

} // namespace penumbra::bench
