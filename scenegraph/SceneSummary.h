#pragma once
// Counts and bounds of a scene, for penumbra-info and for logs.

#include "Scene.h"

#include <string>

namespace penumbra {

struct SceneSummary {
    size_t nodes = 0;       // all nodes in the file
    size_t activeNodes = 0; // nodes of the active scene
    size_t meshes = 0;
    size_t primitives = 0;
    size_t triangles = 0; // drawn by the active scene (a mesh used twice counts twice)
    size_t vertices = 0;  // in the file's meshes
    size_t materials = 0;
    size_t textures = 0;
    size_t images = 0;
    size_t lights = 0;  // light nodes in the active scene
    size_t cameras = 0; // camera nodes in the active scene
    size_t animations = 0;
    size_t animationChannels = 0;
    double animationDuration = 0.0; // longest end time of any animation, seconds
    // World bounds of the active scene at its current transforms and poses, from every vertex
    // (exactWorldBounds(): what a viewer frames, not the renderer's conservative boxes).
    Aabb bounds;
};

SceneSummary summarize(const Scene& scene);

// A human-readable multi-line report: counts, lights, cameras, animations and bounds.
std::string describe(const Scene& scene);

} // namespace penumbra
