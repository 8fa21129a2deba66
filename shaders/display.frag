// Final image: exposure, tone mapping and the sRGB transfer function (common/
// display_encoding.glsl), into an 8-bit target that is read back as PNG/JPEG pixels.
// MOTION_BLUR: the colour is motion-blurred on the way (common/motion_blur.glsl), which saves
// the blur's own full-screen pass and its HDR target. BLURRED_COLOR_OUTPUT (with MOTION_BLUR):
// the blurred HDR colour goes to a second target too, the value motion_blur.frag stores
// (RenderSettings::keepHdr, for Renderer::readHdr()).
#include "common/bindings.glsl"
#include "common/display_encoding.glsl"

layout(location = 0) out vec4 outColor;
#ifdef BLURRED_COLOR_OUTPUT
layout(location = 1) out vec4 outBlurredColor;
#endif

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
#ifdef BLURRED_COLOR_OUTPUT
    outBlurredColor = hdr;
#endif
    outColor = displayEncoded(hdr);
}
