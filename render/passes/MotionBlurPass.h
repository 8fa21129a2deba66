#pragma once
// Pass 3: full-screen motion blur (digest eq. 3.0-3.4, shaders/common/motion_blur.glsl). Reads
// the HDR colour and either the velocity target (object mode) or depth plus the camera
// matrices (camera mode). Two ways to run it, same value per pixel:
// - execute(): a pass of its own that writes the blurred HDR colour (Renderer::readHdr());
// - executeIntoDisplay(): gathered inside the display pass, straight into the 8-bit display
//   target: one full-screen pass and one HDR target write fewer (the renderer's default).
// With settings.tileSize > 0 (object and shutter velocities, a still camera) it first finds
// each screen tile's longest blur at tile resolution and blurs only the moving tiles.

#include "render/RenderTargets.h"
#include "render/core/FrameContext.h"
#include "render/core/RenderSettings.h"
#include "render/gl/ShaderLibrary.h"

namespace penumbra {

class MotionBlurPass {
public:
    struct Inputs {
        RenderTargets& targets;
        const FrameContext& frame;
        const MotionBlurSettings& settings;
    };

    explicit MotionBlurPass(ShaderLibrary& shaders);
    // Writes targets.blurredColor.
    void execute(const Inputs& inputs);
    // Writes targets.display: the blurred colour tone-mapped as DisplayPass does with
    // `display`'s tone mapping and exposure (still tiles get the plain display program).
    void executeIntoDisplay(const Inputs& inputs, const RenderSettings& display);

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
