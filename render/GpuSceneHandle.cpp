#include "render/GpuSceneHandle.h"

#include "render/GpuScene.h"

#include <stdexcept>
#include <utility>

namespace penumbra {

GpuSceneHandle::GpuSceneHandle() = default;

GpuSceneHandle::GpuSceneHandle(std::unique_ptr<GpuScene> gpuScene, uint64_t sceneIdentity)
    : mGpuScene(std::move(gpuScene)), mSerial(UniqueSerial::next()), mSceneIdentity(sceneIdentity) {
}

GpuSceneHandle::~GpuSceneHandle() = default;

GpuSceneHandle::GpuSceneHandle(GpuSceneHandle&& other) noexcept
    : mGpuScene(std::move(other.mGpuScene)), mSerial(std::exchange(other.mSerial, 0)),
      mSceneIdentity(std::exchange(other.mSceneIdentity, 0)) {}

GpuSceneHandle& GpuSceneHandle::operator=(GpuSceneHandle&& other) noexcept {
    if (this != &other) {
        mGpuScene = std::move(other.mGpuScene);
        mSerial = std::exchange(other.mSerial, 0);
        mSceneIdentity = std::exchange(other.mSceneIdentity, 0);
    }
    return *this;
}

const Scene& GpuSceneHandle::scene() const {
    if (!mGpuScene)
        throw std::logic_error("GpuSceneHandle::scene(): the handle is empty (default-built or "
                               "moved from): it holds no upload");
    return mGpuScene->scene();
}

} // namespace penumbra
