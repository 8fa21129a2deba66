#pragma once
// A scene reduced to counts and a few 64-bit hashes, so a test can pin everything a scene
// builder produces (render/benchmark/BenchmarkScenes.h) and a refactor of the builder shows as a
// changed value. Each hash is FNV-1a over the exact bytes of its part's values, in order (a
// float or double that moves by one ulp changes it); one hash per part names what changed.

#include "scenegraph/Scene.h"

#include <cstdint>
#include <initializer_list>
#include <iosfwd>

namespace penumbra {

struct SceneDigest {
    size_t nodes = 0, meshes = 0, materials = 0, textures = 0, images = 0;
    size_t cameras = 0, lights = 0, animations = 0, skins = 0;
    uint64_t hierarchy = 0;     // node names, parents, children, local transforms, ids, roots
    uint64_t worldMatrices = 0; // every node's world matrix after update(t) at each time given
    uint64_t geometry = 0;      // meshes: every vertex attribute, index, target, bounds
    uint64_t appearance = 0;    // materials, textures and images (their pixels included)
    uint64_t lightsCameras = 0; // every field of every light and camera
    uint64_t animationKeys = 0; // every sampler's times and values, every channel
    uint64_t skinning = 0;      // skins: joints, inverse bind matrices, skeleton

    bool operator==(const SceneDigest&) const = default;
};

// Updates `scene` at each of `times` in turn (its world matrices and history change).
SceneDigest digestScene(Scene& scene, std::initializer_list<double> times);

// One field per line (hashes in hex), for failure messages and for capturing the values.
std::ostream& operator<<(std::ostream& out, const SceneDigest& digest);

} // namespace penumbra
