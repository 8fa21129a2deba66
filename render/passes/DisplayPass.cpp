#include "render/passes/DisplayPass.h"

#include "render/core/ToneMap.h"

#include "render/gl/DebugGroup.h"

#include "render/ShaderConstants.h"
#include "shaders/common/bindings.glsl"

#include <glm/gtc/packing.hpp>

namespace penumbra {

DisplayPass::DisplayPass(ShaderLibrary& shaders)
    : mShaders(shaders), mEmpty(GlVertexArray::create()) {}

std::string_view DisplayPass::toneMappingDefine(ToneMapping mode) {
    switch (mode) {
    case ToneMapping::Clamp:
        return PENUMBRA_DEFINE_TEXT(TONE_MAPPING_CLAMP);
    case ToneMapping::Reinhard:
        return PENUMBRA_DEFINE_TEXT(TONE_MAPPING_REINHARD);
    case ToneMapping::Aces:
        return PENUMBRA_DEFINE_TEXT(TONE_MAPPING_ACES);
    }
    return PENUMBRA_DEFINE_TEXT(TONE_MAPPING_CLAMP);
}

void DisplayPass::setUniforms(const Program& program, const RenderSettings& settings) {
    program.set("uExposure", settings.exposure);
}

glm::vec4 DisplayPass::displayValue(glm::vec4 linear, const RenderSettings& settings) {
    // The HDR target rounds to half floats, with the main pass's clamp to the largest one.
    const glm::vec4 stored = glm::unpackHalf4x16(glm::packHalf4x16(glm::min(linear, 65504.0f)));
    glm::vec3 c =
        toneMap(glm::max(glm::vec3(stored), 0.0f) * settings.exposure, settings.toneMapping);
    // display_encoding.glsl's encodeSrgb(), term for term.
    c = glm::clamp(c, 0.0f, 1.0f);
    const glm::vec3 root2 = glm::sqrt(c), root4 = glm::sqrt(root2), root8 = glm::sqrt(root4);
    const glm::vec3 curve =
        0.645204805f * root2 + 0.709122921f * root4 - 0.335686270f * root8 - 0.0186779257f * c;
    const glm::vec3 encoded = glm::mix(c * 12.92f, curve, glm::step(glm::vec3(0.0031308f), c));
    return glm::vec4(encoded, glm::clamp(stored.a, 0.0f, 1.0f));
}

DisplayPass::Outputs DisplayPass::execute(const Inputs& in) {
    DebugGroup group("Display Pass");
    const Program& program =
        mShaders.get("fullscreen.vert", "display.frag",
                     {{"TONE_MAPPING", toneMappingDefine(in.settings.toneMapping)}});
    program.use();
    setUniforms(program, in.settings);
    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.displayFramebuffer.id());
    glViewport(0, 0, in.targets.width(), in.targets.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindTextureUnit(TEXTURE_POST_COLOR, in.hdrColor);
    glBindSampler(TEXTURE_POST_COLOR, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    return {in.targets.displayFramebuffer.id(), in.targets.display.id()};
}

} // namespace penumbra
