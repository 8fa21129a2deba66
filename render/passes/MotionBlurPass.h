#pragma once
// Pass 3: full-screen motion blur (digest eq. 3.0-3.4). Reads the HDR colour and either the
// velocity target (object mode) or depth plus the camera matrices (camera mode) and writes the
// blurred HDR colour. With settings.tileSize > 0 (object mode) it first finds each screen
// tile's longest blur at tile resolution, copies the colour, and blurs only the moving tiles.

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

private:
    // Renders the longest blur per tile into mTiles (recreated only when the tile grid's size
    // changes).
    void classifyTiles(const Inputs& inputs, int tileSize, int columns, int rows);

    ShaderLibrary& mShaders;
    GlVertexArray mEmpty; // the full-screen triangle is generated from gl_VertexID
    GlTexture mTiles;     // R32F, one texel per tile: the longest blur in pixels
    GlFramebuffer mTileFramebuffer;
    int mTileColumns = 0, mTileRows = 0;
};

} // namespace penumbra
