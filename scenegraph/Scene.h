#pragma once
// The scene: flat arrays of everything a glTF file holds, addressed by typed ids, plus the node
// hierarchy with cached world matrices and last frame's world matrices (for motion blur).
//
//     Scene scene = loadGltf("model.gltf").value();   // or build one in code
//     scene.update(0.0);                              // first update: previous == current
//     GpuSceneHandle gpuScene = renderer.upload(scene); // (render/) meshes and images, once
//     for (double t = 0; ...; t += dt) {
//         scene.update(t);                            // animations, world matrices, history
//         renderer.render(gpuScene, ...);             // reads worldMatrix / previousWorldMatrix
//     }
//
// World matrices are double precision so scenes far from the origin keep their accuracy; the
// renderer subtracts the camera position before it converts to float.

#include "Animation.h"
#include "Bounds.h"
#include "Camera.h"
#include "Ids.h"
#include "Light.h"
#include "Material.h"
#include "Mesh.h"
#include "Node.h"
#include "Skin.h"
#include "Texture.h"
#include "UniqueSerial.h"

#include <glm/glm.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

namespace penumbra {

// One glTF "scene": a named set of root nodes.
struct SceneRoots {
    std::string name;
    std::vector<NodeId> roots;
};

class Scene {
public:
    // Plain data, filled by the loader or by code that builds a scene.
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<Image> images;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Animation> animations;
    std::vector<Skin> skins;
    std::vector<SceneRoots> sceneRoots;
    // KHR_materials_variants' names, in the file's order; the selected one (-1: none, the
    // file's default materials). MaterialVariants.h selects.
    std::vector<std::string> materialVariants;
    int selectedMaterialVariant = -1;

    // --- Node hierarchy -------------------------------------------------------------------
    NodeId addNode(Node node); // parent/children are linked with setParent()
    void setParent(NodeId child, NodeId parent);
    size_t nodeCount() const { return mNodes.size(); }
    const Node& node(NodeId id) const { return mNodes[id.index()]; }
    const std::vector<Node>& nodes() const { return mNodes; }

    // Changing a local transform marks the node so the next update recomputes its subtree.
    void setTransform(NodeId id, const Transform& trs);
    void setMatrix(NodeId id, const glm::dmat4& matrix);
    void setWeights(NodeId id, std::span<const float> weights);

    // --- Frame update ---------------------------------------------------------------------
    // Applies the playing animations at `time` (seconds), recomputes the world matrices of
    // changed subtrees and keeps the previous frame's. The first update after construction or
    // resetHistory() sets previous = current, so velocities are zero there; so does the first
    // update of a node that has just appeared (added, or newly in the active scene).
    void update(double time);
    // Recomputes world matrices without touching history or animations.
    void updateWorldTransforms();
    // A camera cut or teleport: the next update() starts a new history.
    void resetHistory() { mHistoryValid = false; }

    // Which animations update() applies, in this order (a later one wins a channel both
    // animate); by default all of them, in file order. A clip that stops playing leaves its
    // nodes where it last put them; AnimationSelection.h (the names the programs accept)
    // calls restoreRestPose() first, so that the result does not depend on what played before.
    void setPlayingAnimations(std::vector<AnimationId> ids);
    void playAllAnimations();
    // Puts every node an animation has written back to the transform and morph weights it had
    // before the first animation touched it (as loaded, or as set in code before then).
    void restoreRestPose();
    bool playingAllAnimations() const { return mPlayingAll; }
    // The chosen ids (empty when all play: see playingAllAnimations()).
    const std::vector<AnimationId>& playingAnimations() const { return mPlaying; }
    void applyAnimation(const Animation& animation, double time);

    // Calls f(animation) for each playing animation, in order (all of them by default).
    template <typename F>
    void forEachPlayingAnimation(F&& f) const {
        if (mPlayingAll) {
            for (const Animation& a : animations)
                f(a);
            return;
        }
        for (AnimationId id : mPlaying)
            if (id.index() < animations.size())
                f(animations[id.index()]);
    }

