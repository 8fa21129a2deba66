#pragma once
// Summaries of repeated timings: llvmpipe and shared CPUs are noisy, so the benchmark reports the
// median with the 10th and 90th percentiles as its spread, never a mean or a single run.

#include <span>

namespace penumbra {

struct Spread {
    double median = 0.0;
    double p10 = 0.0; // 10th percentile
    double p90 = 0.0; // 90th percentile
    size_t count = 0;
};

// Percentiles by linear interpolation between order statistics (the "type 7" definition that
// NumPy and R use by default); an empty input gives zeros.
Spread summarize(std::span<const double> values);
double percentile(std::span<const double> sortedValues, double fraction);

} // namespace penumbra
