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
    const MotionBlurSettings& blur = in.settings.motionBlur;
    const bool cameraMoved = in.frame.viewProjection() != in.frame.previousViewProjection();
    if (blur.tileSize <= 0 || blur.source == VelocitySource::Camera || cameraMoved)
        return {};
    const int size = blur.tileSize;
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
    program.set("uShutter", in.settings.motionBlur.shutter);
    glBindFramebuffer(GL_FRAMEBUFFER, mTileFramebuffer.id());
    glViewport(0, 0, grid.columns, grid.rows);
    glBindTextureUnit(TEXTURE_POST_VELOCITY, in.targets.velocity.id());
    glBindSampler(TEXTURE_POST_VELOCITY, 0);
    glBindVertexArray(mEmpty.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MotionBlurPass::setBlurUniforms(const Program& program, const Inputs& in) const {
    const MotionBlurSettings& blur = in.settings.motionBlur;
    program.set("uSamples", blur.samples);
    // Shutter velocities already span the open shutter; the others span one frame interval.
    program.set("uShutter", blur.source == VelocitySource::Shutter ? 1.0f : blur.shutter);
    program.set("uMaxBlurPixels", blur.maxBlurPixels);
    program.set("uTapsPerPixel", blur.tapsPerPixel);
    if (blur.source == VelocitySource::Camera) {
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

MotionBlurPass::Outputs MotionBlurPass::execute(const Inputs& in) {
    const bool intoDisplay = in.destination != Destination::BlurredColor;
    DebugGroup group(intoDisplay ? "Motion Blur + Display Pass" : "Motion Blur Pass");
    const TileGrid grid = tileGrid(in);
    if (grid.size > 0)
        classifyTiles(in, grid);
    if (intoDisplay)
        blurIntoDisplay(in, grid);
    else
        blurIntoColor(in, grid);
    Outputs out;
    out.display = intoDisplay ? in.targets.display.id() : 0;
    out.blurredColor = in.destination != Destination::Display ? in.targets.blurredColor.id() : 0;
    out.tileColumns = grid.columns;
    out.tileRows = grid.rows;
    return out;
}

void MotionBlurPass::copyUnblurred(const Inputs& in) {
    glCopyImageSubData(in.targets.hdrColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0,
                       in.targets.blurredColor.id(), GL_TEXTURE_2D, 0, 0, 0, 0, in.targets.width(),
                       in.targets.height(), 1);
}

void MotionBlurPass::blurIntoColor(const Inputs& in, const TileGrid& grid) const {
    if (grid.size > 0)
        copyUnblurred(in);
    // The string-view overload: a cached lookup allocates nothing (the steady-state test counts).
    const Program& program = mShaders.get(
        grid.size > 0 ? "motion_blur_tiles.vert" : "fullscreen.vert", "motion_blur.frag",
        {{"VELOCITY_SOURCE", velocitySourceDefine(in.settings.motionBlur)},
         {"NEAREST_TAPS", nearestTapsDefine(in.settings.motionBlur)}});
    program.use();
    setBlurUniforms(program, in);
    glBindFramebuffer(GL_FRAMEBUFFER, in.targets.blurFramebuffer.id());
    bindInputs(in);
    if (grid.size > 0)
        drawTiles(program, grid, in, true);
    else
        glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MotionBlurPass::blurIntoDisplay(const Inputs& in, const TileGrid& grid) const {
    const MotionBlurSettings& blur = in.settings.motionBlur;
    const bool withColor = in.destination == Destination::DisplayAndBlurredColor;
    if (withColor && grid.size > 0)
        copyUnblurred(in); // as blurIntoColor() does, so readHdr() gets the same image
    const std::string_view toneMapping = DisplayPass::toneMappingDefine(in.settings.toneMapping);
    const std::string_view vertex = grid.size > 0 ? "motion_blur_tiles.vert" : "fullscreen.vert";
    // BLURRED_COLOR_OUTPUT only with the colour: without it, the variant is the plain fused one.
    const Program& blurred = withColor
                                 ? mShaders.get(vertex, "display.frag",
                                                {{"MOTION_BLUR", "1"},
                                                 {"BLURRED_COLOR_OUTPUT", "1"},
                                                 {"VELOCITY_SOURCE", velocitySourceDefine(blur)},
                                                 {"NEAREST_TAPS", nearestTapsDefine(blur)},
                                                 {"TONE_MAPPING", toneMapping}})
                                 : mShaders.get(vertex, "display.frag",
                                                {{"MOTION_BLUR", "1"},
                                                 {"VELOCITY_SOURCE", velocitySourceDefine(blur)},
                                                 {"NEAREST_TAPS", nearestTapsDefine(blur)},
                                                 {"TONE_MAPPING", toneMapping}});
    blurred.use();
    setBlurUniforms(blurred, in);
    DisplayPass::setUniforms(blurred, in.settings);
    glBindFramebuffer(GL_FRAMEBUFFER, withColor ? in.targets.displayAndBlurFramebuffer.id()
                                                : in.targets.displayFramebuffer.id());
    bindInputs(in);
    if (grid.size == 0) {
        glDrawArrays(GL_TRIANGLES, 0, 3);
        return;
    }
    drawTiles(blurred, grid, in, true);
    // Still tiles: the display value only (their blurred colour was copied).
    if (withColor)
        glBindFramebuffer(GL_FRAMEBUFFER, in.targets.displayFramebuffer.id());
    const Program& still =
        mShaders.get("motion_blur_tiles.vert", "display.frag", {{"TONE_MAPPING", toneMapping}});
    still.use();
    DisplayPass::setUniforms(still, in.settings);
    drawTiles(still, grid, in, false);
}

} // namespace penumbra
