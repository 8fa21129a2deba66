#include "SceneAssembly.h"

#include <unordered_map>

namespace penumbra {

namespace {

template <typename IdT>
IdT shifted(IdT id, size_t offset) {
    return id.valid() ? IdT(id.index() + offset) : id;
}

void shiftTexture(TextureRef& ref, size_t textureOffset) {
    ref.texture = shifted(ref.texture, textureOffset);
}

NodeId addPlacementRoot(Scene& target, const glm::dmat4& placement, const std::string& name,
                        NodeId parent) {
    Node root;
    root.name = name;
    root.matrix = placement;
    const NodeId id = target.addNode(std::move(root));
    if (parent.valid()) {
        target.setParent(id, parent);
        return id;
    }
    if (target.sceneRoots.empty())
        target.sceneRoots.push_back({"Assembly", {}});
    target.sceneRoots.front().roots.push_back(id);
    return id;
}

// Copies the nodes reachable from `roots` (in `source`) into `target`, mapping ids through
// `remap`; `keepCamerasAndLights` decides whether those attachments survive.
void copySubtrees(Scene& target, const Scene& source, const std::vector<NodeId>& roots,
                  size_t meshOffset, size_t cameraOffset, size_t lightOffset,
                  bool keepCamerasAndLights, std::unordered_map<uint32_t, NodeId>& remap,
                  std::vector<NodeId>& copiedRoots, NodeId parent) {
    std::vector<NodeId> stack(roots.rbegin(), roots.rend());
    std::vector<NodeId> parents(roots.size(), parent);
    while (!stack.empty()) {
        const NodeId sourceId = stack.back();
        const NodeId newParent = parents.back();
        stack.pop_back();
        parents.pop_back();
        const Node& original = source.node(sourceId);
        Node copy;
        copy.name = original.name;
        copy.trs = original.trs;
        copy.matrix = original.matrix;
        copy.mesh = shifted(original.mesh, meshOffset);
        copy.weights = original.weights;
        if (keepCamerasAndLights) {
            copy.camera = shifted(original.camera, cameraOffset);
            copy.light = shifted(original.light, lightOffset);
        }
        // Copied before addNode(): when source is target, addNode() may move `original`.
        const std::vector<NodeId> children = original.children;
        const NodeId id = target.addNode(std::move(copy));
        remap[sourceId.value] = id;
        target.setParent(id, newParent);
        if (newParent == parent)
            copiedRoots.push_back(id);
        for (auto child = children.rbegin(); child != children.rend(); ++child) {
            stack.push_back(*child);
            parents.push_back(id);
        }
    }
}

void copyAnimations(Scene& target, const std::vector<Animation>& animations,
                    const std::unordered_map<uint32_t, NodeId>& remap) {
    for (const Animation& animation : animations) {
        Animation copy = animation;
        std::erase_if(copy.channels, [&](const AnimationChannel& channel) {
            return !remap.contains(channel.node.value);
        });
        for (AnimationChannel& channel : copy.channels)
            channel.node = remap.at(channel.node.value);
        if (!copy.channels.empty())
            target.animations.push_back(std::move(copy));
    }
}

} // namespace

SceneAsset appendScene(Scene& target, const Scene& source, const glm::dmat4& placement,
                       const std::string& name, bool withCamerasAndLights, NodeId parent) {
    const size_t meshOffset = target.meshes.size();
    const size_t materialOffset = target.materials.size();
    const size_t textureOffset = target.textures.size();
    const size_t imageOffset = target.images.size();
    const size_t cameraOffset = target.cameras.size();
    const size_t lightOffset = target.lights.size();

    target.images.insert(target.images.end(), source.images.begin(), source.images.end());
    for (Texture texture : source.textures) {
        texture.image = shifted(texture.image, imageOffset);
        target.textures.push_back(std::move(texture));
    }
    for (Material material : source.materials) {
        for (TextureRef* ref :
             {&material.baseColorTexture, &material.metallicRoughnessTexture,
              &material.normalTexture, &material.occlusionTexture, &material.emissiveTexture})
            shiftTexture(*ref, textureOffset);
        target.materials.push_back(std::move(material));
    }
    for (Mesh mesh : source.meshes) {
        for (Primitive& primitive : mesh.primitives)
            primitive.material = shifted(primitive.material, materialOffset);
        target.meshes.push_back(std::move(mesh));
    }
    if (withCamerasAndLights) {
        target.cameras.insert(target.cameras.end(), source.cameras.begin(), source.cameras.end());
        target.lights.insert(target.lights.end(), source.lights.begin(), source.lights.end());
    }

    SceneAsset asset;
    asset.root = addPlacementRoot(target, placement, name, parent);
    asset.firstNode = target.nodeCount();
    std::vector<NodeId> roots;
    if (source.activeScene() < source.sceneRoots.size())
        roots = source.sceneRoots[source.activeScene()].roots;
    std::unordered_map<uint32_t, NodeId> remap;
    copySubtrees(target, source, roots, meshOffset, cameraOffset, lightOffset, withCamerasAndLights,
                 remap, asset.sourceRoots, asset.root);
    asset.nodeCount = target.nodeCount() - asset.firstNode;
    asset.firstAnimation = target.animations.size();
    copyAnimations(target, source.animations, remap);
    asset.animationCount = target.animations.size() - asset.firstAnimation;
    return asset;
}

SceneAsset instantiate(Scene& target, const SceneAsset& asset, const glm::dmat4& placement,
                       const std::string& name, NodeId parent) {
    SceneAsset copy;
    copy.root = addPlacementRoot(target, placement, name, parent);
    copy.firstNode = target.nodeCount();
    // The asset's nodes are already in the target: copy them from there, meshes unshifted.
    std::unordered_map<uint32_t, NodeId> remap;
    const Scene& self = target;
    const std::vector<NodeId> roots = asset.sourceRoots;
    copySubtrees(target, self, roots, 0, 0, 0, true, remap, copy.sourceRoots, copy.root);
    copy.nodeCount = target.nodeCount() - copy.firstNode;
    copy.firstAnimation = target.animations.size();
    const std::vector<Animation> animations(
        target.animations.begin() + std::ptrdiff_t(asset.firstAnimation),
        target.animations.begin() + std::ptrdiff_t(asset.firstAnimation + asset.animationCount));
    copyAnimations(target, animations, remap);
    copy.animationCount = target.animations.size() - copy.firstAnimation;
    return copy;
}

} // namespace penumbra
