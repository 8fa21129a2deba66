#pragma once
// Pass 3: full-screen motion blur (digest eq. 3.0-3.4). Reads the HDR colour and either the
// velocity target (object mode) or depth plus the camera matrices (camera mode) and writes the
// blurred HDR colour.

#include "render/RenderTargets.h"
#include "render/core/FrameContext.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

namespace penumbra {

class MotionBlurPass {
public:
    struct Inputs {
        RenderTargets& targets;
        const FrameContext& frame;
        const MotionBlurSettings& settings;
    };

    explicit MotionBlurPass(ShaderLibrary& shaders);
    // Writes targets.blurredColor.
    void execute(const Inputs& inputs);

private:
    ShaderLibrary& mShaders;
    GlVertexArray mEmpty; // the full-screen triangle is generated from gl_VertexID
};

} // namespace penumbra
