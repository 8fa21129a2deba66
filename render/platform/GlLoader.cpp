#include "render/platform/GlLoader.h"

#include <GL/glew.h>

namespace penumbra {

namespace {

constexpr const char* kNoContext = "no OpenGL 4.x context: install Mesa's EGL or a GPU driver";

} // namespace

std::string loadGlFunctions() {
    // Core profiles do not list extensions through glGetString(GL_EXTENSIONS), which GLEW's
    // classic path uses; experimental mode loads every entry point the driver exports.
    glewExperimental = GL_TRUE;
    GLenum status = glewInit();
    // Debian's GLEW is built for GLX. Under an EGL context glewInit first loads the GL entry
    // points, then fails to find a GLX display: that exact code is expected and harmless.
    if (status != GLEW_OK && status != GLEW_ERROR_NO_GLX_DISPLAY) {
        return std::string(kNoContext) +
               " (glewInit: " + reinterpret_cast<const char*>(glewGetErrorString(status)) + ")";
    }
    glGetError(); // GLEW's probing may leave GL_INVALID_ENUM behind on core profiles

    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45) {
        return std::string(kNoContext) + " (the current context is OpenGL " +
               std::to_string(major) + "." + std::to_string(minor) + ", 4.5 is needed)";
    }

    // The entry points the renderer uses beyond 1.1; a driver that reports 4.5 but lacks one of
    // these would crash later, so name it now.
    struct Entry {
        const char* name;
        const void* pointer;
    };
    const Entry entries[] = {
        {"glCreateBuffers", reinterpret_cast<const void*>(glCreateBuffers)},
        {"glNamedBufferStorage", reinterpret_cast<const void*>(glNamedBufferStorage)},
        {"glNamedBufferSubData", reinterpret_cast<const void*>(glNamedBufferSubData)},
        {"glCreateVertexArrays", reinterpret_cast<const void*>(glCreateVertexArrays)},
        {"glVertexArrayVertexBuffer", reinterpret_cast<const void*>(glVertexArrayVertexBuffer)},
        {"glVertexArrayAttribFormat", reinterpret_cast<const void*>(glVertexArrayAttribFormat)},
        {"glVertexArrayElementBuffer", reinterpret_cast<const void*>(glVertexArrayElementBuffer)},
        {"glCreateTextures", reinterpret_cast<const void*>(glCreateTextures)},
        {"glTextureStorage2D", reinterpret_cast<const void*>(glTextureStorage2D)},
        {"glTextureSubImage2D", reinterpret_cast<const void*>(glTextureSubImage2D)},
        {"glTextureParameteri", reinterpret_cast<const void*>(glTextureParameteri)},
        {"glGenerateTextureMipmap", reinterpret_cast<const void*>(glGenerateTextureMipmap)},
        {"glBindTextureUnit", reinterpret_cast<const void*>(glBindTextureUnit)},
        {"glCreateSamplers", reinterpret_cast<const void*>(glCreateSamplers)},
        {"glCreateFramebuffers", reinterpret_cast<const void*>(glCreateFramebuffers)},
        {"glNamedFramebufferTexture", reinterpret_cast<const void*>(glNamedFramebufferTexture)},
        {"glNamedFramebufferTextureLayer",
         reinterpret_cast<const void*>(glNamedFramebufferTextureLayer)},
        {"glNamedFramebufferDrawBuffers",
         reinterpret_cast<const void*>(glNamedFramebufferDrawBuffers)},
        {"glCheckNamedFramebufferStatus",
         reinterpret_cast<const void*>(glCheckNamedFramebufferStatus)},
        {"glClearNamedFramebufferfv", reinterpret_cast<const void*>(glClearNamedFramebufferfv)},
        {"glCreateShader", reinterpret_cast<const void*>(glCreateShader)},
        {"glShaderSource", reinterpret_cast<const void*>(glShaderSource)},
        {"glCreateProgram", reinterpret_cast<const void*>(glCreateProgram)},
        {"glProgramUniformMatrix4fv", reinterpret_cast<const void*>(glProgramUniformMatrix4fv)},
        {"glBindBufferBase", reinterpret_cast<const void*>(glBindBufferBase)},
        {"glCreateQueries", reinterpret_cast<const void*>(glCreateQueries)},
        {"glGetQueryObjectui64v", reinterpret_cast<const void*>(glGetQueryObjectui64v)},
        {"glGetTextureImage", reinterpret_cast<const void*>(glGetTextureImage)},
        {"glObjectLabel", reinterpret_cast<const void*>(glObjectLabel)},
        {"glPushDebugGroup", reinterpret_cast<const void*>(glPushDebugGroup)},
    };
    for (const Entry& entry : entries) {
        if (!entry.pointer)
            return std::string(kNoContext) + " (the driver does not export " + entry.name + ")";
    }
    return {};
}

std::string glVersionDescription() {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

std::string glRendererName() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return renderer ? renderer : "";
}

} // namespace penumbra
