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

// Two setups timed frame by frame: second[i] / first[i] for every pair (a pair whose first time
// is 0 is left out), summarised. The median of per-pair ratios, not the ratio of the medians: a
// slow stretch of the machine falls on both frames of a pair and cancels.
Spread pairRatios(std::span<const double> first, std::span<const double> second);

} // namespace penumbra
