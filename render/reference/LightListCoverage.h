#pragma once
// How many lights the clustered main pass walks per fragment (its cluster's list and the
// unranged list, render/core/LightClusters.h) against how many really reach the fragment's
// position (unranged lights, and ranged ones whose range sphere contains it: beyond the range
// the KHR_lights_punctual window makes the term exactly 0). Deterministic, GL-free: the
// positions come from SurfacePoints (Embree), the lists from LightClusters::build.

#include "render/core/LightClusters.h"
#include "render/reference/SurfacePoints.h"

#include <cstdint>
#include <span>
#include <vector>

namespace penumbra {

struct LightListCoverage {
    size_t pixels = 0; // pixels that show geometry (the others run no fragment)
    double meanWalked = 0.0, meanReaching = 0.0;
    uint32_t maxWalked = 0, maxReaching = 0;
    // Walked lights at the 50th, 90th and 99th percentile of the pixels.
    uint32_t walkedP50 = 0, walkedP90 = 0, walkedP99 = 0;
    // (pixel, light) pairs where a light reaches the fragment but its lists do not hold it:
    // a lost term (0 for a conservative assignment).
    size_t missed = 0;
    std::vector<size_t> walkedHistogram; // [n]: pixels that walk n lights
};

// The frame's lights as the renderer hands them to LightClusters::build: every active light
// node, positions camera-relative in float (as the light array holds them), the range for
// ranged point and spot lights, else 0. Order: the scene's (the renderer's shadowed-first order
// changes no count).
std::vector<LightClusters::Light> frameClusterLights(const Scene& scene, const FrameContext& frame);

// `clusters` built for `frame` and `lights`; `points` traced at the frame's size.
// Throws std::invalid_argument when the sizes differ.
LightListCoverage measureLightLists(const LightClusters& clusters, const FrameContext& frame,
                                    const SurfacePoints& points,
                                    std::span<const LightClusters::Light> lights);

} // namespace penumbra
