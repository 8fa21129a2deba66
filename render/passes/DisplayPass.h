#pragma once
// The last step: exposure, tone mapping and sRGB encoding of an HDR colour texture into the
// 8-bit display target (what PNG/JPEG output and a window show).
// Reads: Inputs::hdrColor. Writes: targets.display. MotionBlurPass may gather the
// blur inside this step (display.frag's MOTION_BLUR variant); it sets the same uniforms. A frame
// rendered straight to the display (phong.frag's DISPLAY_OUTPUT) does the same encoding at the
// end of the main pass (common/display_encoding.glsl) and skips this pass.

#include "render/RenderTargets.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

#include <string_view>

namespace penumbra {

class DisplayPass {
public:
    struct Inputs {
        RenderTargets& targets;
        GLuint hdrColor; // targets.hdrColor, or targets.blurredColor after a separate blur
        const RenderSettings& settings; // exposure and tone mapping
    };
    struct Outputs {
        GLuint framebuffer = 0; // targets.displayFramebuffer
        GLuint display = 0;     // targets.display
    };

    explicit DisplayPass(ShaderLibrary& shaders);
    Outputs execute(const Inputs& inputs);

    // display.frag's TONE_MAPPING define for `mode` ("0", "1", "2").
    static std::string_view toneMappingDefine(ToneMapping mode);
    // The display uniforms of a display.frag program (any variant).
    static void setUniforms(const Program& program, const RenderSettings& settings);
    // The display value (0..1 per channel) display.frag gives a pixel of linear colour
    // `linear` once the HDR target has stored it as 16-bit floats: the clear colour of a frame
    // rendered straight to the display, so its background matches this pass's.
    static glm::vec4 displayValue(glm::vec4 linear, const RenderSettings& settings);

private:
    ShaderLibrary& mShaders;
    GlVertexArray mEmpty;
};

} // namespace penumbra
