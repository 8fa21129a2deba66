#pragma once
// Internal to the loader: the checkpoints where a load publishes its progress and stops when
// LoadProgress::requestCancel() was called (once per image and per mesh, and after the parse).

#include "LoadError.h"
#include "LoadProgress.h"

namespace penumbra {

// The error of a cancelled load (after loadGltf's prefix: "<file>: loading cancelled").
inline constexpr const char* kCancelledMessage = "loading cancelled";

// Throws LoadError(kCancelledMessage) when a cancel was requested.
inline void stopIfCancelled(const LoadProgress* progress) {
    if (progress && progress->cancelRequested())
        throw LoadError(kCancelledMessage);
}

// One more item of the current stage; a cancelled load stops here.
inline void stepProgress(LoadProgress* progress) {
    if (!progress)
        return;
    stopIfCancelled(progress);
    progress->step();
}

} // namespace penumbra
