#pragma once
// penumbra-bench --city-light-lists: per fragment of the city's street view, how many lights
// the clustered lists hand the main pass against how many reach it (LightListCoverage.h), for
// 16..1024 street lights at --width x --height. GL-free and deterministic (no timing): the
// fragments' positions are ray-cast with Embree. Prints a Markdown table and writes
// city-light-lists.md to the output folder.

#include "BenchmarkRun.h"

namespace penumbra::bench {

int runCityLightLists(const BenchOptions& options);

} // namespace penumbra::bench
