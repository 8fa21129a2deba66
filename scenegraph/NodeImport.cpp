#include "NodeImport.h"

#include "ExtensionValues.h"
#include "InstancingImport.h"
#include "LoadError.h"

#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace penumbra {
namespace {

bool allFinite(const std::vector<double>& values) {
    return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Node `src` as `where` names it, its references checked against what `scene` already holds.
Node convertNode(const tinygltf::Node& src, const std::string& where, const tinygltf::Model& model,
                 const Scene& scene, const AccessorReader& accessors,
                 const std::vector<LightId>& lightByFileIndex) {
    Node node;
    node.name = src.name;
    if (src.matrix.size() == 16) {
        if (!allFinite(src.matrix))
            throw LoadError(where + ": matrix has a non-finite value");
        glm::dmat4 m;
        for (int c = 0; c < 16; ++c)
            m[c / 4][c % 4] = src.matrix[size_t(c)];
        node.matrix = m;
    }
    if (!allFinite(src.translation) || !allFinite(src.rotation) || !allFinite(src.scale))
        throw LoadError(where + ": translation, rotation or scale has a non-finite value");
    if (src.translation.size() == 3)
        node.trs.translation = {src.translation[0], src.translation[1], src.translation[2]};
    if (src.rotation.size() == 4) {
        const glm::dquat q(src.rotation[3], src.rotation[0], src.rotation[1], src.rotation[2]);
        const double len = glm::length(q);
        if (!(len > 0.0))
            throw LoadError(where + ": rotation is a zero quaternion");
        node.trs.rotation = q / len; // files often carry rounding off unit length
    }
    if (src.scale.size() == 3)
        node.trs.scale = {src.scale[0], src.scale[1], src.scale[2]};
    auto checkRef = [&](int ref, size_t size, const char* kind) {
        if (ref >= 0 && size_t(ref) >= size)
            throw LoadError(where + ": " + kind + " " + std::to_string(ref) + " does not exist (" +
                            std::to_string(size) + ")");
    };
    checkRef(src.mesh, scene.meshes.size(), "mesh");
    checkRef(src.skin, model.skins.size(), "skin");
    if (src.skin >= 0)
        node.skin = SkinId{uint32_t(src.skin)};
    if (src.mesh >= 0)
        node.instances = importInstances(src, accessors, where);
    checkRef(src.camera, scene.cameras.size(), "camera");
    if (src.mesh >= 0)
        node.mesh = MeshId{uint32_t(src.mesh)};
    if (src.camera >= 0)
        node.camera = CameraId{uint32_t(src.camera)};
    if (const auto* ext = extensionValue(src.extensions, "KHR_lights_punctual")) {
        const int light = int(numberOr(*ext, "light", -1));
        checkRef(light, lightByFileIndex.size(), "light");
        if (light >= 0)
            node.light = lightByFileIndex[size_t(light)]; // invalid for an ignored light
    }
    node.weights.assign(src.weights.begin(), src.weights.end());
    if (node.weights.empty() && node.mesh.valid())
        node.weights = scene.meshes[node.mesh.index()].weights;
    return node;
}

// The children lists as parent links, each child checked to exist and to have one parent.
void linkChildren(const tinygltf::Model& model, Scene& scene) {
    const size_t count = model.nodes.size();
    for (size_t i = 0; i < count; ++i) {
        for (int child : model.nodes[i].children) {
            const std::string where = indexed("node", i);
            if (child < 0 || size_t(child) >= count)
                throw LoadError(where + ": child " + std::to_string(child) + " does not exist (" +
                                std::to_string(count) + " nodes)");
            if (size_t(child) == i)
                throw LoadError(where + " lists itself as a child");
            const NodeId parent = scene.node(NodeId{uint32_t(child)}).parent;
            if (parent.valid())
                throw LoadError("node " + std::to_string(child) + " has two parents (node " +
                                std::to_string(parent.value) + " and node " + std::to_string(i) +
                                ")");
            scene.setParent(NodeId{uint32_t(child)}, NodeId{uint32_t(i)});
        }
    }
}

} // namespace

void importNodes(const tinygltf::Model& model, const AccessorReader& accessors,
                 const std::vector<LightId>& lightByFileIndex, Scene& scene) {
    for (size_t i = 0; i < model.nodes.size(); ++i)
        scene.addNode(convertNode(model.nodes[i], indexed("node", i), model, scene, accessors,
                                  lightByFileIndex));
    linkChildren(model, scene);
}

std::vector<SceneRoots> importSceneRoots(const tinygltf::Model& model, size_t nodeCount) {
    std::vector<SceneRoots> scenes;
    for (size_t i = 0; i < model.scenes.size(); ++i) {
        SceneRoots roots;
        roots.name = model.scenes[i].name;
        for (int n : model.scenes[i].nodes) {
            if (n < 0 || size_t(n) >= nodeCount)
                throw LoadError(indexed("scene", i) + ": node " + std::to_string(n) +
                                " does not exist");
            roots.roots.push_back(NodeId{uint32_t(n)});
        }
        scenes.push_back(std::move(roots));
    }
    return scenes;
}

} // namespace penumbra