    // The world matrices the playing animations give at `time`, without changing the scene:
    // animations applied to copies of the local transforms, composed parent first. `out` gets
    // one matrix per node (nodes outside the active scene keep their current world matrix).
    // Equals worldMatrix() after update(time); the shutter-exact velocities evaluate the
    // shutter's open and close times with it.
    void evaluateWorldMatrices(double time, std::vector<glm::dmat4>& out) const;
    // The same for morph weights: out[node] = the weights the playing animations give node at
    // `time` (its current weights where no channel animates them).
    void evaluateWeights(double time, std::vector<std::vector<float>>& out) const;

    const glm::dmat4& worldMatrix(NodeId id) const { return mWorld[id.index()]; }
    const glm::dmat4& previousWorldMatrix(NodeId id) const { return mPreviousWorld[id.index()]; }
    // All nodes' matrices, indexed by NodeId::index() (a skin reads its joints' from these).
    const std::vector<glm::dmat4>& worldMatrices() const { return mWorld; }
    const std::vector<glm::dmat4>& previousWorldMatrices() const { return mPreviousWorld; }
    // A mesh node's morph weights at the previous update() under the same history rule as the
    // world matrices (equal to node(id).weights on a node's first frame and after a reset).
    const std::vector<float>& previousWeights(NodeId id) const {
        return mPreviousWeights[id.index()];
    }
    // cameras[id] as it was at the previous update() (equal to it after a history reset), so a
    // zoom (yfov change) gives the right velocity.
    const Camera& previousCamera(CameraId id) const;

    // Which glTF scene is shown (the file's "scene", else 0). Switching rebuilds the update
    // order and starts a new history.
    size_t activeScene() const { return mActiveScene; }
    [[nodiscard]] std::string setActiveScene(size_t index);

    // Nodes of the active scene, every parent before its children (the update order).
    const std::vector<NodeId>& activeNodes() const { return mActiveOrder; }
    // Nodes of the active scene that carry a camera, light or mesh.
    std::vector<NodeId> cameraNodes() const;
    std::vector<NodeId> lightNodes() const;
    std::vector<NodeId> meshNodes() const;

    // World-space bounds of a node's own mesh as drawn now (posed by its skin, grown by its
    // morph weights, over all its instances), and of the whole active scene.
    Aabb nodeBounds(NodeId id) const;
    Aabb worldBounds() const;

    // Checks the hierarchy (no cycles, one parent per node, ids in range) and builds the update
    // order for the active scene; returns an empty string or what is wrong. The loader calls
    // it; code that builds scenes by hand calls it once after adding nodes.
    [[nodiscard]] std::string finalize();

    size_t triangleCount() const; // triangles drawn by the active scene (instanced meshes count)

    // A process-unique identity (UniqueSerial.h): new at every construction and every copy or
    // move assignment (a moved-from scene gets a new one as well), never reused. It does not
    // change when the scene's data is edited in place. The renderer's Scene overloads key
    // their cached upload by it rather than by address.
    uint64_t identity() const { return mIdentity.value(); }

private:
    // A node as it was before an animation first wrote it (see setPlayingAnimations()).
    struct RestPose {
        Transform trs;
        std::optional<glm::dmat4> matrix;
        std::vector<float> weights;
    };
    void rememberRestPose(size_t node);

    std::vector<Node> mNodes;
    std::vector<glm::dmat4> mWorld;
    std::vector<glm::dmat4> mPreviousWorld;
    std::vector<glm::dmat4> mFrameWorld; // mWorld as the last update() left it
    std::vector<std::vector<float>> mPreviousWeights, mFrameWeights; // as the matrices
    std::vector<uint8_t> mLocalDirty; // 1: local transform changed since the last update
    std::vector<uint8_t> mChanged;    // scratch: world matrix recomputed in this update
    std::vector<uint8_t> mHasHistory; // 1: mPreviousWorld holds this node's last-frame matrix
    std::vector<uint8_t> mNewHistory; // scratch: 1 where this update() starts a history
    std::vector<Camera> mCamerasAtUpdate, mPreviousCameras; // cameras at the last two updates
    std::vector<NodeId> mActiveOrder;
    std::vector<AnimationId> mPlaying;
    bool mPlayingAll = true;
    std::vector<uint8_t> mHasRestPose; // 1: mRestPoses[node] holds its pose before animation
    std::vector<RestPose> mRestPoses;
    bool mHistoryValid = false;
    size_t mActiveScene = 0;
    UniqueSerial mIdentity;
};

} // namespace penumbra
