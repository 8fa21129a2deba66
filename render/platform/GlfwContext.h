#pragma once
// Windowed OpenGL 4.5 core context through GLFW (the viewer's; the headless programs use
// EglContext). The window owns the context; destroying this object closes it.

#include "render/platform/GlContext.h"

#include <memory>
#include <string>

struct GLFWwindow;

namespace penumbra {

struct GlfwContextOptions {
    int width = 1280;
    int height = 720;
    std::string title = "Penumbra";
    bool visible = true;
    bool vsync = true;
};

class GlfwContext final : public GlContext {
public:
    // Null plus `error` when GLFW cannot initialise (no display) or the driver has no 4.5 core.
    [[nodiscard]] static std::unique_ptr<GlfwContext> tryCreate(const GlfwContextOptions& options,
                                                                std::string& error);
    ~GlfwContext() override;

    [[nodiscard]] bool makeCurrent() override;
    void doneCurrent() override;
    void swapBuffers() override;
    glm::ivec2 framebufferSize() const override;
    GlProc getProcAddress(const char* name) const override;
    std::string description() const override { return "GLFW window"; }

    GLFWwindow* window() const { return mWindow; }

private:
    GlfwContext() = default;
    GLFWwindow* mWindow = nullptr;
};

} // namespace penumbra
