#include "render/RenderTargets.h"

#include "render/gl/TextureBytes.h"

#include <stdexcept>
#include <string>

namespace penumbra {

namespace {

GlTexture makeTarget(GLenum format, int width, int height, const char* label, size_t& bytes) {
    bytes += size_t(width) * size_t(height) * bytesPerTexel(format);
    GlTexture texture = GlTexture::create(GL_TEXTURE_2D);
    glTextureStorage2D(texture.id(), 1, format, width, height);
    // The post passes read exact texels (texelFetch) or sample along a line (linear).
    glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    texture.label(label);
    return texture;
}

void checkComplete(const GlFramebuffer& framebuffer, const char* name) {
    GLenum status = glCheckNamedFramebufferStatus(framebuffer.id(), GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error(std::string("RenderTargets: framebuffer '") + name +
                                 "' is incomplete (status " + std::to_string(status) + ")");
}

GLenum depthInternalFormat(DepthFormat format) {
    switch (format) {
    case DepthFormat::Fixed16:
        return GL_DEPTH_COMPONENT16;
    case DepthFormat::Fixed24:
        return GL_DEPTH_COMPONENT24;
    case DepthFormat::Float32:
        break;
    }
    return GL_DEPTH_COMPONENT32F;
}

} // namespace

void RenderTargets::resize(int width, int height, DepthFormat depthFormat, bool withShadowFactors,
                           bool withHdr) {
    withHdr = withHdr || withShadowFactors;
    const bool sameSize =
        width == mWidth && height == mHeight && depthFormat == mDepthFormat && directFramebuffer;
    if (sameSize) {
        if (withHdr && (!hasHdr() || withShadowFactors != hasShadowFactors()))
            makeHdr(withShadowFactors);
        return;
    }
    mWidth = width;
    mHeight = height;
    mDepthFormat = depthFormat;
    mBytes = 0;
    depth = makeTarget(depthInternalFormat(depthFormat), width, height, "depth", mBytes);
    glTextureParameteri(depth.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(depth.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    display = makeTarget(GL_RGBA8, width, height, "display", mBytes);

    displayFramebuffer = GlFramebuffer::create();
    displayFramebuffer.label("display");
    glNamedFramebufferTexture(displayFramebuffer.id(), GL_COLOR_ATTACHMENT0, display.id(), 0);
    checkComplete(displayFramebuffer, "display");

    directFramebuffer = GlFramebuffer::create();
    directFramebuffer.label("direct");
    glNamedFramebufferTexture(directFramebuffer.id(), GL_COLOR_ATTACHMENT0, display.id(), 0);
    glNamedFramebufferTexture(directFramebuffer.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    checkComplete(directFramebuffer, "direct");

    hdrColor = {};
    velocity = {};
    blurredColor = {};
    shadowFactors = {};
    mainFramebuffer = {};
    blurFramebuffer = {};
    displayAndBlurFramebuffer = {};
    if (withHdr)
        makeHdr(withShadowFactors);
}

void RenderTargets::makeHdr(bool withShadowFactors) {
    if (!hasHdr()) {
        hdrColor = makeTarget(GL_RGBA16F, mWidth, mHeight, "hdr-color", mBytes);
        velocity = makeTarget(GL_RG16F, mWidth, mHeight, "velocity", mBytes);
        blurredColor = makeTarget(GL_RGBA16F, mWidth, mHeight, "blurred-color", mBytes);

        blurFramebuffer = GlFramebuffer::create();
        blurFramebuffer.label("motion-blur");
        glNamedFramebufferTexture(blurFramebuffer.id(), GL_COLOR_ATTACHMENT0, blurredColor.id(), 0);
        checkComplete(blurFramebuffer, "motion-blur");

        displayAndBlurFramebuffer = GlFramebuffer::create();
        displayAndBlurFramebuffer.label("display-and-blur");
        glNamedFramebufferTexture(displayAndBlurFramebuffer.id(), GL_COLOR_ATTACHMENT0,
                                  display.id(), 0);
        glNamedFramebufferTexture(displayAndBlurFramebuffer.id(), GL_COLOR_ATTACHMENT1,
                                  blurredColor.id(), 0);
        const GLenum outputs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
        glNamedFramebufferDrawBuffers(displayAndBlurFramebuffer.id(), 2, outputs);
        checkComplete(displayAndBlurFramebuffer, "display-and-blur");
    }
    if (hasShadowFactors()) {
        shadowFactors = {};
        mBytes -= size_t(mWidth) * size_t(mHeight) * bytesPerTexel(GL_RGBA16F);
    }
    mainFramebuffer = GlFramebuffer::create();
    mainFramebuffer.label("main");
    glNamedFramebufferTexture(mainFramebuffer.id(), GL_COLOR_ATTACHMENT0, hdrColor.id(), 0);
    glNamedFramebufferTexture(mainFramebuffer.id(), GL_COLOR_ATTACHMENT1, velocity.id(), 0);
    glNamedFramebufferTexture(mainFramebuffer.id(), GL_DEPTH_ATTACHMENT, depth.id(), 0);
    if (withShadowFactors) {
        shadowFactors = makeTarget(GL_RGBA16F, mWidth, mHeight, "shadow-factors", mBytes);
        glNamedFramebufferTexture(mainFramebuffer.id(), GL_COLOR_ATTACHMENT2, shadowFactors.id(),
                                  0);
    }
    const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
    glNamedFramebufferDrawBuffers(mainFramebuffer.id(), withShadowFactors ? 3 : 2, buffers);
    checkComplete(mainFramebuffer, "main");
}

} // namespace penumbra
