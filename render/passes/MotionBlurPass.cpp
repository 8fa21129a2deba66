#include "render/passes/MotionBlurPass.h"

#include "render/gl/DebugGroup.h"

#include "shaders/common/bindings.glsl"

#include <stdexcept>
#include <string>

namespace penumbra {

MotionBlurPass::MotionBlurPass(ShaderLibrary& shaders)
    : mShaders(shaders), mEmpty(GlVertexArray::create()) {}

void MotionBlurPass::classifyTiles(const Inputs& in, int tileSize, int columns, int rows) {
    DebugGroup group("Motion Blur Tiles");
    if (columns != mTileColumns || rows != mTileRows || !mTiles) {
        mTiles = GlTexture::create(GL_TEXTURE_2D);
        glTextureStorage2D(mTiles.id(), 1, GL_R32F, columns, rows);
        glTextureParameteri(mTiles.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTextureParameteri(mTiles.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        mTiles.label("motion-blur-tiles");
        mTileFramebuffer = GlFramebuffer::create();
        mTileFramebuffer.label("motion-blur-tiles");
        glNamedFramebufferTexture(mTileFramebuffer.id(), GL_COLOR_ATTACHMENT0, mTiles.id(), 0);
        if (GLenum status = glCheckNamedFramebufferStatus(mTileFramebuffer.id(), GL_FRAMEBUFFER);
            status != GL_FRAMEBUFFER_COMPLETE)
            throw std::runtime_error("MotionBlurPass: tile framebuffer is incomplete (status " +
                                     std::to_string(status) + ")");
        mTileColumns = columns;
        mTileRows = rows;
    }
    const Program& program = mShaders.get("fullscreen.vert", "motion_blur_tile_max.frag");
    program.use();
    program.set("uTileSize", tileSize);
    program.set("uShutter", in.settings.shutter);
    glBindFramebuffer(GL_FRAMEBUFFER, mTileFramebuffer.id());
    glViewport(0, 0, columns, rows);
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindSampler(TEXTURE_POST_VELOCITY, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MotionBlurPass::execute(const Inputs& in) {
    DebugGroup group("Motion Blur Pass");
    const int width = in.targets.width(), height = in.targets.height();
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);

    // Tiles need the per-pixel velocity target ahead of the blur (object and shutter modes); the
    // camera mode reconstructs it inside the blur from depth, and a moving camera moves every
    // tile anyway.
    const int tileSize = in.settings.source == VelocitySource::Camera ? 0 : in.settings.tileSize;
    const int columns = tileSize > 0 ? (width + tileSize - 1) / tileSize : 0;
    const int rows = tileSize > 0 ? (height + tileSize - 1) / tileSize : 0;
    if (tileSize > 0) {
        classifyTiles(in, tileSize, columns, rows);
        // Still tiles keep exactly the unblurred colour.
        glCopyImageSubData(in.targets.hdrColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           in.targets.blurredColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0, width, height,
                           1);
    }

    // The string-view overload: a cached lookup allocates nothing (the steady-state test counts).
    const std::string_view velocitySource =
        in.settings.source == VelocitySource::Camera ? "1" : "0";
    const Program& program = tileSize > 0
                                 ? mShaders.get("motion_blur_tiles.vert", "motion_blur.frag",
                                                {{"VELOCITY_SOURCE", velocitySource}})
                                 : mShaders.get("fullscreen.vert", "motion_blur.frag",
                                                {{"VELOCITY_SOURCE", velocitySource}});
    program.use();
    program.set("uSamples", in.settings.samples);
    // Shutter velocities already span the open shutter; the others span one frame interval.
    program.set("uShutter",
                in.settings.source == VelocitySource::Shutter ? 1.0f : in.settings.shutter);
    program.set("uMaxBlurPixels", in.settings.maxBlurPixels);
    program.set("uReversedZ", in.frame.reversedZ ? 1 : 0);
    program.set("uTapsPerPixel", in.settings.tapsPerPixel);
    // NDC now -> NDC one frame ago, through world space (eq. 3.1 and 3.2 in one matrix).
    program.set("uReprojection", glm::mat4(in.frame.previousViewProjection() *
                                           glm::inverse(in.frame.viewProjection())));

    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.blurFramebuffer.id());
    glViewport(0, 0, width, height);
    glBindTextureUnit(TEXTURE_POST_COLOR, in.targets.hdrColor.id());
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindTextureUnit(TEXTURE_POST_DEPTH, in.targets.depth.id());
    for (GLuint unit : {TEXTURE_POST_COLOR, TEXTURE_POST_VELOCITY, TEXTURE_POST_DEPTH})
        glBindSampler(unit, 0);
    glBindVertexArray(mEmpty.id());
    if (tileSize > 0) {
        program.set("uTileColumns", columns);
        program.set("uTileSize", tileSize);
        program.set("uImageSize", glm::vec2(width, height));
        glBindTextureUnit(TEXTURE_POST_TILES, mTiles.id());
        glBindSampler(TEXTURE_POST_TILES, 0);
        glDrawArraysInstanced(GL_TRIANGLES, 0, 6, columns * rows);
    } else {
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
}

} // namespace penumbra
