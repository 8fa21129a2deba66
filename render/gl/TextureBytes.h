#pragma once
// Bytes of GPU memory per texel of the internal formats the renderer allocates, so the frame
// statistics can report what its render targets and shadow maps hold. 24-bit depth counts as 4
// bytes: drivers store it padded to 32 bits (D24X8).

#include <GL/glew.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace penumbra {

inline size_t bytesPerTexel(GLenum internalFormat) {
    switch (internalFormat) {
    case GL_RGBA32F:
        return 16;
    case GL_RGBA16F:
        return 8;
    case GL_RG16F:
    case GL_RGBA8:
    case GL_SRGB8_ALPHA8:
    case GL_R32F:
    case GL_DEPTH_COMPONENT24:
    case GL_DEPTH_COMPONENT32:
    case GL_DEPTH_COMPONENT32F:
    case GL_DEPTH24_STENCIL8:
        return 4;
    case GL_DEPTH_COMPONENT16:
    case GL_RG8:
    case GL_R16F:
        return 2;
    case GL_R8:
        return 1;
    case GL_DEPTH32F_STENCIL8:
        return 8;
    default:
        throw std::invalid_argument("bytesPerTexel(): internal format " +
                                    std::to_string(internalFormat) + " is not in the table");
    }
}

} // namespace penumbra
