#pragma once
// The three.js peer harness's set-up in C++ (../shared/peers/threejs/page.mjs and
// equal/make_equal_scene.py, as scripts/compare-threejs.sh uses them with --no-ground): a
// 45-degree camera framing the model's bounding sphere from (0.55, 0.35, 1), a white sun of
// 2.5 lux from (-0.6, 1.2, 0.7), ambient 0.6 (three.js reflects 0.6 / pi of the base colour),
// the harness's background. Lets a CTest render what the script rendered, without Python.

#include "render/Renderer.h"

#include "scenegraph/Bounds.h"
#include "scenegraph/Scene.h"

#include <optional>

namespace penumbra::test {

struct PeerStage {
    CameraView view;
    RenderSettings settings;
    Aabb framed; // the bounds the camera and the sun were placed for
};

// Adds the sun to `scene` (a root of its active scene) and returns the camera and settings for
// a width x height frame. Stops the scene's animations (the harness shows the rest pose) and
// frames the exact bounds of its vertices, as the harness does, or `framing` when given (to draw
// a second scene, such as an optimized copy, with the first one's camera and sun).
PeerStage stageLikeThreeJs(Scene& scene, int width, int height,
                           const std::optional<Aabb>& framing = std::nullopt);

} // namespace penumbra::test
