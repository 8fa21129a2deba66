// One set of screen tiles, moving or still: instance i draws screen tile i (row-major) as two
// triangles, or collapses to a point outside the view when it is not of the set. A tile moves
// when its longest blur (motion_blur_tile_max.frag) reaches half a pixel. The blur draws the
// moving tiles; still ones get the unblurred colour (a copy, or the plain display program).
#include "common/bindings.glsl"

layout(binding = TEXTURE_POST_TILES) uniform sampler2D uTileLongestBlur;

uniform int uTileColumns;
uniform int uTileSize;
uniform vec2 uImageSize; // pixels
uniform bool uMovingTiles; // the set drawn: true the moving tiles, false the still ones

out vec2 vTexcoord;

const ivec2 kCorners[6] =
    ivec2[](ivec2(0, 0), ivec2(1, 0), ivec2(0, 1), ivec2(0, 1), ivec2(1, 0), ivec2(1, 1));

void main() {
    ivec2 tile = ivec2(gl_InstanceID % uTileColumns, gl_InstanceID / uTileColumns);
    vec2 corner = min(vec2((tile + kCorners[gl_VertexID]) * uTileSize), uImageSize);
    vTexcoord = corner / uImageSize;
    // motion_blur.frag returns the pixel itself below 0.5 pixels; the margin keeps a tile whose
    // longest blur rounds differently here on the blurred side.
    bool moving = !(texelFetch(uTileLongestBlur, tile, 0).r < 0.49);
    gl_Position = moving == uMovingTiles ? vec4(vTexcoord * 2.0 - 1.0, 0.0, 1.0) : vec4(2.0, 2.0, 0.0, 1.0);
}
