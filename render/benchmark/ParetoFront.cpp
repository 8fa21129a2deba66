#include "render/benchmark/ParetoFront.h"

#include <algorithm>
#include <numeric>

namespace penumbra {

std::vector<size_t> paretoFront(std::span<const CostError> points) {
    std::vector<size_t> order(points.size());
    std::iota(order.begin(), order.end(), size_t(0));
    // Cheapest first, ties by error: then a point is on the front exactly when its error is
    // below every error seen before it (or equal to a point it duplicates).
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (points[a].cost != points[b].cost)
            return points[a].cost < points[b].cost;
        return points[a].error < points[b].error;
    });
    std::vector<size_t> front;
    for (size_t index : order) {
        const CostError& p = points[index];
        if (front.empty()) {
            front.push_back(index);
            continue;
        }
        const CostError& last = points[front.back()];
        const bool duplicate = p.cost == last.cost && p.error == last.error;
        if (duplicate || p.error < last.error)
            front.push_back(index);
    }
    return front;
}

} // namespace penumbra
