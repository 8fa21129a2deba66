#include "FramePresenter.h"

#include <GL/glew.h>

#include <cstring>

namespace penumbra {

void FramePresenter::clear(glm::ivec2 framebufferSize) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, framebufferSize.x, framebufferSize.y);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void FramePresenter::present(const RgbaImage8& image, glm::ivec2 framebufferSize) {
    if (image.width <= 0 || image.height <= 0) {
        clear(framebufferSize);
        return;
    }
    if (mSize != glm::ivec2(image.width, image.height)) {
        mTexture = GlTexture::create(GL_TEXTURE_2D);
        glTextureStorage2D(mTexture.id(), 1, GL_RGBA8, image.width, image.height);
        mFramebuffer = GlFramebuffer::create();
        glNamedFramebufferTexture(mFramebuffer.id(), GL_COLOR_ATTACHMENT0, mTexture.id(), 0);
        mSize = {image.width, image.height};
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(mTexture.id(), 0, 0, 0, image.width, image.height, GL_RGBA,
                        GL_UNSIGNED_BYTE, image.pixels.data());
    clear(framebufferSize);
    // The image's first row is the top one, GL's framebuffer row 0 the bottom: flip while
    // copying. Same size, so the copy is exact (no filtering).
    glBlitNamedFramebuffer(mFramebuffer.id(), 0, 0, 0, image.width, image.height, 0,
                           framebufferSize.y, image.width, framebufferSize.y - image.height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

RgbaImage8 FramePresenter::readWindow(glm::ivec2 framebufferSize) const {
    RgbaImage8 image;
    image.width = framebufferSize.x;
    image.height = framebufferSize.y;
    const size_t rowBytes = size_t(image.width) * 4;
    std::vector<uint8_t> bottomUp(rowBytes * size_t(image.height));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
    image.pixels.resize(bottomUp.size());
    for (int y = 0; y < image.height; ++y)
        std::memcpy(&image.pixels[size_t(y) * rowBytes],
                    &bottomUp[size_t(image.height - 1 - y) * rowBytes], rowBytes);
    for (size_t i = 3; i < image.pixels.size(); i += 4)
        image.pixels[i] = 255; // the window's alpha is whatever the blending left
    return image;
}

} // namespace penumbra
