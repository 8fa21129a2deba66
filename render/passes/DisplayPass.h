#pragma once
// The last step: exposure, tone mapping and sRGB encoding of an HDR colour texture into the
// 8-bit display target (what PNG/JPEG output and a window show). MotionBlurPass may gather the
// blur inside this step (display.frag's MOTION_BLUR variant); it sets the same uniforms.

#include "render/RenderTargets.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

#include <string_view>

namespace penumbra {

class DisplayPass {
public:
    explicit DisplayPass(ShaderLibrary& shaders);
    // Reads `hdrColor`, writes targets.display.
    void execute(RenderTargets& targets, GLuint hdrColor, const RenderSettings& settings);

    // display.frag's TONE_MAPPING define for `mode` ("0", "1", "2").
    static std::string_view toneMappingDefine(ToneMapping mode);
    // The display uniforms of a display.frag program (any variant).
    static void setUniforms(const Program& program, const RenderSettings& settings);

private:
    ShaderLibrary& mShaders;
    GlVertexArray mEmpty;
};

} // namespace penumbra
