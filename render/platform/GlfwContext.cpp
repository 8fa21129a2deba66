#include "render/platform/GlfwContext.h"

#include <GLFW/glfw3.h>

namespace penumbra {

std::unique_ptr<GlfwContext> GlfwContext::tryCreate(const GlfwContextOptions& options,
                                                    std::string& error) {
    if (!glfwInit()) {
        const char* description = nullptr;
        glfwGetError(&description);
        error = std::string("GLFW: cannot initialise (") +
                (description ? description : "no display?") + ")";
        return nullptr;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
    GLFWwindow* window =
        glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
    if (!window) {
        const char* description = nullptr;
        glfwGetError(&description);
        error = std::string("no OpenGL 4.x context: GLFW could not create a 4.5 core window (") +
                (description ? description : "unknown reason") + ")";
        glfwTerminate();
        return nullptr;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(options.vsync ? 1 : 0);
    std::unique_ptr<GlfwContext> result(new GlfwContext());
    result->mWindow = window;
    return result;
}

GlfwContext::~GlfwContext() {
    if (mWindow) {
        glfwDestroyWindow(mWindow);
        glfwTerminate();
    }
}

bool GlfwContext::makeCurrent() {
    glfwMakeContextCurrent(mWindow);
    return true;
}

void GlfwContext::doneCurrent() {
    glfwMakeContextCurrent(nullptr);
}

void GlfwContext::swapBuffers() {
    glfwSwapBuffers(mWindow);
}

glm::ivec2 GlfwContext::framebufferSize() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(mWindow, &width, &height);
    return {width, height};
}

GlProc GlfwContext::getProcAddress(const char* name) const {
    return reinterpret_cast<GlProc>(glfwGetProcAddress(name));
}

} // namespace penumbra
