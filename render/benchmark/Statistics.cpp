#include "render/benchmark/Statistics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace penumbra {

double percentile(std::span<const double> sortedValues, double fraction) {
    if (sortedValues.empty())
        return 0.0;
    const double position = fraction * double(sortedValues.size() - 1);
    const size_t below = size_t(std::floor(position));
    const size_t above = std::min(below + 1, sortedValues.size() - 1);
    const double weight = position - double(below);
    return sortedValues[below] * (1.0 - weight) + sortedValues[above] * weight;
}

Spread summarize(std::span<const double> values) {
    std::vector<double> sorted(values.begin(), values.end());
    std::sort(sorted.begin(), sorted.end());
    Spread spread;
    spread.count = sorted.size();
    spread.median = percentile(sorted, 0.5);
    spread.p10 = percentile(sorted, 0.1);
    spread.p90 = percentile(sorted, 0.9);
    return spread;
}

Spread pairRatios(std::span<const double> first, std::span<const double> second) {
    std::vector<double> ratios;
    for (size_t i = 0; i < first.size() && i < second.size(); ++i) {
        if (first[i] > 0.0)
            ratios.push_back(second[i] / first[i]);
    }
    return summarize(ratios);
}

} // namespace penumbra
