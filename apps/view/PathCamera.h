#pragma once
// A camera path (scenegraph/CameraPath, JSON in docs/camera-paths.md) as the camera a frame is
// rendered from: the pose at the clock's time, and at the previous frame's time for motion
// blur, so the path's blur follows the real frame interval and shutter.

#include "render/core/CameraView.h"
#include "scenegraph/CameraPath.h"

namespace penumbra {

// previousTime == time after a cut (no blur).
CameraView pathCameraView(const CameraPath& path, double time, double previousTime);

} // namespace penumbra
