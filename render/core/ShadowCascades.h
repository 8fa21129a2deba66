#pragma once
// Cascaded shadow maps for a directional light (ShadowSettings::cascades > 1): the camera's
// visible depth range is cut into slices (Zhang et al.'s practical split scheme), and each slice
// gets its own orthographic map, a tile of one depth atlas. Near slices are short, so their
// texels are small where the viewer looks closely. Pure math (no GL), tested on the CPU.
//
// Each cascade's square covers the bounding sphere of its slice, so its size does not change
// when the camera turns, and its origin is snapped to whole texels in a light view without
// translation, so the texel grid stays fixed in the world when the camera moves: shadow edges
// neither shimmer nor crawl. Depth covers every caster, as the single map's does.

#include "render/core/ShadowFrustum.h"

#include <glm/glm.hpp>

#include <array>

namespace penumbra {

inline constexpr int kMaxShadowCascades = 4;

// The practical split scheme: the view depth where cascade i (of `count`) ends,
//   lambda * near * (far / near)^(i / count) + (1 - lambda) * (near + (far - near) * i / count),
// for i = 0..count (splits[0] = near, splits[count] = far, entries past count = far).
// lambda 1: logarithmic (constant texel size relative to depth), 0: uniform. The logarithmic
// term starts at max(near, far * 1e-6), so a near plane at 0 (orthographic) stays finite.
std::array<double, kMaxShadowCascades + 1> cascadeSplits(double nearDistance, double farDistance,
                                                         int count, double lambda);

struct BoundingSphere {
    glm::dvec3 centre{0.0};
    double radius = 0.0;
};

// The smallest sphere centred on the camera's view axis that holds the frustum slice
// [nearDistance, farDistance] (view depths) of `projection` (perspective or orthographic):
// its radius depends on the projection and the depths only, not on where the camera looks.
BoundingSphere frustumSliceSphere(const glm::dmat4& cameraWorld, const glm::dmat4& projection,
                                  double nearDistance, double farDistance);

// Where a cascade's map sits in the atlas: tile (column, row) of a grid of columns x rows
// tiles, each `tileSize` texels square. Cascade c is tile (c % 2, c / 2).
struct CascadeTile {
    int column = 0, row = 0;
    int columns = 1, rows = 1;
};
CascadeTile cascadeTile(int cascade, int count);

// One cascade's light-space square: light view (rotation only, the same for every cascade) and
// an orthographic projection whose x/y window is `side` world units from `origin`.
struct ShadowCascade {
    ShadowProjection projection; // world -> this cascade's clip space
    double nearDepth = 0.0;      // view depth where the cascade starts
    double farDepth = 0.0;       // and where it ends
    glm::dvec2 origin{0.0};      // light view x/y of the square's lower corner
    double side = 0.0;           // world units across the square
    BoundingSphere slice;        // the slice's sphere the square holds
};

// The cascades of a directional light shining along `direction` (unit, the way the light
// travels) over casters `casterBounds` (world), for a camera at `cameraWorld` with `projection`
// and visible depths [nearDistance, farDistance]. `mapSize` texels per tile; the square holds its
// slice's sphere plus `marginTexels` texels on every side, so a filter tap and the normal offset
// of any point in the slice stay inside the tile. An empty caster box gives cascades with an
// identity projection (nothing to render).
struct ShadowCascades {
    int count = 0;
    std::array<double, kMaxShadowCascades + 1> splits{};
    std::array<ShadowCascade, kMaxShadowCascades> cascades{};
};
ShadowCascades fitShadowCascades(const glm::dvec3& direction, const Aabb& casterBounds,
                                 const glm::dmat4& cameraWorld, const glm::dmat4& projection,
                                 double nearDistance, double farDistance, int count, double lambda,
                                 int mapSize, int marginTexels);

// What the main pass's shaders/common/shadow_cascades.glsl reads (float, as uploaded): per
// cascade the affine map from light-view x/y to atlas texture coordinates and the world size of
// its normal offset; the light-view z to [0, 1] depth map they share; the split depths.
struct CascadeLookup {
    int count = 0;                                   // 0: no cascaded light this frame
    glm::vec4 splits{0.0f};                          // far view depth of cascade c; unused: max
    std::array<glm::vec4, kMaxShadowCascades> atlas; // xy scale, zw offset: view x/y -> atlas uv
    glm::vec4 normalOffsets{0.0f};                   // world units, per cascade
    glm::vec2 depth{0.0f};                           // light-view z * x + y = [0, 1] depth
    glm::vec3 viewForward{0.0f};                     // unit camera forward: view depth = dot
    glm::mat3 lightRotation{1.0f};                   // world axes -> light-view axes
};
// `texelOffset` is the normal offset in texels (ShadowSettings::normalOffset times the filter's
// reach), `cameraForward` the camera's unit view direction in world space.
CascadeLookup cascadeLookup(const ShadowCascades& cascades, double texelOffset,
                            const glm::dvec3& cameraForward);

} // namespace penumbra
