#pragma once
// A glTF skin (glTF 2.0, 3.7.3): the joint nodes and their inverse bind matrices. A skinned
// vertex's world position is sum_i w_i * world(joint_i) * inverseBind_i * p; the skinned mesh's
// own node transform takes no part (the spec says to ignore it).

#include "Ids.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace penumbra {

struct Skin {
    std::string name;
    std::vector<NodeId> joints;
    std::vector<glm::dmat4> inverseBindMatrices; // one per joint; identity when the file has none
    NodeId skeleton; // the file's hint of the common root (may be invalid)
};

// One JOINTS_n/WEIGHTS_n pair of one vertex: four indices into Skin::joints and their weights.
struct SkinInfluence {
    glm::uvec4 joints{0u};
    glm::vec4 weights{0.0f};
};

} // namespace penumbra
