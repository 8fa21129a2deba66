#pragma once
// Headless OpenGL 4.5 core context on the EGL device platform (EGL_EXT_platform_device):
// no window system, no pbuffer, rendering goes into framebuffer objects. The same code runs on
// Mesa (llvmpipe or a GPU) and on NVIDIA's headless EGL driver.

#include "render/platform/GlContext.h"

#include <memory>
#include <string>

namespace penumbra {

struct EglContextOptions {
    int deviceIndex = 0; // which of eglQueryDevicesEXT's devices
    int majorVersion = 4;
    int minorVersion = 5;
    bool debug = false; // request a debug context (KHR_debug messages)
};

class EglContext final : public GlContext {
public:
    // Creates the context and makes it current. Returns null and fills `error` (what failed,
    // with the EGL error code) when any step fails; never aborts.
    [[nodiscard]] static std::unique_ptr<EglContext> tryCreate(const EglContextOptions& options,
                                                               std::string& error);
    ~EglContext() override;

    [[nodiscard]] bool makeCurrent() override;
    void doneCurrent() override;
    void swapBuffers() override {}
    glm::ivec2 framebufferSize() const override { return {0, 0}; }
    GlProc getProcAddress(const char* name) const override;
    std::string description() const override { return mDescription; }

private:
    EglContext() = default;
    void* mDisplay = nullptr; // EGLDisplay
    void* mContext = nullptr; // EGLContext
    std::string mDescription;
};

} // namespace penumbra
