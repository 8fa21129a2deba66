#pragma once
// Pass 2: per-fragment Phong (digest eq. 2.0-2.4) with emission over every light of the scene
// (a shader storage buffer sized to the scene, no fixed cap), shadowed with PCF; writes the HDR
// colour and velocity targets. Opaque and mask primitives first, then blended ones back to
// front without writing depth or velocity.

#include "render/DrawList.h"
#include "render/GpuLight.h"
#include "render/RenderTargets.h"
#include "render/core/RenderSettings.h"
#include "render/core/ShutterMotion.h"
#include "render/gl/GlHandle.h"
#include "render/gl/ShaderLibrary.h"
#include "render/passes/ShadowPass.h"

#include <vector>

namespace penumbra {

class ForwardPhongPass {
public:
    struct Inputs {
        GpuScene& gpuScene;
        const DrawList& draws;
        const FrameContext& frame;
        const RenderSettings& settings;
        const std::vector<GpuLight>& lights;
        const ShadowPass::Outputs& shadows;
        RenderTargets& targets;
        // Velocity source `shutter`: velocities between these open and close matrices instead
        // of previous and current. Null: previous/current.
        const ShutterMotion* shutterMotion = nullptr;
    };

    explicit ForwardPhongPass(ShaderLibrary& shaders) : mShaders(shaders) {}
    // Writes targets.hdrColor, targets.velocity and targets.depth (and targets.shadowFactors
    // with settings.shadowFactorOutput).
    void execute(const Inputs& inputs);

private:
    ShaderLibrary& mShaders;
    GlBuffer mLightBuffer;
    size_t mLightCapacity = 0;
};

} // namespace penumbra
