// Shadow-map lookups with hardware depth comparison and percentage-closer filtering.
// PCF_MODE (a #define set by the renderer): 0 hardware 2x2 (one bilinear tap), 1/2/3 grids of
// 2x2 / 4x4 / 8x8 nearest taps one texel apart (offsets -0.5..0.5, -1.5..1.5, -3.5..3.5 texels,
// the source's 4/16/64), 4 a 16-tap Poisson disk rotated per pixel, 5 one nearest tap (as 0:
// the sampler's filter makes the difference).
// ADAPTIVE_PCF 1 (ShadowSettings::adaptivePcf): kernels larger than 2x2 first read their
// footprint's four corners and its centre; where those agree (fully lit or fully shadowed)
// that is the answer, elsewhere the full kernel runs. The rest of the kernel is a loop whose
// count is 0 there, not an if: llvmpipe runs both sides of an if for every pixel of its SIMD
// group, but leaves a loop as soon as every pixel of the group is done.

#ifndef PCF_MODE
#define PCF_MODE 2
#endif
#ifndef ADAPTIVE_PCF
#define ADAPTIVE_PCF 0
#endif

// SHADOW_MAPS_2D / SHADOW_CUBES (variant defines, render/passes/PhongVariant.h): how many 2D and
// cube maps the frame has; the sampler arrays hold exactly those, and none when 0.
// SHADOW_CUBE_ARRAY 1: the SHADOW_CUBES cubes are the layers of one cube-map array.
#ifndef SHADOW_MAPS_2D
#define SHADOW_MAPS_2D 0
#endif
#ifndef SHADOW_CUBES
#define SHADOW_CUBES 0
#endif

#if SHADOW_MAPS_2D > 0
layout(binding = TEXTURE_SHADOW_2D_FIRST) uniform sampler2DShadow uShadowMaps[SHADOW_MAPS_2D];
#endif
#ifndef SHADOW_CUBE_ARRAY
#define SHADOW_CUBE_ARRAY 0
#endif
#if SHADOW_CUBES > 0 && SHADOW_CUBE_ARRAY
// More than MAX_SHADOW_CUBES point shadows: one cube-map array, light i's cube at layer i.
layout(binding = TEXTURE_SHADOW_CUBE_FIRST) uniform samplerCubeArrayShadow uShadowCubeArray;
#elif SHADOW_CUBES > 0
layout(binding = TEXTURE_SHADOW_CUBE_FIRST) uniform samplerCubeShadow uShadowCubes[SHADOW_CUBES];
#endif
uniform float uPoissonRadius; // texels

const vec2 kPoisson[16] = vec2[](
    vec2(-0.94201624, -0.39906216), vec2(0.94558609, -0.76890725),
    vec2(-0.09418410, -0.92938870), vec2(0.34495938, 0.29387760),
    vec2(-0.91588581, 0.45771432), vec2(-0.81544232, -0.87912464),
    vec2(-0.38277543, 0.27676845), vec2(0.97484398, 0.75648379),
    vec2(0.44323325, -0.97511554), vec2(0.53742981, -0.47373420),
    vec2(-0.26496911, -0.41893023), vec2(0.79197514, 0.19090188),
    vec2(-0.24188840, 0.99706507), vec2(-0.81409955, 0.91437590),
    vec2(0.19984126, 0.78641367), vec2(0.14383161, -0.14100790));

// Interleaved gradient noise (Jimenez 2014): a per-pixel rotation that is stable per frame.
float pixelNoise() {
    return fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, 0.00583715))));
}

float gridRadius() {
#if PCF_MODE == 1
    return 0.5;
#elif PCF_MODE == 2
    return 1.5;
#else
    return 3.5;
#endif
}

#if ADAPTIVE_PCF
// Poisson taps whose directions are about 90 degrees apart, then the one nearest the centre:
// the footprint read first; the other eleven follow.
const int kPoissonOrder[16] = int[](0, 8, 7, 12, 15, 1, 2, 3, 4, 5, 6, 9, 10, 11, 13, 14);

// 0 where the `count` taps read so far (summing to `sum`) all agree, else `remaining`.
int remainingTaps(float sum, float count, int remaining) {
    return sum == 0.0 || sum == count ? 0 : remaining;
}
#endif

