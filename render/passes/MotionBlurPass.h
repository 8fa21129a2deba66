#pragma once
// Pass 3: full-screen motion blur (digest eq. 3.0-3.4, shaders/common/motion_blur.glsl). Three
// destinations (Inputs::destination), the same value per pixel:
// - BlurredColor: a pass of its own that writes the blurred HDR colour (the display pass then
//   reads it);
// - Display: gathered inside the display pass, straight into the 8-bit display target: one
//   full-screen pass and one HDR target write fewer (the renderer's default);
// - DisplayAndBlurredColor: the same draw also writes the blurred HDR colour as a second colour
//   output, for Renderer::readHdr() after a fused frame (RenderSettings::keepHdr).
// With settings.tileSize > 0 (object and shutter velocities, a still camera) it first finds
// each screen tile's longest blur at tile resolution and blurs only the moving tiles.
//
// Reads: targets.hdrColor, and targets.velocity (object and shutter velocities) or
// targets.depth and the camera matrices (camera velocities).
// Writes: targets.blurredColor and/or targets.display, as the destination says.

#include "render/RenderTargets.h"
#include "render/core/FrameContext.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

namespace penumbra {

class MotionBlurPass {
public:
    enum class Destination { BlurredColor, Display, DisplayAndBlurredColor };
    struct Inputs {
        RenderTargets& targets;
        const FrameContext& frame;
        // settings.motionBlur; the display destinations also apply its exposure and tone
        // mapping as DisplayPass does (still tiles get the plain display program).
        const RenderSettings& settings;
        Destination destination = Destination::BlurredColor;
    };
    struct Outputs {
        GLuint display = 0;      // targets.display, when written
        GLuint blurredColor = 0; // targets.blurredColor, when written
        // The tile grid whose moving tiles were blurred; 0: one full-screen triangle.
        int tileColumns = 0, tileRows = 0;
    };

    explicit MotionBlurPass(ShaderLibrary& shaders);
    Outputs execute(const Inputs& inputs);

private:
    struct TileGrid {
        int size = 0; // 0: no tiles, one full-screen triangle
        int columns = 0, rows = 0;
    };
    // The tiles this frame uses. A moving camera moves every tile at once, so tiles would only
    // cost their classification; the camera mode's velocities are the camera's by definition.
    static TileGrid tileGrid(const Inputs& inputs);
    // Renders the longest blur per tile into mTiles (recreated only when the tile grid's size
    // changes).
    void classifyTiles(const Inputs& inputs, const TileGrid& grid);
    // The two ways of running it.
    void blurIntoColor(const Inputs& inputs, const TileGrid& grid) const;
    void blurIntoDisplay(const Inputs& inputs, const TileGrid& grid) const;
    // The still tiles' blurred colour is exactly the unblurred one: copied, not drawn.
    static void copyUnblurred(const Inputs& inputs);
    void setBlurUniforms(const Program& program, const Inputs& inputs) const;
    // Binds the blur's input textures and the state both ways of running it share.
    void bindInputs(const Inputs& inputs) const;
    // Draws the moving (or the still) tiles of `grid` with `program`, which uses
    // motion_blur_tiles.vert.
    void drawTiles(const Program& program, const TileGrid& grid, const Inputs& inputs,
                   bool moving) const;

    ShaderLibrary& mShaders;
    GlVertexArray mEmpty; // the full-screen triangle is generated from gl_VertexID
    GlTexture mTiles;     // R32F, one texel per tile: the longest blur in pixels
    GlFramebuffer mTileFramebuffer;
    int mTileColumns = 0, mTileRows = 0;
};

} // namespace penumbra
