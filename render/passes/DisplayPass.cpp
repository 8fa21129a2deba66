#include "render/passes/DisplayPass.h"

#include "render/gl/DebugGroup.h"

#include "shaders/common/bindings.glsl"

namespace penumbra {

DisplayPass::DisplayPass(ShaderLibrary& shaders)
    : mShaders(shaders), mEmpty(GlVertexArray::create()) {}

std::string_view DisplayPass::toneMappingDefine(ToneMapping mode) {
    switch (mode) {
    case ToneMapping::Clamp:
        return "0";
    case ToneMapping::Reinhard:
        return "1";
    case ToneMapping::Aces:
        return "2";
    }
    return "0";
}

void DisplayPass::setUniforms(const Program& program, const RenderSettings& settings) {
    program.set("uExposure", settings.exposure);
}

void DisplayPass::execute(RenderTargets& targets, GLuint hdrColor, const RenderSettings& settings) {
    DebugGroup group("Display Pass");
    const Program& program =
        mShaders.get("fullscreen.vert", "display.frag",
                     {{"TONE_MAPPING", toneMappingDefine(settings.toneMapping)}});
    program.use();
    setUniforms(program, settings);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.displayFramebuffer.id());
    glViewport(0, 0, targets.width(), targets.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindTextureUnit(TEXTURE_POST_COLOR, hdrColor);
    glBindSampler(TEXTURE_POST_COLOR, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace penumbra
