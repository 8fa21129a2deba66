// Motion blur, digest eq. 3.0-3.4: the average of n colour samples along the pixel's velocity,
// centred on the pixel. Shared by motion_blur.frag (the blur as its own pass, into an HDR
// target) and display.frag's MOTION_BLUR variant (the blur gathered on the way to the display
// target, one full-screen pass fewer); both give the same value per pixel.
// VELOCITY_SOURCE VELOCITY_FROM_TARGET reads the main pass's velocity target (object and camera
// motion); VELOCITY_FROM_DEPTH reconstructs it from depth and the camera matrices (camera motion
// only). NEAREST_TAPS 1: each
// tap reads the nearest texel instead of a bilinear sample (MotionBlurSettings::bilinearTaps).
// The includer declares `uColor`, the main pass's colour.

#include "common/constants.glsl"

#ifndef VELOCITY_SOURCE
#define VELOCITY_SOURCE VELOCITY_FROM_TARGET
#endif
#ifndef NEAREST_TAPS
#define NEAREST_TAPS 0
#endif

#if VELOCITY_SOURCE == VELOCITY_FROM_TARGET
layout(binding = TEXTURE_POST_VELOCITY) uniform sampler2D uVelocity;
#else
layout(binding = TEXTURE_POST_DEPTH) uniform sampler2D uDepth;
// Current NDC -> previous NDC: M_prev * M^-1 of eq. 3.1-3.2, multiplied once on the CPU in
// double precision (the camera-relative inverse alone loses the far plane in float).
uniform mat4 uReprojection;
uniform bool uReversedZ; // depth is already NDC z (0..1, glClipControl zero-to-one)
#endif

uniform int uSamples;          // n, 1..64
uniform float uShutter;        // fraction of the frame interval
uniform float uMaxBlurPixels;  // clamp on the blur length
uniform float uTapsPerPixel;   // > 0: clamp(ceil(length * this) + 1, 2, n) taps; 0: always n

// The blurred colour of the pixel under gl_FragCoord.
vec4 motionBlurred() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 center = texelFetch(uColor, pixel, 0);
    vec2 size = vec2(textureSize(uColor, 0));
    // The pixel centre from gl_FragCoord, not an interpolated varying: the same value whether
    // the pass draws one full-screen triangle or one quad per moving tile.
    vec2 uv = gl_FragCoord.xy / size;
#if VELOCITY_SOURCE == VELOCITY_FROM_TARGET
    vec2 velocity = texelFetch(uVelocity, pixel, 0).xy;
#else
    float depth = texelFetch(uDepth, pixel, 0).r;
    // GL's texture origin is bottom-left, so y needs no flip (the source's (1 - y) is D3D's).
    vec4 H = vec4(uv * 2.0 - 1.0, uReversedZ ? depth : depth * 2.0 - 1.0, 1.0); // eq. 3.0
    vec4 previous = uReprojection * H;                                  // eq. 3.1, 3.2
    vec2 velocity = (H.xy - previous.xy / previous.w) * 0.5;             // eq. 3.3
#endif
    vec2 blur = velocity * uShutter * size; // in pixels
    float len = length(blur);
    // Below half a pixel every tap lands on this pixel: return it untouched, so still pixels
    // equal the unblurred image exactly.
    // Not finite (a point at infinity or behind the previous camera): no usable velocity.
    if (!(len >= 0.5) || isinf(len) || uSamples <= 1)
        return center;
    if (len > uMaxBlurPixels)
        blur *= uMaxBlurPixels / len;
    // Short blurs need fewer taps for the same spacing along the blur; at least two, so that a
    // blur of half a pixel or more is never a single tap on the pixel itself.
    int samples = uSamples;
    if (uTapsPerPixel > 0.0)
        samples = clamp(int(ceil(min(len, uMaxBlurPixels) * uTapsPerPixel)) + 1, 2, uSamples);
    vec2 step = blur / size;
    vec4 sum = vec4(0.0);
    for (int i = 0; i < samples; ++i) {
        float t = (float(i) + 0.5) / float(samples) - 0.5; // -0.5..0.5: centred
#if NEAREST_TAPS
        sum += texelFetch(uColor, ivec2((uv + step * t) * size), 0); // eq. 3.4
#else
        sum += textureLod(uColor, uv + step * t, 0.0); // eq. 3.4
#endif
    }
    return sum / float(samples);
}
