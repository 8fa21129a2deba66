// EXT_mesh_gpu_instancing: one draw per primitive, gl_InstanceID picks the instance -> node
// matrix of the node being drawn.
layout(std430, binding = BUFFER_INSTANCES) readonly buffer InstanceMatrices {
    mat4 instanceMatrices[];
};
