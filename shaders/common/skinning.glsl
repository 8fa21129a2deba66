// Skinning (glTF 2.0, 3.7.3): a vertex moves by the weighted sum of its joints' matrices. The
// joint matrices of every skinned draw of the frame sit in one buffer, each draw's current ones
// at uJointBase, the previous frame's (or the shutter's open time) after them and the shutter's
// close time after those; they map bind-space positions to the draw's anchor frame
// (render/DeformationBuffers.h), so float precision holds far from the origin.
layout(std430, binding = BUFFER_JOINTS) readonly buffer JointMatrices {
    mat4 jointMatrices[];
};
struct SkinInfluence {
    uvec4 joints;
    vec4 weights;
};
// uInfluenceSets JOINTS_n/WEIGHTS_n pairs per vertex, vertex-major; indexed by gl_VertexID.
layout(std430, binding = BUFFER_SKIN_INFLUENCES) readonly buffer SkinInfluences {
    SkinInfluence influences[];
};
uniform int uJointBase;
uniform int uJointCount;
uniform int uInfluenceSets;

// The vertex's skinning matrix at `time` 0 (now), 1 (previous frame or shutter open) or 2
// (shutter close).
mat4 skinMatrix(int time) {
    int base = uJointBase + time * uJointCount;
    mat4 m = mat4(0.0);
    for (int s = 0; s < uInfluenceSets; ++s) {
        SkinInfluence influence = influences[gl_VertexID * uInfluenceSets + s];
        m += influence.weights.x * jointMatrices[base + int(influence.joints.x)];
        m += influence.weights.y * jointMatrices[base + int(influence.joints.y)];
        m += influence.weights.z * jointMatrices[base + int(influence.joints.z)];
        m += influence.weights.w * jointMatrices[base + int(influence.joints.w)];
    }
    return m;
}
