#include "render/reference/LightListCoverage.h"

#include "scenegraph/PhongMapping.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace penumbra {

std::vector<LightClusters::Light> frameClusterLights(const Scene& scene,
                                                     const FrameContext& frame) {
    std::vector<LightClusters::Light> lights;
    for (NodeId id : scene.activeNodes()) {
        const Node& node = scene.node(id);
        if (!node.light.valid() || node.light.index() >= scene.lights.size())
            continue;
        const PhongLight light =
            toPhongLight(scene.lights[node.light.index()], scene.worldMatrix(id));
        LightClusters::Light entry;
        if (light.position.w != 0.0)
            entry.position =
                glm::dvec3(glm::vec3(glm::dvec3(light.position) - frame.cameraPosition));
        const bool ranged = light.type != LightType::Directional && light.range > 0.0f;
        entry.range = ranged ? double(light.range) : 0.0;
        lights.push_back(entry);
    }
    return lights;
}

LightListCoverage measureLightLists(const LightClusters& clusters, const FrameContext& frame,
                                    const SurfacePoints& points,
                                    std::span<const LightClusters::Light> lights) {
    if (points.width != frame.width || points.height != frame.height)
        throw std::invalid_argument("measureLightLists(): points " + std::to_string(points.width) +
                                    "x" + std::to_string(points.height) + " for a " +
                                    std::to_string(frame.width) + "x" +
                                    std::to_string(frame.height) + " frame");
    LightListCoverage out;
    const auto global = clusters.globalLights();
    double walkedSum = 0.0, reachingSum = 0.0;
    for (int y = 0; y < points.height; ++y) {
        for (int x = 0; x < points.width; ++x) {
            const size_t at = points.index(x, y);
            if (!points.hit[at])
                continue;
            const glm::dvec3 p(points.points[at]);
            // Window coordinates (y up) of the pixel centre, as gl_FragCoord.
            const glm::dvec2 pixel(x + 0.5, points.height - 1 - y + 0.5);
            const auto local = clusters.clusterLights(
                clusters.clusterAt(pixel, glm::dot(p, clusters.viewForward())));
            const uint32_t walked = uint32_t(global.size() + local.size());
            uint32_t reaching = 0;
            for (uint32_t i = 0; i < lights.size(); ++i) {
                const LightClusters::Light& light = lights[i];
                const bool reaches =
                    !(light.range > 0.0) || glm::length(light.position - p) < light.range;
                if (!reaches)
                    continue;
                ++reaching;
                const bool listed = std::binary_search(local.begin(), local.end(), i) ||
                                    std::find(global.begin(), global.end(), i) != global.end();
                out.missed += listed ? 0 : 1;
            }
            ++out.pixels;
            walkedSum += walked;
            reachingSum += reaching;
            out.maxWalked = std::max(out.maxWalked, walked);
            out.maxReaching = std::max(out.maxReaching, reaching);
            if (out.walkedHistogram.size() <= walked)
                out.walkedHistogram.resize(walked + 1, 0);
            ++out.walkedHistogram[walked];
        }
    }
    if (out.pixels == 0)
        return out;
    out.meanWalked = walkedSum / double(out.pixels);
    out.meanReaching = reachingSum / double(out.pixels);
    // The smallest n with at least the given share of the pixels walking n or fewer.
    auto percentile = [&](double share) {
        size_t below = 0;
        for (size_t n = 0; n < out.walkedHistogram.size(); ++n) {
            below += out.walkedHistogram[n];
            if (double(below) >= share * double(out.pixels))
                return uint32_t(n);
        }
        return out.maxWalked;
    };
    out.walkedP50 = percentile(0.5);
    out.walkedP90 = percentile(0.9);
    out.walkedP99 = percentile(0.99);
    return out;
}

} // namespace penumbra
