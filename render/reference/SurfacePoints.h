#pragma once
// Per pixel, the camera-relative point of the surface the pixel's centre shows (the renderer's
// rasterisation sample), by ray casting the scene with Intel Embree 3 (EmbreeScene.h). GL-free:
// measurements that need the fragments' positions (LightListCoverage.h) read them from here.

#include "render/core/CameraView.h"
#include "scenegraph/Scene.h"

#include <cstdint>
#include <vector>

namespace penumbra {

struct SurfacePoints {
    int width = 0, height = 0;
    // Rows top to bottom; hit 0 where the pixel shows no geometry (its point is then 0).
    std::vector<glm::vec3> points;
    std::vector<uint8_t> hit;

    size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
};

// Every mesh node of the active scene at its current world matrix, both faces, rays from the
// camera's near to its far plane through the pixel centres. Throws std::invalid_argument for an
// empty image and std::runtime_error when Embree fails, naming the call.
SurfacePoints traceSurfacePoints(const Scene& scene, const CameraView& camera, int width,
                                 int height);

} // namespace penumbra
