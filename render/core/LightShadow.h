#pragma once
// The shadow of one light as the shadow pass assigned it and the main pass reads it (through
// the light table's packing, LightTable.h). GL-free.

#include <glm/glm.hpp>

namespace penumbra {

struct LightShadow {
    int slot = -1; // index into the 2D or cube slots; -1: unshadowed
    bool cube = false;
    glm::mat4 matrix{1.0f};    // camera-relative world -> light clip (2D maps)
    float normalOffset = 0.0f; // world units (directional) or per unit distance (spot, point)
    float nearPlane = 0.0f, farPlane = 0.0f;
};

} // namespace penumbra