#if SHADOW_MAPS_2D > 0 || SHADOW_CUBES > 0
// One shadow lookup as the kernel sees it: shadowTap() reads the map at an offset given in
// texels, so pcfKernel() is written once for 2D maps and cube maps.
#define SHADOW_KIND_2D 0
#define SHADOW_KIND_CUBE 1
struct ShadowLookup {
    int kind; // SHADOW_KIND_*
    int slot; // 2D map or cube (with SHADOW_CUBE_ARRAY: the array's layer)
    // 2D: xy the map position, z the reference depth; cube: xyz the vector from the light to the
    // fragment, w the reference depth
    vec4 coord;
    vec2 texel; // 2D: one texel in map coordinates
    vec3 u, v;  // cube: one face texel along the kernel's x and y, across the lookup direction
};

// One depth comparison `offset` texels from the lookup's centre.
float shadowTap(ShadowLookup lookup, vec2 offset) {
#if SHADOW_MAPS_2D > 0
    if (lookup.kind == SHADOW_KIND_2D)
        return texture(uShadowMaps[lookup.slot],
                       vec3(lookup.coord.xy + offset * lookup.texel, lookup.coord.z));
#endif
#if SHADOW_CUBES > 0
    vec3 direction = lookup.coord.xyz + offset.x * lookup.u + offset.y * lookup.v;
#if SHADOW_CUBE_ARRAY
    return texture(uShadowCubeArray, vec4(direction, float(lookup.slot)), lookup.coord.w);
#else
    return texture(uShadowCubes[lookup.slot], vec4(direction, lookup.coord.w));
#endif
#endif
    return 1.0;
}

// The PCF_MODE kernel (with ADAPTIVE_PCF its early-out) over the lookup's taps.
float pcfKernel(ShadowLookup lookup) {
#if PCF_MODE == 0 || PCF_MODE == 5
    return shadowTap(lookup, vec2(0.0));
#elif PCF_MODE == 4
    float angle = 6.28318530718 * pixelNoise();
    mat2 rotation = mat2(cos(angle), sin(angle), -sin(angle), cos(angle));
    float sum = 0.0;
#if ADAPTIVE_PCF
    for (int i = 0; i < 5; ++i)
        sum += shadowTap(lookup, rotation * kPoisson[kPoissonOrder[i]] * uPoissonRadius);
    int taps = 5 + remainingTaps(sum, 5.0, 11);
    for (int i = 5; i < taps; ++i)
        sum += shadowTap(lookup, rotation * kPoisson[kPoissonOrder[i]] * uPoissonRadius);
    return sum / float(taps);
#else
    for (int i = 0; i < 16; ++i)
        sum += shadowTap(lookup, rotation * kPoisson[i] * uPoissonRadius);
    return sum / 16.0;
#endif
#else
    float r = gridRadius();
#if ADAPTIVE_PCF && PCF_MODE != 1
    float first = shadowTap(lookup, vec2(-r, -r)) + shadowTap(lookup, vec2(r, -r)) +
                  shadowTap(lookup, vec2(-r, r)) + shadowTap(lookup, vec2(r, r)) +
                  shadowTap(lookup, vec2(0.0));
    int side = int(2.0 * r + 1.0);
    int taps = remainingTaps(first, 5.0, side * side);
    if (taps == 0)
        return first / 5.0;
    float sum = 0.0;
    for (int i = 0; i < taps; ++i)
        sum += shadowTap(lookup, vec2(float(i % side), float(i / side)) - r);
    return sum / float(taps);
#else
    float sum = 0.0, count = 0.0;
    for (float y = -r; y <= r; y += 1.0) {
        for (float x = -r; x <= r; x += 1.0) {
            sum += shadowTap(lookup, vec2(x, y));
            count += 1.0;
        }
    }
    return sum / count;
#endif
#endif
}
#endif

