// Shadow pass: positions into the light's clip space; depth is all that is written.
#include "common/bindings.glsl"

layout(location = ATTRIBUTE_POSITION) in vec3 aPosition;

uniform mat4 uLightModelViewProjection;

void main() {
    gl_Position = uLightModelViewProjection * vec4(aPosition, 1.0);
}
