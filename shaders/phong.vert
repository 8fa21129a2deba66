// Main pass vertex stage: camera-relative world position and normal for per-fragment Phong,
// and this frame's and last frame's clip positions for the velocity target. Variant defines
// (render/passes/PhongVariant.h): NORMAL_MAP and CLEARCOAT_NORMAL_MAP pass the tangent, VERTEX_COLORS the colour,
// SHUTTER_VELOCITY the shutter's close-time clip position; MORPH_TARGETS, SKINNING and
// INSTANCING deform the vertex (morph, then skin, then the instance matrix) at every time the
// velocity needs.
// The tangent goes to the fragment shader for the base's or the clearcoat's normal map.
#if defined(NORMAL_MAP) || defined(CLEARCOAT_NORMAL_MAP)
#define TANGENT_FRAME
#endif
#include "common/bindings.glsl"
#include "common/lights.glsl"
#include "common/shadow_coords.glsl"
#if defined(SKINNING) || defined(INSTANCING)
#include "common/deform_normal.glsl"
#endif
#ifdef SKINNING
#include "common/skinning.glsl"
#endif
#ifdef MORPH_TARGETS
#include "common/morph.glsl"
#endif
#ifdef INSTANCING
#include "common/instancing.glsl"
#endif

layout(location = ATTRIBUTE_POSITION) in vec3 aPosition;
layout(location = ATTRIBUTE_NORMAL) in vec3 aNormal;
layout(location = ATTRIBUTE_TEXCOORD0) in vec2 aTexcoord0;
layout(location = ATTRIBUTE_TEXCOORD1) in vec2 aTexcoord1;
#ifdef TANGENT_FRAME
layout(location = ATTRIBUTE_TANGENT) in vec4 aTangent;
out vec4 vTangent;
#endif
#ifdef VERTEX_COLORS
layout(location = ATTRIBUTE_COLOR) in vec4 aColor;
out vec4 vColor;
#endif

uniform mat4 uModel;        // model -> camera-relative world
uniform mat3 uNormalMatrix; // inverse transpose of uModel's 3x3
uniform mat4 uViewProjection;
uniform mat4 uPreviousModelViewProjection; // last frame's model, view and projection
#ifdef SHUTTER_VELOCITY
// Velocity source `shutter`: uPreviousModelViewProjection holds the shutter's open time, this
// its close time (render/core/ShutterMotion.h).
uniform mat4 uCloseModelViewProjection;
out vec4 vCloseClip;
#endif

out vec3 vPosition;
out vec3 vNormal;
out vec2 vTexcoord0;
out vec2 vTexcoord1;
out vec4 vClip;
out vec4 vPreviousClip;
#if SHADOW_MAPS_2D > 0
// Light i's 2D map lookup position with the normal offset for the front face; double-sided
// surfaces' back faces subtract twice the offset (their normal points the other way).
out vec4 vShadowClip[SHADOW_MAPS_2D];
#ifdef DOUBLE_SIDED
out vec4 vShadowOffset[SHADOW_MAPS_2D];
#endif
#endif

void main() {
    // The model-space vertex now and at the velocity's other time(s); deformed variants change
    // them below, the rest draw the attributes as they are.
    vec4 position = vec4(aPosition, 1.0);
    vec4 previousPosition = position;
    vec4 closePosition = position;
    vec3 modelNormal = aNormal;
    mat3 normalMatrix = uNormalMatrix;
#ifdef TANGENT_FRAME
    vec3 tangent = aTangent.xyz;
#endif
#ifdef MORPH_TARGETS
    morphPositions(position.xyz, previousPosition.xyz, closePosition.xyz);
    modelNormal = morphAttribute(modelNormal, uMorphSlots.y);
#ifdef TANGENT_FRAME
    tangent = morphAttribute(tangent, uMorphSlots.z);
#endif
#endif
#ifdef SKINNING
    mat4 skin = skinMatrix(0);
    position = skin * position;
    previousPosition = skinMatrix(1) * previousPosition;
#ifdef SHUTTER_VELOCITY
    closePosition = skinMatrix(2) * closePosition;
#endif
    modelNormal = cofactorNormalMatrix(mat3(skin)) * modelNormal;
#ifdef TANGENT_FRAME
    tangent = mat3(skin) * tangent;
#endif
#endif
#ifdef INSTANCING
    mat4 instance = instanceMatrix();
    position = instance * position;
    previousPosition = instance * previousPosition;
    closePosition = instance * closePosition;
    normalMatrix = normalMatrix * cofactorNormalMatrix(mat3(instance));
#ifdef TANGENT_FRAME
    tangent = mat3(instance) * tangent;
#endif
#endif
    vec4 world = uModel * position;
    vPosition = world.xyz;
    vNormal = normalMatrix * modelNormal;
#ifdef TANGENT_FRAME
    vTangent = vec4(mat3(uModel) * tangent, aTangent.w);
#endif
#ifdef VERTEX_COLORS
    vColor = aColor;
#endif
    vTexcoord0 = aTexcoord0;
    vTexcoord1 = aTexcoord1;
    vClip = uViewProjection * world;
    vPreviousClip = uPreviousModelViewProjection * previousPosition;
#ifdef SHUTTER_VELOCITY
    vCloseClip = uCloseModelViewProjection * closePosition;
#endif
#if SHADOW_MAPS_2D > 0
    // A zero, NaN or infinite normal in the data: no normal offset.
    bool usable = dot(vNormal, vNormal) > 1e-30 && !any(isinf(vNormal));
    vec3 normal = usable ? normalize(vNormal) : vec3(0.0);
    for (int i = 0; i < SHADOW_MAPS_2D; ++i) {
        vec4 offset = shadowMapOffset(lights[i], world.xyz, normal);
        vShadowClip[i] = shadowMapClip(lights[i], world.xyz) + offset;
#ifdef DOUBLE_SIDED
        vShadowOffset[i] = offset;
#endif
    }
#endif
    gl_Position = vClip;
}
