// Final image: exposure, tone mapping and the sRGB transfer function (common/
// display_encoding.glsl), into an 8-bit target that is read back as PNG/JPEG pixels.
// MOTION_BLUR: the colour is motion-blurred on the way (common/motion_blur.glsl), which saves
// the blur's own full-screen pass and its HDR target.
#include "common/bindings.glsl"
#include "common/display_encoding.glsl"

layout(location = 0) out vec4 outColor;

layout(binding = TEXTURE_POST_COLOR) uniform sampler2D uColor;

#ifdef MOTION_BLUR
#include "common/motion_blur.glsl"
#endif

void main() {
#ifdef MOTION_BLUR
    vec4 hdr = motionBlurred();
#else
    vec4 hdr = texelFetch(uColor, ivec2(gl_FragCoord.xy), 0);
#endif
    outColor = displayEncoded(hdr);
}
