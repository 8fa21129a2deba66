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
                  size_t meshOffset, size_t cameraOffset, size_t lightOffset, size_t skinOffset,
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
        copy.skin = shifted(original.skin, skinOffset);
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

// Appends copies of `skins` whose joints (and skeleton) are the copied nodes. A joint outside the
// copied subtrees stays unmapped (invalid), which Scene::finalize() reports.
void copySkins(Scene& target, const std::vector<Skin>& skins,
               const std::unordered_map<uint32_t, NodeId>& remap) {
    auto mapped = [&](NodeId id) {
        const auto found = remap.find(id.value);
        return found == remap.end() ? NodeId::invalid() : found->second;
    };
    for (Skin skin : skins) {
        for (NodeId& joint : skin.joints)
            joint = mapped(joint);
        if (skin.skeleton.valid())
            skin.skeleton = mapped(skin.skeleton);
        target.skins.push_back(std::move(skin));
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
    const size_t skinOffset = target.skins.size();

    target.images.insert(target.images.end(), source.images.begin(), source.images.end());
    for (Texture texture : source.textures) {
        texture.image = shifted(texture.image, imageOffset);
        target.textures.push_back(std::move(texture));
    }
    for (Material material : source.materials) {
        for (TextureRef* ref :
             {&material.baseColorTexture, &material.metallicRoughnessTexture,
              &material.normalTexture, &material.occlusionTexture, &material.emissiveTexture,
              &material.specularTexture, &material.specularColorTexture,
              &material.transmissionTexture, &material.clearcoat.texture,
              &material.clearcoat.roughnessTexture, &material.clearcoat.normalTexture,
              &material.sheen.colorTexture, &material.sheen.roughnessTexture,
              &material.volume.thicknessTexture, &material.iridescence.texture,
              &material.iridescence.thicknessTexture, &material.anisotropy.texture,
              &material.diffuseTransmission.texture, &material.diffuseTransmission.colorTexture})
            shiftTexture(*ref, textureOffset);
        target.materials.push_back(std::move(material));
    }
    // KHR_materials_variants: the source's variants are appended after the target's.
    const uint32_t variantOffset = uint32_t(target.materialVariants.size());
    target.materialVariants.insert(target.materialVariants.end(), source.materialVariants.begin(),
                                   source.materialVariants.end());
    for (Mesh mesh : source.meshes) {
        for (Primitive& primitive : mesh.primitives) {
            primitive.material = shifted(primitive.material, materialOffset);
            primitive.fileMaterial = shifted(primitive.fileMaterial, materialOffset);
            for (VariantMaterial& mapping : primitive.variantMaterials) {
                mapping.variant += variantOffset;
                mapping.material = shifted(mapping.material, materialOffset);
            }
        }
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
    copySubtrees(target, source, roots, meshOffset, cameraOffset, lightOffset, skinOffset,
                 withCamerasAndLights, remap, asset.sourceRoots, asset.root);
    asset.nodeCount = target.nodeCount() - asset.firstNode;
    asset.firstSkin = skinOffset;
    copySkins(target, source.skins, remap);
    asset.skinCount = source.skins.size();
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
    // The copies' skins are new ones after the current last, in the asset's order.
    const size_t skinOffset = target.skins.size() - asset.firstSkin;
    copySubtrees(target, self, roots, 0, 0, 0, skinOffset, true, remap, copy.sourceRoots,
                 copy.root);
    copy.nodeCount = target.nodeCount() - copy.firstNode;
    copy.firstSkin = target.skins.size();
    const std::vector<Skin> skins(target.skins.begin() + std::ptrdiff_t(asset.firstSkin),
                                  target.skins.begin() +
                                      std::ptrdiff_t(asset.firstSkin + asset.skinCount));
    copySkins(target, skins, remap);
    copy.skinCount = asset.skinCount;
    copy.firstAnimation = target.animations.size();
    const std::vector<Animation> animations(
        target.animations.begin() + std::ptrdiff_t(asset.firstAnimation),
        target.animations.begin() + std::ptrdiff_t(asset.firstAnimation + asset.animationCount));
    copyAnimations(target, animations, remap);
    copy.animationCount = target.animations.size() - copy.firstAnimation;
    return copy;
}

} // namespace penumbra
