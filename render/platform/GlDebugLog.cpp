#include "render/platform/GlDebugLog.h"

#include <GL/glew.h>

#include <cstdio>

namespace penumbra {

namespace {

const char* typeName(GLenum type) {
    switch (type) {
    case GL_DEBUG_TYPE_ERROR:
        return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR:
        return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR:
        return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY:
        return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE:
        return "performance";
    default:
        return "other";
    }
}

void GLAPIENTRY printMessage(GLenum, GLenum type, GLuint id, GLenum severity, GLsizei,
                             const GLchar* message, const void*) {
    if (severity == GL_DEBUG_SEVERITY_NOTIFICATION || severity == GL_DEBUG_SEVERITY_LOW)
        return;
    std::fprintf(stderr, "gl %s (%u): %s\n", typeName(type), id, message);
}

} // namespace

void enableGlDebugLog() {
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous: the message arrives inside the call that caused it (a debugger breakpoint in
    // printMessage shows the culprit).
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(printMessage, nullptr);
}

} // namespace penumbra
