#pragma once
// penumbra-render --reference: renders one frame with the given settings and prints how far it
// is from the references (docs/references.md): shadow misclassification and RMSE against the
// Embree ray-cast visibility, PSNR of the blurred and unblurred image against the accumulated
// motion-blur reference.

#include "render/core/RenderSettings.h"
#include "render/sequence/CameraSource.h"

#include <CLI/CLI.hpp>

#include <string>

namespace penumbra {

struct ReferenceOptions {
    bool report = false;
    int subFrames = 128;     // K of the accumulated reference
    int raysPerAxis = 1;     // primary rays per pixel and axis of the shadow reference
    std::string accumulated; // write the accumulated reference here (.exr/.png); empty: no
};

void addReferenceOptions(CLI::App& app, ReferenceOptions& options);

// `stillCamera`: the camera does not move over the shutter (a framing camera), so the
// accumulated sub-frames keep the view at `time`. Returns the exit code.
[[nodiscard]] int runReferenceReport(Scene& scene, const CameraSource& camera, bool stillCamera,
                                     double time, double fps, const RenderSettings& settings,
                                     const std::string& shaderDir, const ReferenceOptions& options);

} // namespace penumbra
