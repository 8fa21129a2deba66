#pragma once
// Ground truth for the shadow maps: per pixel and per light, whether the light sees the surface
// the pixel shows, by ray casting against the scene's triangles with Intel Embree 3. GL-free.
//
//     renderer.render(gpuScene, camera, settings);          // gpuScene = renderer.upload(scene)
//     ShadowReference reference = traceShadowReference(scene, camera, settings.width,
//                                                      settings.height, renderer.frameLights());
//     ShadowAgreement a = compareShadows(renderer.readShadowFactors(), reference);
//
// Primary rays use the renderer's projection exactly (the image's aspect wins over the camera's
// aspectRatio, as in makeFrame, render/core/CameraView.h); visibility rays go from each hit towards
// each light (directional: along the light's direction, unbounded; point and spot: to the light's
// position). docs/references.md gives the conventions and how far they are trusted.

#include "render/core/CameraView.h"
#include "scenegraph/PhongMapping.h"
#include "scenegraph/Scene.h"

#include <cstddef>
#include <vector>

namespace penumbra {

struct ShadowReferenceOptions {
    // Primary rays per pixel along each axis, on a regular grid inside the pixel: 1 gives one ray
    // through the pixel centre (the renderer's rasterisation sample); n gives n*n rays and a
    // fractional visibility at edges.
    int samplesPerAxis = 1;
    // The visibility ray starts this far off the surface, along the geometric normal on the
    // light's side, relative to the hit's largest camera-relative coordinate (float rounding
    // of the triangle's vertices grows with it).
    float relativeOffset = 1e-4f;
};

// Per light, per pixel (rows top to bottom, light-major: [light][y][x]).
struct ShadowReference {
    int width = 0, height = 0;
    size_t lightCount = 0;
    // 1: the light reaches the surface, 0: something blocks it, -1: the pixel shows no
    // geometry. With several primary rays per pixel: the fraction of the rays that hit
    // geometry and are lit, among those that hit (-1 when none hit).
    std::vector<float> visibility;
    // N.L of the hit (geometric normal turned towards the camera, L towards the light), averaged
    // over the rays that hit; 0 where the light cannot shine at all (outside a spot's outer cone,
    // beyond its range) and -2 where no ray hit. A comparison counts only pixels with N.L > 0:
    // elsewhere the shadow factor changes nothing in the image.
    std::vector<float> nDotL;
    size_t primaryRays = 0, shadowRays = 0;

    size_t index(size_t light, int x, int y) const {
        return (light * size_t(height) + size_t(y)) * size_t(width) + size_t(x);
    }
    float visibilityAt(size_t light, int x, int y) const { return visibility[index(light, x, y)]; }
    float nDotLAt(size_t light, int x, int y) const { return nDotL[index(light, x, y)]; }
};

// Traces every mesh node of the active scene at its current world matrix (Scene::worldMatrix)
// against `lights` in world space (Renderer::frameLights() gives the frame's lights in the
// renderer's order, the default light included). Triangle primitives only; every triangle
// occludes (alpha-masked texels and blending are not looked at), both faces are hit.
// Throws std::runtime_error when Embree fails, naming the call.
ShadowReference traceShadowReference(const Scene& scene, const CameraView& camera, int width,
                                     int height, const std::vector<PhongLight>& lights,
                                     const ShadowReferenceOptions& options = {});

} // namespace penumbra
