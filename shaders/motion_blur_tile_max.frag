// Motion-blur tile classification, one fragment per screen tile of uTileSize x uTileSize
// pixels: the longest blur (pixels, before the max-blur clamp, the length motion_blur.frag
// tests against half a pixel) of any pixel in the tile. Object velocities only.
#include "common/bindings.glsl"

layout(binding = TEXTURE_POST_VELOCITY) uniform sampler2D uVelocity;

uniform int uTileSize;
uniform float uShutter;

layout(location = 0) out float outLongestBlur;

void main() {
    ivec2 size = textureSize(uVelocity, 0);
    ivec2 first = ivec2(gl_FragCoord.xy) * uTileSize;
    ivec2 last = min(first + uTileSize, size);
    float longest = 0.0;
    for (int y = first.y; y < last.y; ++y) {
        for (int x = first.x; x < last.x; ++x) {
            // The same expression as motion_blur.frag, so the two agree on every pixel.
            vec2 blur = texelFetch(uVelocity, ivec2(x, y), 0).xy * uShutter * vec2(size);
            longest = max(longest, length(blur));
        }
    }
    outLongestBlur = longest;
}
