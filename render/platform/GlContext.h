#pragma once
// One interface for the OpenGL contexts the programs run on: EglContext (headless, renders into
// framebuffer objects only) and GlfwContext (a window). The renderer itself never sees either;
// it only needs a current OpenGL 4.5 core context whose entry points GlLoader has loaded.
//
//     std::string error;
//     auto context = EglContext::tryCreate({}, error);
//     if (!context || !(error = loadGlFunctions()).empty()) { report(error); return 1; }

#include <glm/glm.hpp>

#include <string>

namespace penumbra {

using GlProc = void (*)();

class GlContext {
public:
    virtual ~GlContext() = default;
    GlContext() = default;
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Makes the context current on the calling thread; false if the platform refused.
    [[nodiscard]] virtual bool makeCurrent() = 0;
    // Leaves no context current on the calling thread.
    virtual void doneCurrent() = 0;
    // Presents the back buffer (no-op for surfaceless contexts).
    virtual void swapBuffers() = 0;
    // The default framebuffer's size in pixels; (0, 0) when there is none (headless).
    virtual glm::ivec2 framebufferSize() const = 0;
    virtual GlProc getProcAddress(const char* name) const = 0;
    // "EGL 1.5 device 0: llvmpipe (...)" and the like, for logs.
    virtual std::string description() const = 0;
};

} // namespace penumbra
