#pragma once
// The configurations worth choosing: a point is on the front when no other point is at least as
// cheap and at least as accurate, and strictly better in one of the two.

#include <span>
#include <vector>

namespace penumbra {

struct CostError {
    double cost = 0.0;  // e.g. frame time as a ratio to the baseline
    double error = 0.0; // lower is better (misclassified %, or -PSNR)
};

// Indices of the non-dominated points, cheapest first. Exact duplicates are all kept.
std::vector<size_t> paretoFront(std::span<const CostError> points);

} // namespace penumbra
