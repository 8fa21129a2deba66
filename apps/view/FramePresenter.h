#pragma once
// Shows the renderer's display image in the window and reads the window back.
//
// Why a CPU round trip: Renderer keeps its targets private and has no "present" call, so the
// viewer takes the same 8-bit image penumbra-render writes (readDisplay()), uploads it to a
// texture and blits it 1:1 into the default framebuffer. A Renderer::displayTexture() (or a
// present(framebuffer) call) would make this a GPU-only blit.

#include "render/Image.h"
#include "render/gl/GlHandle.h"

#include <glm/glm.hpp>

namespace penumbra {

class FramePresenter {
public:
    // Copies `image` (rows top to bottom) to the default framebuffer, image pixel = window
    // pixel; the rest of a larger framebuffer is cleared to black.
    void present(const RgbaImage8& image, glm::ivec2 framebufferSize);
    // Clears the default framebuffer (no frame to show, e.g. after a shader error).
    void clear(glm::ivec2 framebufferSize);
    // The default framebuffer's back buffer as drawn so far (scene and panel), rows top to
    // bottom, alpha forced to 255.
    RgbaImage8 readWindow(glm::ivec2 framebufferSize) const;

private:
    GlTexture mTexture;
    GlFramebuffer mFramebuffer;
    glm::ivec2 mSize{0};
};

} // namespace penumbra
