#pragma once
// The frame's textures and framebuffers, sized to the output: the main pass's HDR colour
// (RGBA16F), velocity (RG16F, texture units per frame) and depth (16, 24 or 32F bits); the
// blurred HDR colour; the 8-bit display image (sRGB-encoded values). resize() recreates them
// only on a size or depth-format change.

#include "render/core/RenderSettings.h"
#include "render/gl/GlHandle.h"

#include <cstddef>

namespace penumbra {

class RenderTargets {
public:
    // withShadowFactors: also the main pass's shadow-factor target (RenderSettings::
    // shadowFactorOutput), attachment 2 of the main framebuffer.
    void resize(int width, int height, DepthFormat depthFormat = DepthFormat::Float32,
                bool withShadowFactors = false);
    bool hasShadowFactors() const { return bool(shadowFactors); }
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    // GPU memory of the textures above (0 before the first resize()).
    size_t bytes() const { return mBytes; }

    GlTexture hdrColor, velocity, depth, blurredColor, display;
    GlTexture shadowFactors; // RGBA16F, lights 0..3; empty unless asked for
    GlFramebuffer mainFramebuffer, blurFramebuffer, displayFramebuffer;

private:
    int mWidth = 0, mHeight = 0;
    DepthFormat mDepthFormat = DepthFormat::Float32;
    size_t mBytes = 0;
};

} // namespace penumbra
