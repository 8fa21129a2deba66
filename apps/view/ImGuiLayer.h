#pragma once
// Dear ImGui's context and its GLFW + OpenGL 3 backends for one window, created and destroyed
// together. Create it after the window's own GLFW callbacks are set: the backend chains to them.

struct GLFWwindow;

namespace penumbra {

class ImGuiLayer {
public:
    explicit ImGuiLayer(GLFWwindow* window);
    ~ImGuiLayer();
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;

    void beginFrame();
    void endFrame(); // draws the panel into the bound (default) framebuffer

    // Whether ImGui uses the mouse / keyboard now (the camera then leaves them alone).
    bool wantsMouse() const;
    bool wantsKeyboard() const;
};

} // namespace penumbra
