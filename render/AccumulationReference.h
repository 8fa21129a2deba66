#pragma once
// Ground truth for motion blur: the temporal integral over the shutter, by rendering K
// sub-frames at evenly spaced times across the shutter interval with motion blur off and the
// real animation and camera motion, averaged in linear float (the accumulation-buffer method).
//
//     RgbaImageF truth = renderAccumulationReference(
//         renderer, scene, [&](const Scene& s, double t) { return source.viewAt(s, t, dt, a); },
//         settings, t, dt, 128);
//
// Sub-frame i of K is at open + (i + 0.5) (close - open) / K, the interval centred on t as in
// render/core/ShutterMotion.h. docs/references.md has the convention and the measured error.

#include "render/core/CameraView.h"
#include "render/core/RenderSettings.h"
#include "render/image/Image.h"

#include <functional>

namespace penumbra {

class Renderer;

// The camera at a time, with the scene already updated to it (for camera nodes).
using CameraAtTime = std::function<CameraView(const Scene& scene, double time)>;

// Averages the main pass's HDR colour (before tone mapping) of `subFrames` frames rendered with
// `settings` but motion blur off. Afterwards the scene is at `time` with its history one frame
// earlier (resetHistory(), update(time - frameInterval), update(time)), as penumbra-render
// leaves it. Throws std::invalid_argument for subFrames < 1 or frameInterval <= 0.
RgbaImageF renderAccumulationReference(Renderer& renderer, Scene& scene,
                                       const CameraAtTime& cameraAt, const RenderSettings& settings,
                                       double time, double frameInterval, int subFrames);

} // namespace penumbra
