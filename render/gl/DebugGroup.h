#pragma once
// Scoped glPushDebugGroup/glPopDebugGroup, so passes show up by name in RenderDoc and apitrace.

#include <GL/glew.h>

namespace penumbra {

class DebugGroup {
public:
    explicit DebugGroup(const char* name) {
        glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name);
    }
    ~DebugGroup() { glPopDebugGroup(); }
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

} // namespace penumbra
