// From linear HDR colour to the 8-bit display value: exposure, tone mapping (TONE_MAPPING:
// clamp, Reinhard or the ACES fit, common/constants.glsl) and the sRGB transfer function. display.frag applies it to the
// HDR target; phong.frag's DISPLAY_OUTPUT variant at the end of the main pass, when a frame
// needs no HDR target (render/Renderer.cpp). DisplayPass::displayValue() is its C++ twin for
// the clear colour.
#include "common/constants.glsl"

#ifndef TONE_MAPPING
#define TONE_MAPPING TONE_MAPPING_CLAMP
#endif

uniform float uExposure;

vec3 toneMap(vec3 c) {
#if TONE_MAPPING == TONE_MAPPING_REINHARD
    return c / (1.0 + c);
#elif TONE_MAPPING == TONE_MAPPING_ACES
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

// The display value of a linear colour (alpha clamped to 0..1).
vec4 displayEncoded(vec4 hdr) {
    return vec4(encodeSrgb(toneMap(max(hdr.rgb, 0.0) * uExposure)), clamp(hdr.a, 0.0, 1.0));
}
