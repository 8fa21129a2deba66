#pragma once
// The GPU copy of one Scene (its meshes, textures and materials: a GpuScene) as the programs
// hold it: Renderer::upload() makes one, Renderer::render() draws it. Move-only; it owns the
// copy, and destroying it frees the GL objects (with the uploading context current).
//
//     GpuSceneHandle gpuScene = renderer.upload(scene); // once, or after editing geometry/images
//     for (...) {
//         scene.update(t);                              // transforms, lights: read every frame
//         renderer.render(gpuScene, view, settings);
//     }
//
// Each handle has a serial that no other handle of the process gets, so the renderer can tell
// two uploads apart even when the second lives at the first one's address: shadow maps kept
// from a frame of one handle are never reused for another. The handle refers to its Scene,
// which must outlive it; render() refuses a handle whose Scene was replaced since the upload
// (its Scene::identity() changed, as by a copy or move assignment, or a new Scene emplaced in
// the same storage).

#include "scenegraph/Scene.h"

#include <cstdint>
#include <memory>

namespace penumbra {

class GpuScene;

class GpuSceneHandle {
public:
    GpuSceneHandle(); // empty: nothing uploaded
    ~GpuSceneHandle();
    GpuSceneHandle(GpuSceneHandle&& other) noexcept;
    GpuSceneHandle& operator=(GpuSceneHandle&& other) noexcept;
    GpuSceneHandle(const GpuSceneHandle&) = delete;
    GpuSceneHandle& operator=(const GpuSceneHandle&) = delete;

    bool empty() const { return !mGpuScene; }
    explicit operator bool() const { return !empty(); }
    // The scene it was uploaded from; throws std::logic_error when empty.
    const Scene& scene() const;
    // Unique per upload (UniqueSerial::next()); a move hands it on, 0 when empty.
    uint64_t serial() const { return mSerial; }
    // The Scene's identity() at upload.
    uint64_t sceneIdentity() const { return mSceneIdentity; }

private:
    friend class Renderer;
    GpuSceneHandle(std::unique_ptr<GpuScene> gpuScene, uint64_t sceneIdentity);
    // Rendering changes the upload (GpuScene creates each texture on its first use and sets
    // its samplers' anisotropy from the frame's settings), so only a mutable handle gives it.
    const GpuScene& gpuScene() const { return *mGpuScene; }
    GpuScene& gpuScene() { return *mGpuScene; }

    std::unique_ptr<GpuScene> mGpuScene;
    uint64_t mSerial = 0;
    uint64_t mSceneIdentity = 0;
};

} // namespace penumbra
