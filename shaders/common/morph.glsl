// Morph targets (glTF 2.0, 3.7.2.2): position, normal and tangent displacements weighted per
// target. A primitive's displacements sit in one buffer, target t's attribute slot a of vertex v
// at (t * uMorphSlots + a) * uMorphVertexCount + v; the frame's weight buffer lists, per draw,
// only the targets whose weight is nonzero now or at the other velocity time:
// (target index, weight now, weight previous/shutter open, weight shutter close).
layout(std430, binding = BUFFER_MORPH_TARGETS) readonly buffer MorphDisplacements {
    vec4 morphDisplacements[];
};
layout(std430, binding = BUFFER_MORPH_WEIGHTS) readonly buffer MorphWeights {
    vec4 morphWeights[];
};
uniform int uMorphBase;  // this draw's first active target in morphWeights
uniform int uMorphCount; // active targets
uniform int uMorphVertexCount;
uniform ivec3 uMorphSlots; // slots per target, slot of NORMAL, slot of TANGENT (-1: none)

vec3 morphDisplacement(int target, int slot) {
    return morphDisplacements[(target * uMorphSlots.x + slot) * uMorphVertexCount + gl_VertexID]
        .xyz;
}

// Adds the weighted position displacements at the three times (x now, y previous, z close).
void morphPositions(inout vec3 now, inout vec3 previous, inout vec3 close) {
    for (int k = 0; k < uMorphCount; ++k) {
        vec4 entry = morphWeights[uMorphBase + k];
        vec3 d = morphDisplacement(int(entry.x), 0);
        now += entry.y * d;
        previous += entry.z * d;
        close += entry.w * d;
    }
}

// Adds the weighted displacements of attribute `slot` (NORMAL or TANGENT) now.
vec3 morphAttribute(vec3 value, int slot) {
    if (slot < 0)
        return value;
    for (int k = 0; k < uMorphCount; ++k) {
        vec4 entry = morphWeights[uMorphBase + k];
        value += entry.y * morphDisplacement(int(entry.x), slot);
    }
    return value;
}
