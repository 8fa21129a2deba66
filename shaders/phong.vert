// Main pass vertex stage: camera-relative world position and normal for per-fragment Phong,
// and this frame's and last frame's clip positions for the velocity target.
#include "common/bindings.glsl"

#ifndef SHUTTER_VELOCITY
#define SHUTTER_VELOCITY 0
#endif

layout(location = ATTRIBUTE_POSITION) in vec3 aPosition;
layout(location = ATTRIBUTE_NORMAL) in vec3 aNormal;
layout(location = ATTRIBUTE_TANGENT) in vec4 aTangent;
layout(location = ATTRIBUTE_TEXCOORD0) in vec2 aTexcoord0;
layout(location = ATTRIBUTE_TEXCOORD1) in vec2 aTexcoord1;
layout(location = ATTRIBUTE_COLOR) in vec4 aColor;

uniform mat4 uModel;        // model -> camera-relative world
uniform mat3 uNormalMatrix; // inverse transpose of uModel's 3x3
uniform mat4 uViewProjection;
uniform mat4 uPreviousModelViewProjection; // last frame's model, view and projection
#if SHUTTER_VELOCITY
// Velocity source `shutter`: uPreviousModelViewProjection holds the shutter's open time, this
// its close time (render/core/ShutterMotion.h).
uniform mat4 uCloseModelViewProjection;
out vec4 vCloseClip;
#endif
uniform bool uHasTangents;
uniform bool uHasColors;

out vec3 vPosition;
out vec3 vNormal;
out vec4 vTangent;
out vec2 vTexcoord0;
out vec2 vTexcoord1;
out vec4 vColor;
out vec4 vClip;
out vec4 vPreviousClip;

void main() {
    vec4 world = uModel * vec4(aPosition, 1.0);
    vPosition = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vTangent = uHasTangents ? vec4(mat3(uModel) * aTangent.xyz, aTangent.w) : vec4(0.0);
    vTexcoord0 = aTexcoord0;
    vTexcoord1 = aTexcoord1;
    vColor = uHasColors ? aColor : vec4(1.0);
    vClip = uViewProjection * world;
    vPreviousClip = uPreviousModelViewProjection * vec4(aPosition, 1.0);
#if SHUTTER_VELOCITY
    vCloseClip = uCloseModelViewProjection * vec4(aPosition, 1.0);
#endif
    gl_Position = vClip;
}
