#include "PrimitiveTopology.h"

namespace penumbra {

std::vector<uint32_t> lineStripToList(std::span<const uint32_t> order) {
    std::vector<uint32_t> list;
    if (order.size() < 2)
        return list;
    list.reserve(2 * (order.size() - 1));
    for (size_t i = 0; i + 1 < order.size(); ++i)
        list.insert(list.end(), {order[i], order[i + 1]});
    return list;
}

std::vector<uint32_t> lineLoopToList(std::span<const uint32_t> order) {
    std::vector<uint32_t> list = lineStripToList(order);
    if (order.size() >= 2)
        list.insert(list.end(), {order.back(), order.front()});
    return list;
}

std::vector<uint32_t> triangleStripToList(std::span<const uint32_t> order) {
    std::vector<uint32_t> list;
    if (order.size() < 3)
        return list;
    list.reserve(3 * (order.size() - 2));
    for (size_t i = 0; i + 2 < order.size(); ++i) {
        const size_t odd = i % 2;
        list.insert(list.end(), {order[i], order[i + 1 + odd], order[i + 2 - odd]});
    }
    return list;
}

std::vector<uint32_t> triangleFanToList(std::span<const uint32_t> order) {
    std::vector<uint32_t> list;
    if (order.size() < 3)
        return list;
    list.reserve(3 * (order.size() - 2));
    for (size_t i = 0; i + 2 < order.size(); ++i)
        list.insert(list.end(), {order[i + 1], order[i + 2], order[0]});
    return list;
}

} // namespace penumbra
