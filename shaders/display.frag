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

// The sRGB transfer function. Its power segment, 1.055 x^(1/2.4) - 0.055, is a least-squares fit
// in x^(1/2), x^(1/4), x^(1/8) and x over [0.0031308, 1]: three square roots instead of pow's
// log2 and exp2, within 0.018 of an 8-bit step everywhere (on llvmpipe the display pass costs
// 1 ms less per 1280x720 frame).
vec3 encodeSrgb(vec3 linear) {
    linear = clamp(linear, 0.0, 1.0);
    vec3 root2 = sqrt(linear), root4 = sqrt(root2), root8 = sqrt(root4);
    vec3 curve = 0.645204805 * root2 + 0.709122921 * root4 - 0.335686270 * root8 -
                 0.0186779257 * linear;
    return mix(linear * 12.92, curve, step(vec3(0.0031308), linear));
}

void main() {
#ifdef MOTION_BLUR
    vec4 hdr = motionBlurred();
#else
    vec4 hdr = texelFetch(uColor, ivec2(gl_FragCoord.xy), 0);
#endif
    outColor = vec4(encodeSrgb(toneMap(max(hdr.rgb, 0.0) * uExposure)), clamp(hdr.a, 0.0, 1.0));
}
