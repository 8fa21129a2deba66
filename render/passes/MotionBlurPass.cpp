#include "render/passes/MotionBlurPass.h"

#include "render/gl/DebugGroup.h"
#include "render/passes/DisplayPass.h"

#include "render/ShaderConstants.h"
#include "shaders/common/bindings.glsl"

#include <stdexcept>
#include <string>
#include <string_view>

namespace penumbra {

namespace {

std::string_view velocitySourceDefine(const MotionBlurSettings& settings) {
    // Object and shutter velocities are both in the main pass's velocity target.
    return settings.source == VelocitySource::Camera ? PENUMBRA_DEFINE_TEXT(VELOCITY_FROM_DEPTH)
                                                     : PENUMBRA_DEFINE_TEXT(VELOCITY_FROM_TARGET);
}

std::string_view nearestTapsDefine(const MotionBlurSettings& settings) {
    return settings.bilinearTaps ? "0" : "1";
}

} // namespace

MotionBlurPass::MotionBlurPass(ShaderLibrary& shaders)
    : mShaders(shaders), mEmpty(GlVertexArray::create()) {}

MotionBlurPass::TileGrid MotionBlurPass::tileGrid(const Inputs& in) {
    const bool cameraMoved = in.frame.viewProjection() != in.frame.previousViewProjection();
    if (in.settings.tileSize <= 0 || in.settings.source == VelocitySource::Camera || cameraMoved)
        return {};
    const int size = in.settings.tileSize;
    return {size, (in.targets.width() + size - 1) / size, (in.targets.height() + size - 1) / size};
}

void MotionBlurPass::classifyTiles(const Inputs& in, const TileGrid& grid) {
    DebugGroup group("Motion Blur Tiles");
    if (grid.columns != mTileColumns || grid.rows != mTileRows || !mTiles) {
        mTiles = GlTexture::create(GL_TEXTURE_2D);
        glTextureStorage2D(mTiles.id(), 1, GL_R32F, grid.columns, grid.rows);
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
        mTileColumns = grid.columns;
        mTileRows = grid.rows;
    }
    const Program& program = mShaders.get("fullscreen.vert", "motion_blur_tile_max.frag");
    program.use();
    program.set("uTileSize", grid.size);
    program.set("uShutter", in.settings.shutter);
    glBindFramebuffer(GL_FRAMEBUFFER, mTileFramebuffer.id());
    glViewport(0, 0, grid.columns, grid.rows);
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindSampler(TEXTURE_POST_VELOCITY, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MotionBlurPass::setBlurUniforms(const Program& program, const Inputs& in) const {
    program.set("uSamples", in.settings.samples);
    // Shutter velocities already span the open shutter; the others span one frame interval.
    program.set("uShutter",
                in.settings.source == VelocitySource::Shutter ? 1.0f : in.settings.shutter);
    program.set("uMaxBlurPixels", in.settings.maxBlurPixels);
    program.set("uTapsPerPixel", in.settings.tapsPerPixel);
    if (in.settings.source == VelocitySource::Camera) {
        program.set("uReversedZ", in.frame.reversedZ ? 1 : 0);
        // NDC now -> NDC one frame ago, through world space (eq. 3.1 and 3.2 in one matrix).
        program.set("uReprojection", glm::mat4(in.frame.previousViewProjection() *
                                               glm::inverse(in.frame.viewProjection())));
    }
}

void MotionBlurPass::bindInputs(const Inputs& in) const {
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);
    glViewport(0, 0, in.targets.width(), in.targets.height());
    glBindTextureUnit(TEXTURE_POST_COLOR, in.targets.hdrColor.id());
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindTextureUnit(TEXTURE_POST_DEPTH, in.targets.depth.id());
    for (GLuint unit : {TEXTURE_POST_COLOR, TEXTURE_POST_VELOCITY, TEXTURE_POST_DEPTH})
        glBindSampler(unit, 0);
    glBindVertexArray(mEmpty.id());
}

void MotionBlurPass::drawTiles(const Program& program, const TileGrid& grid, const Inputs& in,
                               bool moving) const {
    program.set("uTileColumns", grid.columns);
    program.set("uTileSize", grid.size);
    program.set("uImageSize", glm::vec2(in.targets.width(), in.targets.height()));
    program.set("uMovingTiles", moving ? 1 : 0);
    glBindTextureUnit(TEXTURE_POST_TILES, mTiles.id());
    glBindSampler(TEXTURE_POST_TILES, 0);
    glDrawArraysInstanced(GL_TRIANGLES, 0, 6, grid.columns * grid.rows);
}

void MotionBlurPass::execute(const Inputs& in) {
    DebugGroup group("Motion Blur Pass");
    const TileGrid grid = tileGrid(in);
    if (grid.size > 0) {
        classifyTiles(in, grid);
        // Still tiles keep exactly the unblurred colour.
        glCopyImageSubData(in.targets.hdrColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           in.targets.blurredColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                           in.targets.width(), in.targets.height(), 1);
    }
    // The string-view overload: a cached lookup allocates nothing (the steady-state test counts).
    const Program& program = mShaders.get(
        grid.size > 0 ? "motion_blur_tiles.vert" : "fullscreen.vert", "motion_blur.frag",
        {{"VELOCITY_SOURCE", velocitySourceDefine(in.settings)},
         {"NEAREST_TAPS", nearestTapsDefine(in.settings)}});
    program.use();
    setBlurUniforms(program, in);
    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.blurFramebuffer.id());
    bindInputs(in);
    if (grid.size > 0)
        drawTiles(program, grid, in, true);
    else
        glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MotionBlurPass::executeIntoDisplay(const Inputs& in, const RenderSettings& display) {
    DebugGroup group("Motion Blur + Display Pass");
    const TileGrid grid = tileGrid(in);
    if (grid.size > 0)
        classifyTiles(in, grid);
    const std::string_view toneMapping = DisplayPass::toneMappingDefine(display.toneMapping);
    const std::string_view vertex = grid.size > 0 ? "motion_blur_tiles.vert" : "fullscreen.vert";
    const Program& blurred = mShaders.get(vertex, "display.frag",
                                          {{"MOTION_BLUR", "1"},
                                           {"VELOCITY_SOURCE", velocitySourceDefine(in.settings)},
                                           {"NEAREST_TAPS", nearestTapsDefine(in.settings)},
                                           {"TONE_MAPPING", toneMapping}});
    blurred.use();
    setBlurUniforms(blurred, in);
    DisplayPass::setUniforms(blurred, display);
    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.displayFramebuffer.id());
    bindInputs(in);
    if (grid.size == 0) {
        glDrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    drawTiles(blurred, grid, in, true);
    const Program& still =
        mShaders.get("motion_blur_tiles.vert", "display.frag", {{"TONE_MAPPING", toneMapping}});
    still.use();
    DisplayPass::setUniforms(still, display);
    drawTiles(still, grid, in, false);
}

} // namespace penumbra
