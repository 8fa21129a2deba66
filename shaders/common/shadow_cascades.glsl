// Cascaded shadow maps (SHADOW_CASCADES 2..4, render/core/ShadowCascades.h): light 0 is a
// directional light whose 2D map 0 is an atlas of one tile per cascade. phong.vert gives its
// light-view position (vShadowClip[0], no normal offset); here the cascade is picked by view
// depth, the position moved along the normal by that cascade's offset (its texels differ in
// size) and mapped into the cascade's tile. Needs common/shadow.glsl.

uniform vec4 uCascadeSplits;                     // far view depth of cascade c (last: max)
uniform vec4 uCascadeAtlas[SHADOW_CASCADES];     // light-view xy * xy + zw = atlas coordinates
uniform vec4 uCascadeNormalOffsets;              // world units, per cascade
uniform vec2 uCascadeDepth;                      // light-view z * x + y = the map's [0, 1] depth
uniform vec3 uCascadeViewForward;                // camera forward: view depth = dot(position, it)
uniform mat3 uCascadeLightRotation;              // world axes -> light-view axes

// The first cascade whose far split lies beyond `viewDepth`.
int cascadeIndex(float viewDepth) {
    vec4 passed = step(uCascadeSplits, vec4(viewDepth)); // 1 where the cascade ends before it
    return min(int(dot(passed, vec4(1.0))), SHADOW_CASCADES - 1);
}

// Light 0's factor at camera-relative `position` with light-view position `lightView` and the
// unit normal the viewer sees, `normal` (world axes).
float cascadedShadow(vec3 position, vec3 lightView, vec3 normal) {
    int c = cascadeIndex(dot(position, uCascadeViewForward));
    vec3 p = lightView + uCascadeLightRotation * normal * uCascadeNormalOffsets[c];
    vec4 atlas = uCascadeAtlas[c];
    float reference = p.z * uCascadeDepth.x + uCascadeDepth.y - uShadowDepth[0].x;
    return shadow2D(0, vec3(p.xy * atlas.xy + atlas.zw, reference));
}
