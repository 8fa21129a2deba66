#pragma once
// One entry of the main pass's light array, std430 layout; mirrors `struct Light` in
// shaders/common/lights.glsl field by field (the static_asserts guard the padding).

#include <glm/glm.hpp>

#include <cstddef>

namespace penumbra {

struct GpuLight {
    glm::vec4 position{0.0f};      // w = 0: unit direction towards the light; w = 1: position
    glm::vec4 spotDirection{0.0f}; // xyz: unit direction the light shines
    glm::vec4 ambient{0.0f};
    glm::vec4 diffuse{0.0f};
    glm::vec4 specular{0.0f};
    glm::vec4 cone{0.0f};           // cos inner, cos outer, range, type (0 dir, 1 point, 2 spot)
    glm::vec4 attenuation{0.0f};    // constant, linear, quadratic, unused
    glm::ivec4 shadow{-1, 0, 0, 0}; // shadow slot or -1, 1 when the slot is a cube map
    glm::vec4 shadowParams{0.0f};   // constant bias, normal offset, near, far
    glm::mat4 shadowMatrix{1.0f};   // camera-relative position -> light clip
};

static_assert(sizeof(GpuLight) == 9 * 16 + 64, "GpuLight must match the std430 layout");
static_assert(offsetof(GpuLight, shadowMatrix) == 144, "GpuLight must match the std430 layout");

} // namespace penumbra
