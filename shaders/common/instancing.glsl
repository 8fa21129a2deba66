// EXT_mesh_gpu_instancing: uInstanceBase + gl_InstanceID picks the instance -> node matrix of
// the node being drawn. The mirroring instances (negative determinant) come last in the buffer
// and are drawn in a second run with the other winding (DeformationBuffers::draw).
layout(std430, binding = BUFFER_INSTANCES) readonly buffer InstanceMatrices {
    mat4 instanceMatrices[];
};
uniform int uInstanceBase;

mat4 instanceMatrix() {
    return instanceMatrices[uInstanceBase + gl_InstanceID];
}
