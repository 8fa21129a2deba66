#include "Scene.h"

#include "PosedBounds.h"

#include <algorithm>
#include <string>

namespace penumbra {

NodeId Scene::addNode(Node node) {
    const NodeId id{mNodes.size()};
    node.parent = NodeId::invalid();
    node.children.clear();
    mNodes.push_back(std::move(node));
    mWorld.emplace_back(1.0);
    mPreviousWorld.emplace_back(1.0);
    mFrameWorld.emplace_back(1.0);
    mLocalDirty.push_back(1);
    mChanged.push_back(0);
    mNewHistory.push_back(1);
    mHasHistory.push_back(0); // its first update is its first frame
    mPreviousWeights.push_back(mNodes.back().weights);
    mFrameWeights.push_back(mNodes.back().weights);
    return id;
}

void Scene::setParent(NodeId child, NodeId parent) {
    mNodes[child.index()].parent = parent;
    mNodes[parent.index()].children.push_back(child);
    mLocalDirty[child.index()] = 1;
}

void Scene::setTransform(NodeId id, const Transform& trs) {
    Node& n = mNodes[id.index()];
    n.matrix.reset();
    n.trs = trs;
    mLocalDirty[id.index()] = 1;
}

void Scene::setMatrix(NodeId id, const glm::dmat4& matrix) {
    mNodes[id.index()].matrix = matrix;
    mLocalDirty[id.index()] = 1;
}

void Scene::setWeights(NodeId id, std::span<const float> weights) {
    mNodes[id.index()].weights.assign(weights.begin(), weights.end());
}

std::string Scene::finalize() {
    const size_t n = mNodes.size();
    auto inRange = [](auto id, size_t size) { return !id.valid() || id.index() < size; };
    for (size_t i = 0; i < n; ++i) {
        const Node& node = mNodes[i];
        if (!inRange(node.mesh, meshes.size()))
            return "node " + std::to_string(i) + ": mesh " + std::to_string(node.mesh.value) +
                   " does not exist (" + std::to_string(meshes.size()) + " meshes)";
        if (!inRange(node.camera, cameras.size()))
            return "node " + std::to_string(i) + ": camera " + std::to_string(node.camera.value) +
                   " does not exist";
        if (!inRange(node.skin, skins.size()))
            return "node " + std::to_string(i) + ": skin " + std::to_string(node.skin.value) +
                   " does not exist (" + std::to_string(skins.size()) + " skins)";
        if (!inRange(node.light, lights.size()))
            return "node " + std::to_string(i) + ": light " + std::to_string(node.light.value) +
                   " does not exist";
    }

    for (size_t s = 0; s < skins.size(); ++s) {
        if (skins[s].inverseBindMatrices.size() != skins[s].joints.size())
            return "skin " + std::to_string(s) + ": " +
                   std::to_string(skins[s].inverseBindMatrices.size()) +
                   " inverse bind matrices for " + std::to_string(skins[s].joints.size()) +
                   " joints";
        for (NodeId joint : skins[s].joints)
            if (!joint.valid() || joint.index() >= n)
                return "skin " + std::to_string(s) + ": joint node " + std::to_string(joint.value) +
                       " does not exist";
    }

    // Every node must be reachable from a parentless node; one that is not sits on a cycle.
    // Walk iteratively (hierarchies can be 100 000 deep).
    std::vector<uint8_t> reached(n, 0);
    std::vector<NodeId> stack;
    for (size_t i = 0; i < n; ++i)
        if (!mNodes[i].parent.valid())
            stack.push_back(NodeId{i});
    while (!stack.empty()) {
        const NodeId id = stack.back();
        stack.pop_back();
        if (reached[id.index()])
            return "node " + std::to_string(id.value) + " is reached twice in the hierarchy";
        reached[id.index()] = 1;
        for (NodeId c : mNodes[id.index()].children)
            stack.push_back(c);
    }
    for (size_t i = 0; i < n; ++i)
        if (!reached[i])
            return "node " + std::to_string(i) + " is part of a parent/child cycle";

    if (sceneRoots.empty()) {
        // No "scenes" in the file: show every root node, as most viewers do.
        SceneRoots all{"(all root nodes)", {}};
        for (size_t i = 0; i < n; ++i)
            if (!mNodes[i].parent.valid())
                all.roots.push_back(NodeId{i});
        sceneRoots.push_back(std::move(all));
    }
    for (size_t s = 0; s < sceneRoots.size(); ++s) {
        for (NodeId root : sceneRoots[s].roots) {
            if (!root.valid() || root.index() >= n)
                return "scene " + std::to_string(s) + ": root node " + std::to_string(root.value) +
                       " does not exist";
            if (mNodes[root.index()].parent.valid())
                return "scene " + std::to_string(s) + ": root node " + std::to_string(root.value) +
                       " has a parent (node " + std::to_string(mNodes[root.index()].parent.value) +
                       ")";
        }
    }
    return setActiveScene(std::min(mActiveScene, sceneRoots.size() - 1));
}

std::string Scene::setActiveScene(size_t index) {
    if (index >= sceneRoots.size())
        return "scene " + std::to_string(index) + " does not exist (" +
               std::to_string(sceneRoots.size()) + " scenes)";
    // Another scene is a cut; the same one rebuilt (nodes added) keeps the others' history.
    if (index != mActiveScene)
        mHistoryValid = false;
    mActiveScene = index;
    std::vector<uint8_t> wasActive(mNodes.size(), 0);
    for (NodeId id : mActiveOrder)
        wasActive[id.index()] = 1;
    // Breadth-first from the roots gives a parent-before-child order for the update loop.
    mActiveOrder.clear();
    for (NodeId root : sceneRoots[index].roots)
        mActiveOrder.push_back(root);
    for (size_t head = 0; head < mActiveOrder.size(); ++head) {
        const Node& node = mNodes[mActiveOrder[head].index()];
        mActiveOrder.insert(mActiveOrder.end(), node.children.begin(), node.children.end());
    }
    // Nodes not updated while outside the active scene have stale history when they enter it.
    for (NodeId id : mActiveOrder)
        if (!wasActive[id.index()])
            mHasHistory[id.index()] = 0;
    std::fill(mLocalDirty.begin(), mLocalDirty.end(), 1);
    updateWorldTransforms();
    return {};
}

void Scene::setPlayingAnimations(std::vector<AnimationId> ids) {
    mPlaying = std::move(ids);
    mPlayingAll = false;
}

void Scene::playAllAnimations() {
    mPlaying.clear();
    mPlayingAll = true;
}

void Scene::rememberRestPose(size_t node) {
    if (mHasRestPose.size() < mNodes.size()) { // sized once, on the first animated frame
        mHasRestPose.resize(mNodes.size(), 0);
        mRestPoses.resize(mNodes.size());
    }
    if (mHasRestPose[node])
        return;
    const Node& n = mNodes[node];
    mRestPoses[node] = {n.trs, n.matrix, n.weights};
    mHasRestPose[node] = 1;
}

void Scene::restoreRestPose() {
    for (size_t i = 0; i < mHasRestPose.size() && i < mNodes.size(); ++i) {
        if (!mHasRestPose[i])
            continue;
        Node& node = mNodes[i];
        node.trs = mRestPoses[i].trs;
        node.matrix = mRestPoses[i].matrix;
        node.weights = mRestPoses[i].weights;
        mLocalDirty[i] = 1;
        mHasRestPose[i] = 0;
    }
}

void Scene::applyAnimation(const Animation& animation, double time) {
    for (const AnimationChannel& channel : animation.channels) {
        const size_t i = channel.node.index();
        rememberRestPose(i);
        Node& node = mNodes[i];
        Transform trs = node.trs;
        sampleChannel(animation, channel, time, {&trs, &node.weights});
        if (channel.path == AnimationPath::Weights)
            continue;
        // Only a real change dirties the subtree: clamped or constant keys cost nothing.
        if (trs.translation != node.trs.translation || trs.rotation != node.trs.rotation ||
            trs.scale != node.trs.scale || node.matrix) {
            node.trs = trs;
            node.matrix.reset();
            mLocalDirty[i] = 1;
        }
    }
}

void Scene::update(double time) {
    forEachPlayingAnimation([&](const Animation& a) { applyAnimation(a, time); });
    const bool newHistory = !mHistoryValid;
    updateWorldTransforms();
    // The last frame is what the last update() computed, not mWorld as it is now: a rebuild
    // of the active scene or updateWorldTransforms() in between may have refreshed it.
    mPreviousWorld = newHistory ? mWorld : mFrameWorld;
    // A node seen for the first time (just added, or back in the active scene) has no last
    // frame: its previous matrix is its current one, not an identity or a stale matrix.
    for (NodeId id : mActiveOrder) {
        const size_t i = id.index();
        mNewHistory[i] = !mHasHistory[i] || newHistory;
        if (mNewHistory[i]) {
            mPreviousWorld[i] = mWorld[i];
            mHasHistory[i] = 1;
        }
    }
    mFrameWorld = mWorld;
    // Morph weights follow the same rule; copies between equal-sized vectors allocate nothing.
    for (NodeId id : mActiveOrder) {
        const size_t i = id.index();
        const std::vector<float>& weights = mNodes[i].weights;
        if (weights.empty() && mFrameWeights[i].empty())
            continue;
        mPreviousWeights[i] = mNewHistory[i] ? weights : mFrameWeights[i];
        mFrameWeights[i] = weights;
    }
    mPreviousCameras = newHistory ? cameras : mCamerasAtUpdate;
    mCamerasAtUpdate = cameras;
    mHistoryValid = true;
}

const Camera& Scene::previousCamera(CameraId id) const {
    // Cameras added since the last update have no history yet.
    if (id.index() < mPreviousCameras.size())
        return mPreviousCameras[id.index()];
    return cameras[id.index()];
}

void Scene::evaluateWorldMatrices(double time, std::vector<glm::dmat4>& out) const {
    std::vector<Transform> trs(mNodes.size());
    std::vector<uint8_t> animated(mNodes.size(), 0); // 1: a TRS channel replaced the matrix
    for (size_t i = 0; i < mNodes.size(); ++i)
        trs[i] = mNodes[i].trs;
    auto apply = [&](const Animation& animation) {
        for (const AnimationChannel& channel : animation.channels) {
            const size_t i = channel.node.index();
            if (sampleChannel(animation, channel, time, {&trs[i], nullptr}))
                animated[i] = 1;
        }
    };
    forEachPlayingAnimation(apply);
    out = mWorld;
    for (NodeId id : mActiveOrder) {
        const size_t i = id.index();
        const Node& node = mNodes[i];
        const glm::dmat4 local = node.matrix && !animated[i] ? *node.matrix : trs[i].toMatrix();
        out[i] = node.parent.valid() ? out[node.parent.index()] * local : local;
    }
}

void Scene::updateWorldTransforms() {
    for (NodeId id : mActiveOrder) {
        const size_t i = id.index();
        const NodeId parent = mNodes[i].parent;
        const bool changed = mLocalDirty[i] || (parent.valid() && mChanged[parent.index()]);
        mChanged[i] = changed;
        if (!changed)
            continue;
        const glm::dmat4 local = mNodes[i].localMatrix();
        mWorld[i] = parent.valid() ? mWorld[parent.index()] * local : local;
        mLocalDirty[i] = 0;
    }
}

namespace {
std::vector<NodeId> filterNodes(const std::vector<NodeId>& order, const std::vector<Node>& nodes,
                                auto hasIt) {
    std::vector<NodeId> out;
    for (NodeId id : order)
        if (hasIt(nodes[id.index()]))
            out.push_back(id);
    return out;
}
} // namespace

std::vector<NodeId> Scene::cameraNodes() const {
    return filterNodes(mActiveOrder, mNodes, [](const Node& n) { return n.camera.valid(); });
}

std::vector<NodeId> Scene::lightNodes() const {
    return filterNodes(mActiveOrder, mNodes, [](const Node& n) { return n.light.valid(); });
}

std::vector<NodeId> Scene::meshNodes() const {
    return filterNodes(mActiveOrder, mNodes, [](const Node& n) { return n.mesh.valid(); });
}

void Scene::evaluateWeights(double time, std::vector<std::vector<float>>& out) const {
    out.resize(mNodes.size());
    for (size_t i = 0; i < mNodes.size(); ++i)
        out[i] = mNodes[i].weights;
    auto apply = [&](const Animation& animation) {
        for (const AnimationChannel& channel : animation.channels)
            sampleChannel(animation, channel, time, {nullptr, &out[channel.node.index()]});
    };
    forEachPlayingAnimation(apply);
}

Aabb Scene::nodeBounds(NodeId id) const {
    const Node& n = mNodes[id.index()];
    if (!n.mesh.valid())
        return {};
    if (!drawnDeformed(*this, id))
        return meshes[n.mesh.index()].bounds.transformed(mWorld[id.index()]);
    Aabb box;
    for (const Primitive& p : meshes[n.mesh.index()].primitives) {
        if (p.skinned() && n.skin.valid())
            box.extend(skinnedBounds(p, skins[n.skin.index()], mWorld, glm::dmat4(1.0),
                                     morphGrowth(p, n.weights)));
        else
            box.extend(rigidPrimitiveBounds(p, n).transformed(mWorld[id.index()]));
    }
    return box;
}

Aabb Scene::worldBounds() const {
    Aabb box;
    for (NodeId id : mActiveOrder)
        box.extend(nodeBounds(id));
    return box;
}

size_t Scene::triangleCount() const {
    size_t count = 0;
    for (NodeId id : mActiveOrder)
        if (mNodes[id.index()].mesh.valid())
            count += meshes[mNodes[id.index()].mesh.index()].triangleCount();
    return count;
}

} // namespace penumbra
