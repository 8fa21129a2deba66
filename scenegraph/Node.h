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
    std::vector<float> weights; // morph target weights (parsed and animated, not yet drawn)

    glm::dmat4 localMatrix() const { return matrix ? *matrix : trs.toMatrix(); }
};

} // namespace penumbra
