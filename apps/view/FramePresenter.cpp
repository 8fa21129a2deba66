#include "FramePresenter.h"

#include <GL/glew.h>

namespace penumbra {

void FramePresenter::clear(glm::ivec2 framebufferSize) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, framebufferSize.x, framebufferSize.y);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

void FramePresenter::present(unsigned source, glm::ivec2 imageSize, glm::ivec2 framebufferSize) {
    clear(framebufferSize);
    if (imageSize.x <= 0 || imageSize.y <= 0)
        return;
    // Both framebuffers keep GL's bottom-up rows and the image its size: an exact copy at the
    // window's top-left corner (no flip, no filtering).
    const int top = framebufferSize.y;
    glBlitNamedFramebuffer(source, 0, 0, 0, imageSize.x, imageSize.y, 0, top - imageSize.y,
                           imageSize.x, top, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

RgbaImage8 FramePresenter::readWindow(glm::ivec2 framebufferSize) const {
    RgbaImage8 image;
    image.width = framebufferSize.x;
    image.height = framebufferSize.y;
    image.pixels.resize(size_t(image.width) * size_t(image.height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    flipRows(image);
    for (size_t i = 3; i < image.pixels.size(); i += 4)
        image.pixels[i] = 255; // the window's alpha is whatever the blending left
    return image;
}

} // namespace penumbra
