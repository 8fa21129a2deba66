#pragma once
// The last step: exposure, tone mapping and sRGB encoding of an HDR colour texture into the
// 8-bit display target (what PNG/JPEG output and a window show).

#include "render/RenderTargets.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

namespace penumbra {

class DisplayPass {
public:
    explicit DisplayPass(ShaderLibrary& shaders);
    // Reads `hdrColor`, writes targets.display.
    void execute(RenderTargets& targets, GLuint hdrColor, const RenderSettings& settings);

private:
    ShaderLibrary& mShaders;
    GlVertexArray mEmpty;
};

} // namespace penumbra
