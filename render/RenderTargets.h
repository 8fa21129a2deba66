#pragma once
// The frame's textures and framebuffers, sized to the output. Always: the 8-bit display image
// (sRGB-encoded values) and the depth buffer (16, 24 or 32F bits), which a frame rendered
// straight to the display uses (directFramebuffer). Only once a frame needs them (motion blur,
// an HDR read-back, the shadow-factor output): the main pass's HDR colour (RGBA16F), velocity
// (RG16F, texture units per frame) and the blurred HDR colour. resize() recreates everything
// on a size or depth-format change; the HDR set, once made, stays until then, so a viewer
// that alternates between still and moving frames does not churn GPU memory.

#include "render/core/RenderSettings.h"
#include "render/gl/GlHandle.h"

#include <cstddef>

namespace penumbra {

class RenderTargets {
public:
    // withHdr: also the HDR set (made on the first call that asks for it). withShadowFactors
    // (needs withHdr): the main pass's shadow-factor target (RenderSettings::
    // shadowFactorOutput), attachment 2 of the main framebuffer.
    void resize(int width, int height, DepthFormat depthFormat = DepthFormat::Float32,
                bool withShadowFactors = false, bool withHdr = true);
    bool hasHdr() const { return bool(mainFramebuffer); }
    bool hasShadowFactors() const { return bool(shadowFactors); }
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    // GPU memory of the textures that exist (0 before the first resize()).
    size_t bytes() const { return mBytes; }

    GlTexture depth, display;
    GlFramebuffer displayFramebuffer; // display only: the display and blur-into-display passes
    GlFramebuffer directFramebuffer;  // display + depth: a main pass with tone mapping built in
    // The HDR set (empty until asked for).
    GlTexture hdrColor, velocity, blurredColor;
    GlTexture shadowFactors; // RGBA16F, lights 0..3; empty unless asked for
    GlFramebuffer mainFramebuffer, blurFramebuffer;
    // display (attachment 0) and blurredColor (1): the blur fused into the display pass that
    // also keeps the blurred HDR colour (RenderSettings::keepHdr).
    GlFramebuffer displayAndBlurFramebuffer;

private:
    void makeHdr(bool withShadowFactors);

    int mWidth = 0, mHeight = 0;
    DepthFormat mDepthFormat = DepthFormat::Float32;
    size_t mBytes = 0;
};

} // namespace penumbra
