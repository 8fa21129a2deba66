// Shadow pass: positions into the light's clip space; depth is all that is written. The
// ALPHA_TEST variant also passes what the cut-out test needs (base colour uv, vertex alpha);
// MORPH_TARGETS, SKINNING and INSTANCING deform the vertex as phong.vert does, so the shadow
// follows the pose.
#include "common/bindings.glsl"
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

uniform mat4 uLightModelViewProjection;

#ifdef ALPHA_TEST
layout(location = ATTRIBUTE_TEXCOORD0) in vec2 aTexcoord0;
layout(location = ATTRIBUTE_TEXCOORD1) in vec2 aTexcoord1;
layout(location = ATTRIBUTE_COLOR) in vec4 aColor;
uniform bool uHasColors;
uniform int uBaseColorTexcoord;
uniform mat3 uBaseColorTransform;
out vec2 vTexcoord;
out float vAlpha;
#endif

void main() {
#ifdef ALPHA_TEST
    vec2 uv = uBaseColorTexcoord == 1 ? aTexcoord1 : aTexcoord0;
    vTexcoord = (uBaseColorTransform * vec3(uv, 1.0)).xy;
    vAlpha = uHasColors ? aColor.a : 1.0;
#endif
    vec4 position = vec4(aPosition, 1.0);
#ifdef MORPH_TARGETS
    vec3 unusedPrevious = position.xyz, unusedClose = position.xyz;
    morphPositions(position.xyz, unusedPrevious, unusedClose);
#endif
#ifdef SKINNING
    position = skinMatrix(0) * position;
#endif
#ifdef INSTANCING
    position = instanceMatrix() * position;
#endif
    gl_Position = uLightModelViewProjection * position;
}