#if SHADOW_MAPS_2D > 0
float shadow2D(int slot, vec3 coord) {
    // Outside the map: nothing was rendered there, so nothing casts a shadow.
    if (any(lessThan(coord.xy, vec2(0.0))) || any(greaterThan(coord.xy, vec2(1.0))))
        return 1.0;
    coord.z = min(coord.z, 1.0);
#if PCF_MODE == 0 || PCF_MODE == 5
    vec2 texel = vec2(0.0); // one tap: no offsets
#else
    vec2 texel = 1.0 / vec2(textureSize(uShadowMaps[slot], 0));
#endif
    return pcfKernel(ShadowLookup(SHADOW_KIND_2D, slot, vec4(coord, 0.0), texel, vec3(0.0),
                                  vec3(0.0)));
}
#endif

#if SHADOW_CUBES > 0
// `toFragment` is the vector from the light to the fragment (world axes), `reference` the
// depth to compare, in the cube faces' [0, 1] depth.
float shadowCube(int slot, vec3 toFragment, float reference) {
    reference = min(reference, 1.0);
#if PCF_MODE == 0 || PCF_MODE == 5
    vec3 u = vec3(0.0), v = vec3(0.0); // one tap: no offsets
#else
    // Offsets in the plane perpendicular to the lookup direction, one texel of the face apart.
#if SHADOW_CUBE_ARRAY
    float texel = 2.0 / float(textureSize(uShadowCubeArray, 0).x);
#else
    float texel = 2.0 / float(textureSize(uShadowCubes[slot], 0).x);
#endif
    vec3 axis = abs(toFragment.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0);
    vec3 u = normalize(cross(axis, toFragment));
    vec3 v = cross(normalize(toFragment), u);
    float major = max(max(abs(toFragment.x), abs(toFragment.y)), abs(toFragment.z));
    u *= texel * major;
    v *= texel * major;
#endif
    return pcfKernel(
        ShadowLookup(SHADOW_KIND_CUBE, slot, vec4(toFragment, reference), vec2(0.0), u, v));
}
#endif

// The [0, 1] depth a perspective shadow projection (near zn, far zf) stores for a point at view
// depth z, moved `bias` of the frustum's depth range towards the light. The constant bias is a
// fraction of (far - near) for every light type: for orthographic maps that is exactly a depth
// unit (the source's offset), for perspective ones it keeps the same world size at any distance.
float perspectiveReference(float z, float zn, float zf, float bias) {
    z = max(z - bias * (zf - zn), zn);
    float ndc = (zf + zn) / (zf - zn) - 2.0 * zf * zn / ((zf - zn) * z);
    return ndc * 0.5 + 0.5;
}

#if SHADOW_MAPS_2D > 0
// Per 2D map: x constant bias, y near, z far, w 1 for a perspective (spot) map, 0 for an
// orthographic one (ForwardPhongPass).
uniform vec4 uShadowDepth[SHADOW_MAPS_2D];

// 2D map `slot`'s factor at light-clip position `clip` (common/shadow_coords.glsl).
float shadowFromClip(int slot, vec4 clip) {
    if (clip.w <= 0.0)
        return 1.0;
    vec3 ndc = clip.xyz / clip.w;
    vec4 depth = uShadowDepth[slot];
    // Spot maps are perspective: clip.w is the view depth.
    float reference = depth.w == 0.0 ? ndc.z * 0.5 + 0.5 - depth.x
                                     : perspectiveReference(clip.w, depth.y, depth.z, depth.x);
    return shadow2D(slot, vec3(ndc.xy * 0.5 + 0.5, reference));
}
#endif

#if SHADOW_CUBES > 0
// Fraction of light `light` (a cube map) reaching a fragment at camera-relative `position` with
// unit normal `normal`.
float shadowFromCube(Light light, vec3 position, vec3 normal) {
    vec3 fromLight = position - light.position.xyz;
    // The normal offset, as for 2D maps (shadowMapClip()), along the normal the viewer sees.
    vec3 toFragment = fromLight + normal * light.shadowParams.y * length(fromLight);
    // A cube face's view depth is the distance along its major axis.
    float major = max(max(abs(toFragment.x), abs(toFragment.y)), abs(toFragment.z));
    return shadowCube(light.shadow.x, toFragment,
                      perspectiveReference(major, light.shadowParams.z, light.shadowParams.w,
                                           light.shadowParams.x));
}
#endif
