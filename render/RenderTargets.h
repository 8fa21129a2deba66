#pragma once
// The frame's textures and framebuffers, sized to the output: the main pass's HDR colour
// (RGBA16F), velocity (RG16F, texture units per frame) and depth (32F); the blurred HDR colour;
// the 8-bit display image (sRGB-encoded values). resize() recreates them only on a size change.

#include "render/gl/GlHandle.h"

#include <cstddef>

namespace penumbra {

class RenderTargets {
public:
    void resize(int width, int height);
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    // GPU memory of the textures above (0 before the first resize()).
    size_t bytes() const { return mBytes; }

    GlTexture hdrColor, velocity, depth, blurredColor, display;
    GlFramebuffer mainFramebuffer, blurFramebuffer, displayFramebuffer;

private:
    int mWidth = 0, mHeight = 0;
    size_t mBytes = 0;
};

} // namespace penumbra
