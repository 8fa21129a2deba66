#pragma once
// Loads the OpenGL entry points through GLEW for the context current on this thread and checks
// that it is a 4.5 core context with every function the renderer calls.

#include <string>

namespace penumbra {

// Returns an empty string on success, otherwise what is missing, e.g.
// "no OpenGL 4.x context: install Mesa's EGL or a GPU driver (glewInit: Missing GL version)".
[[nodiscard]] std::string loadGlFunctions();

// "4.5 (Core Profile) Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)" for logs.
std::string glVersionDescription();

// GL_RENDERER of the current context ("llvmpipe (LLVM 15.0.6, 256 bits)"); "" without one.
std::string glRendererName();

} // namespace penumbra
