// Final image: exposure, tone mapping (TONE_MAPPING 0 clamp, 1 Reinhard, 2 ACES fit) and the
// sRGB transfer function, into an 8-bit target that is read back as PNG/JPEG pixels.
// MOTION_BLUR: the colour is motion-blurred on the way (common/motion_blur.glsl), which saves
// the blur's own full-screen pass and its HDR target.
#include "common/bindings.glsl"

#ifndef TONE_MAPPING
#define TONE_MAPPING 0
#endif

layout(location = 0) out vec4 outColor;

layout(binding = TEXTURE_POST_COLOR) uniform sampler2D uColor;
uniform float uExposure;

#ifdef MOTION_BLUR
#include "common/motion_blur.glsl"
#endif

vec3 toneMap(vec3 c) {
#if TONE_MAPPING == 1
    return c / (1.0 + c);
#elif TONE_MAPPING == 2
    // Narkowicz 2015, "ACES Filmic Tone Mapping Curve".
    return clamp((c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14), 0.0, 1.0);
#else
    return c;
#endif
}

vec3 encodeSrgb(vec3 linear) {
    linear = clamp(linear, 0.0, 1.0);
    return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055,
               step(vec3(0.0031308), linear));
}

void main() {
#ifdef MOTION_BLUR
    vec4 hdr = motionBlurred();
#else
    vec4 hdr = texelFetch(uColor, ivec2(gl_FragCoord.xy), 0);
#endif
    outColor = vec4(encodeSrgb(toneMap(max(hdr.rgb, 0.0) * uExposure)), clamp(hdr.a, 0.0, 1.0));
}
