#include "render/passes/MotionBlurPass.h"

#include "render/gl/DebugGroup.h"

#include "shaders/common/bindings.glsl"

namespace penumbra {

MotionBlurPass::MotionBlurPass(ShaderLibrary& shaders)
    : mShaders(shaders), mEmpty(GlVertexArray::create()) {}

void MotionBlurPass::execute(const Inputs& in) {
    DebugGroup group("Motion Blur Pass");
    const Program& program = mShaders.get(
        "fullscreen.vert", "motion_blur.frag",
        {{"VELOCITY_SOURCE", in.settings.source == VelocitySource::Camera ? "1" : "0"}});
    program.use();
    program.set("uSamples", in.settings.samples);
    // Shutter velocities already span the open shutter; the others span one frame interval.
    program.set("uShutter",
                in.settings.source == VelocitySource::Shutter ? 1.0f : in.settings.shutter);
    program.set("uMaxBlurPixels", in.settings.maxBlurPixels);
    // NDC now -> NDC one frame ago, through world space (eq. 3.1 and 3.2 in one matrix).
    program.set("uReprojection", glm::mat4(in.frame.previousViewProjection() *
                                           glm::inverse(in.frame.viewProjection())));

    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.blurFramebuffer.id());
    glViewport(0, 0, in.targets.width(), in.targets.height());
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glBindTextureUnit(TEXTURE_POST_COLOR, in.targets.hdrColor.id());
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindTextureUnit(TEXTURE_POST_DEPTH, in.targets.depth.id());
    for (GLuint unit : {TEXTURE_POST_COLOR, TEXTURE_POST_VELOCITY, TEXTURE_POST_DEPTH})
        glBindSampler(unit, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

} // namespace penumbra
