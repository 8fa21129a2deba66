#pragma once
// A camera path (scenegraph/CameraPath, JSON in docs/camera-paths.md) as the camera a frame is
// rendered from: the pose at the clock's time, and at the previous frame's time for motion
// blur, so the path's blur follows the real frame interval and shutter.

#include "render/core/CameraView.h"
#include "scenegraph/CameraPath.h"

namespace penumbra {

// previousTime == time after a cut (no blur). The path's own planes, else planes around the
// scene's bounds (pathView() in render/core/CameraView.h), as penumbra-render's.
CameraView pathCameraView(const CameraPath& path, const Scene& scene, double time,
                          double previousTime);

} // namespace penumbra
