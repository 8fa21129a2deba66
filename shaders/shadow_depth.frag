// Shadow pass: depth only (the depth test and polygon offset do the work). ALPHA_TEST: alpha
// MASK materials (and BLEND ones, at a cutoff of 0.5) cast only where they are opaque enough.
#include "common/bindings.glsl"

#ifdef ALPHA_TEST
in vec2 vTexcoord;
in float vAlpha;
uniform float uBaseAlpha; // base colour factor alpha
uniform bool uHasBaseColorTexture;
uniform float uAlphaCutoff;
layout(binding = TEXTURE_BASE_COLOR) uniform sampler2D uBaseColorTexture;
#endif

void main() {
#ifdef ALPHA_TEST
    float alpha = uBaseAlpha * vAlpha;
    if (uHasBaseColorTexture)
        alpha *= texture(uBaseColorTexture, vTexcoord).a;
    if (alpha < uAlphaCutoff)
        discard;
#endif
}
