#pragma once
// One node of the hierarchy. Its local transform is either TRS or a matrix, as in glTF; only TRS
// nodes can be animated (the glTF spec forbids animating matrix nodes).

#include "Ids.h"
#include "Transform.h"

#include <glm/glm.hpp>

#include <optional>
#include <string>
#include <vector>

namespace penumbra {

struct Node {
    std::string name;
    NodeId parent;
    std::vector<NodeId> children;

    Transform trs;
    std::optional<glm::dmat4> matrix; // set when the file gave a matrix instead of TRS

    MeshId mesh;
    CameraId camera;
    LightId light;
    SkinId skin;                // with a mesh: the mesh is skinned (its node transform is unused)
    std::vector<float> weights; // morph target weights (the mesh's unless the node has its own)
    // EXT_mesh_gpu_instancing: the mesh is drawn once per matrix (instance -> node space).
    std::vector<glm::dmat4> instances;

    glm::dmat4 localMatrix() const { return matrix ? *matrix : trs.toMatrix(); }
};

} // namespace penumbra
