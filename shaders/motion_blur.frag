// Motion blur as its own pass: the blurred HDR colour (common/motion_blur.glsl), for callers
// that read it back (Renderer::readHdr(), EXR files).
#include "common/bindings.glsl"

layout(location = 0) out vec4 outColor;

layout(binding = TEXTURE_POST_COLOR) uniform sampler2D uColor;

#include "common/motion_blur.glsl"

void main() {
    outColor = motionBlurred();
}
