#pragma once
// Shows the renderer's display image in the window and reads the window back.
//
// The display image stays on the GPU: one blit from the renderer's display framebuffer into the
// default framebuffer (no read-back to the CPU and upload per frame).

#include "render/image/Image.h"

#include <glm/glm.hpp>

namespace penumbra {

class FramePresenter {
public:
    // Copies the colour of framebuffer `source` (Renderer::displayFramebuffer(), `imageSize`
    // pixels) to the default framebuffer, image pixel = window pixel, both with row 0 at the
    // bottom; the rest of a larger framebuffer is cleared to black.
    void present(unsigned source, glm::ivec2 imageSize, glm::ivec2 framebufferSize);
    // Clears the default framebuffer (no frame to show, e.g. after a shader error).
    void clear(glm::ivec2 framebufferSize);
    // The default framebuffer's back buffer as drawn so far (scene and panel), rows top to
    // bottom, alpha forced to 255.
    RgbaImage8 readWindow(glm::ivec2 framebufferSize) const;
};

} // namespace penumbra
