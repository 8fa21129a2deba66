#include "SkinImport.h"

#include "GltfConstants.h"
#include "LoadError.h"

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

using gltf::ComponentType;

std::string nodeCountText(size_t nodeCount) {
    return " does not exist (" + std::to_string(nodeCount) + " nodes)";
}

} // namespace

std::vector<Skin> importSkins(const tinygltf::Model& model, const AccessorReader& accessors,
                              size_t nodeCount) {
    std::vector<Skin> skins;
    for (size_t s = 0; s < model.skins.size(); ++s) {
        const tinygltf::Skin& src = model.skins[s];
        const std::string where = "skin " + std::to_string(s);
        Skin skin;
        skin.name = src.name;
        if (src.joints.empty())
            throw LoadError(where + ": has no joints");
        for (size_t j = 0; j < src.joints.size(); ++j) {
            const int joint = src.joints[j];
            if (joint < 0 || size_t(joint) >= nodeCount)
                throw LoadError(where + ": joint " + std::to_string(j) + " is node " +
                                std::to_string(joint) + ", which" + nodeCountText(nodeCount));
            skin.joints.push_back(NodeId{uint32_t(joint)});
        }
        if (src.skeleton >= 0) {
            if (size_t(src.skeleton) >= nodeCount)
                throw LoadError(where + ": skeleton node " + std::to_string(src.skeleton) +
                                nodeCountText(nodeCount));
            skin.skeleton = NodeId{uint32_t(src.skeleton)};
        }
        skin.inverseBindMatrices.assign(skin.joints.size(), glm::dmat4(1.0));
        if (src.inverseBindMatrices >= 0) {
            const std::string w = where + " inverseBindMatrices";
            const std::vector<float> flat = accessors.readFloats(src.inverseBindMatrices, 16, w);
            if (flat.size() != skin.joints.size() * 16)
                throw LoadError(w + ": " + std::to_string(flat.size() / 16) + " matrices for " +
                                std::to_string(skin.joints.size()) + " joints");
            for (size_t j = 0; j < skin.joints.size(); ++j) {
                glm::dmat4& m = skin.inverseBindMatrices[j];
                for (int c = 0; c < 16; ++c) {
                    const float v = flat[j * 16 + size_t(c)];
                    if (!std::isfinite(v))
                        throw LoadError(w + ": matrix " + std::to_string(j) +
                                        " has a non-finite value");
                    m[c / 4][c % 4] = double(v);
                }
            }
        }
        skins.push_back(std::move(skin));
    }
    return skins;
}

void importSkinAttributes(const tinygltf::Model& model, const tinygltf::Primitive& src,
                          const AccessorReader& accessors, Primitive& p, const std::string& where) {
    uint32_t sets = 0;
    while (src.attributes.count("JOINTS_" + std::to_string(sets)) ||
           src.attributes.count("WEIGHTS_" + std::to_string(sets)))
        ++sets;
    if (sets == 0)
        return;
    const size_t n = p.positions.size();
    p.influenceSets = sets;
    p.influences.assign(n * sets, SkinInfluence{});
    for (uint32_t s = 0; s < sets; ++s) {
        const std::string jointsName = "JOINTS_" + std::to_string(s);
        const std::string weightsName = "WEIGHTS_" + std::to_string(s);
        const auto joints = src.attributes.find(jointsName);
        const auto weights = src.attributes.find(weightsName);
        if (joints == src.attributes.end())
            throw LoadError(where + ": " + weightsName + " has no " + jointsName);
        if (weights == src.attributes.end())
            throw LoadError(where + ": " + jointsName + " has no " + weightsName);
        const std::string jw = where + " " + jointsName;
        const std::string ww = where + " " + weightsName;
        accessors.count(joints->second, jw); // checks the index before the model is read
        accessors.count(weights->second, ww);
        const int jointType = model.accessors[size_t(joints->second)].componentType;
        if (ComponentType(jointType) != ComponentType::UnsignedByte &&
            ComponentType(jointType) != ComponentType::UnsignedShort)
            throw LoadError(jw + ": componentType " + std::to_string(jointType) +
                            " is not unsigned byte or unsigned short");
        const int weightType = model.accessors[size_t(weights->second)].componentType;
        const bool normalizedWeights = model.accessors[size_t(weights->second)].normalized;
        const auto weightComponent = ComponentType(weightType);
        if (!(weightComponent == ComponentType::Float ||
              ((weightComponent == ComponentType::UnsignedByte ||
                weightComponent == ComponentType::UnsignedShort) &&
               normalizedWeights)))
            throw LoadError(ww + ": componentType " + std::to_string(weightType) +
                            " is not float or normalized unsigned byte/short");
        const std::vector<float> j = accessors.readFloats(joints->second, 4, jw);
        const std::vector<float> w = accessors.readFloats(weights->second, 4, ww);
        if (j.size() != n * 4)
            throw LoadError(jw + ": " + std::to_string(j.size() / 4) +
                            " elements, but POSITION has " + std::to_string(n));
        if (w.size() != n * 4)
            throw LoadError(ww + ": " + std::to_string(w.size() / 4) +
                            " elements, but POSITION has " + std::to_string(n));
        for (size_t v = 0; v < n; ++v) {
            SkinInfluence& influence = p.influences[v * sets + s];
            for (int c = 0; c < 4; ++c) {
                const float weight = w[v * 4 + size_t(c)];
                if (!std::isfinite(weight))
                    throw LoadError(ww + ": vertex " + std::to_string(v) +
                                    " has a non-finite weight");
                influence.joints[c] = uint32_t(j[v * 4 + size_t(c)]);
                influence.weights[c] = weight;
            }
        }
    }
}

void checkSkinnedMeshes(Scene& scene) {
    for (size_t i = 0; i < scene.nodeCount(); ++i) {
        const Node& node = scene.node(NodeId{i});
        if (!node.skin.valid())
            continue;
        const std::string where = "node " + std::to_string(i);
        if (node.skin.index() >= scene.skins.size())
            throw LoadError(where + ": skin " + std::to_string(node.skin.value) +
                            " does not exist (" + std::to_string(scene.skins.size()) + " skins)");
        if (!node.mesh.valid())
            continue;
        const size_t jointCount = scene.skins[node.skin.index()].joints.size();
        Mesh& mesh = scene.meshes[node.mesh.index()];
        for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            Primitive& p = mesh.primitives[pi];
            const uint32_t sets = std::max<uint32_t>(p.influenceSets, 1);
            for (size_t k = 0; k < p.influences.size(); ++k) {
                SkinInfluence& influence = p.influences[k];
                for (int c = 0; c < 4; ++c) {
                    if (influence.joints[c] < jointCount)
                        continue;
                    if (influence.weights[c] != 0.0f)
                        throw LoadError(where + ": mesh " + std::to_string(node.mesh.value) +
                                        " primitive " + std::to_string(pi) + " JOINTS_" +
                                        std::to_string(k % sets) + ": vertex " +
                                        std::to_string(k / sets) + " uses joint " +
                                        std::to_string(influence.joints[c]) + ", but skin " +
                                        std::to_string(node.skin.value) + " has " +
                                        std::to_string(jointCount) + " joints");
                    influence.joints[c] = 0;
                }
            }
            if (p.jointBounds.size() > jointCount)
                p.jointBounds.resize(jointCount);
        }
    }
}

} // namespace penumbra
