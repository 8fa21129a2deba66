// Skinning, morph targets and EXT_mesh_gpu_instancing on the GPU (docs/animation.md): phong.vert's
// outputs read back with transform feedback against an independent double-precision reference,
// velocities against the finite difference of positions at two times, shadows and images against
// the same geometry baked rigid on the CPU, far-from-origin stability, and where two animation
// times differ. On the Khronos sample models: built with PENUMBRA_SAMPLE_ASSETS only (configure's
// summary says when it is not); DeformationModelsGLTest.cpp is the first layer, on committed
// models, in every build.

#include "DeformationHelpers.h"
#include "GlTestContext.h"
#include "StabilityHelpers.h"
#include "TestScenes.h"

#include "render/Renderer.h"
#include "render/core/CameraView.h"
#include "render/passes/ForwardPhongPass.h"

#include "scenegraph/GltfLoader.h"
#include "scenegraph/PosedBounds.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

using namespace penumbra;
using namespace penumbra::test;

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
namespace {

double animationTime(const Scene& scene, size_t animation, double fraction) {
    if (scene.animations.empty())
        return 0.0;
    const Animation& a = scene.animations[animation];
    return a.startTime() + fraction * a.duration();
}

void playOnly(Scene& scene, size_t animation) {
    if (scene.animations.size() > 1)
        scene.setPlayingAnimations({AnimationId{animation}});
}

double radiusOf(const Aabb& box) {
    return 0.5 * glm::length(box.size());
}

FrameContext frameAround(const Scene& scene) {
    const Aabb box = scene.worldBounds();
    return lookingFrame(box.center() + glm::dvec3(0.3, 0.2, 1.0) * 2.5 * radiusOf(box),
                        box.center());
}

struct ReferenceResult {
    double maxError = 0.0;       // GPU vs reference, world units
    double maxDeformation = 0.0; // reference vs the undeformed positions under the node matrix
    size_t vertices = 0;
    size_t deformedDraws = 0;
};

// Every deformed draw's vertices: phong.vert's camera-relative position against the reference.
ReferenceResult compareWithReference(const Scene& scene) {
    GpuScene gpuScene(scene);
    const FrameContext frame = frameAround(scene);
    PreparedFrame prepared;
    prepareFrame(gpuScene, frame, prepared);
    ReferenceResult result;
    for (const DrawItem& item : prepared.draws.items) {
        if (!item.deformed())
            continue;
        ++result.deformedDraws;
        const CapturedVertices captured =
            captureVertices(gpuScene, prepared.deformation, item, frame);
        const Primitive& primitive = *item.primitive->source;
        const Node& node = scene.node(item.node);
        const size_t n = primitive.positions.size();
        const size_t instances = std::max<size_t>(node.instances.size(), 1);
        REQUIRE(captured.position.size() == n * instances);
        for (size_t i = 0; i < instances; ++i) {
            const glm::dmat4 instance =
                node.instances.empty() ? glm::dmat4(1.0) : node.instances[i];
            for (size_t v = 0; v < n; ++v) {
                const glm::dvec3 expected = referencePosition(
                    scene, item.node, primitive, v, node.weights, scene.worldMatrices(), instance);
                const glm::dvec3 gpu =
                    glm::dvec3(captured.position[i * n + v]) + frame.cameraPosition;
                result.maxError = std::max(result.maxError, glm::length(gpu - expected));
                const glm::dvec3 rest(scene.worldMatrix(item.node) * instance *
                                      glm::dvec4(glm::dvec3(primitive.positions[v]), 1.0));
                result.maxDeformation =
                    std::max(result.maxDeformation, glm::length(expected - rest));
                ++result.vertices;
            }
        }
    }
    return result;
}

void checkModel(const std::string& model, size_t animation, double fraction) {
    Scene scene = loadSample(model);
    playOnly(scene, animation);
    scene.update(animationTime(scene, animation, fraction));
    const ReferenceResult r = compareWithReference(scene);
    const double size = radiusOf(scene.worldBounds());
    MESSAGE(model << ": " << r.vertices << " vertices in " << r.deformedDraws
                  << " deformed draws, max error " << r.maxError << " (model radius " << size
                  << ", relative " << r.maxError / size << "), deformation up to "
                  << r.maxDeformation);
    CHECK(r.deformedDraws > 0);
    CHECK(r.maxError <= 2e-6 * size + 1e-6);
    CHECK(r.maxDeformation > 1e-3 * size); // the pose really differs from the mesh as stored
}

glm::dvec2 ndc(const glm::dvec4& clip) {
    return glm::dvec2(clip) / clip.w;
}

// Velocity (NDC per frame) of every vertex of the first deformed draw between t0 and t1 against
// the reference positions' finite difference; then a history reset at t1 gives zero.
void checkVelocity(const std::string& model, size_t animation) {
    Scene scene = loadSample(model);
    playOnly(scene, animation);
    const double t0 = animationTime(scene, animation, 0.3);
    const double t1 = t0 + 1.0 / 30.0;
    scene.update(t0);
    const std::vector<glm::dmat4> world0 = scene.worldMatrices();
    std::vector<std::vector<float>> weights0;
    for (const Node& node : scene.nodes())
        weights0.push_back(node.weights);
    scene.update(t1);

    GpuScene gpuScene(scene);
    const FrameContext frame = frameAround(scene);
    PreparedFrame prepared;
    prepareFrame(gpuScene, frame, prepared);
    const auto it = std::find_if(prepared.draws.items.begin(), prepared.draws.items.end(),
                                 [](const DrawItem& item) { return item.deformed(); });
    REQUIRE(it != prepared.draws.items.end());
    const DrawItem& item = *it;
    const Primitive& primitive = *item.primitive->source;
    const CapturedVertices captured = captureVertices(gpuScene, prepared.deformation, item, frame);
    const glm::dmat4 viewProjection = frame.viewProjection();
    double maxVelocity = 0.0, maxError = 0.0;
    for (size_t v = 0; v < primitive.positions.size(); ++v) {
        const glm::dvec3 p0 =
            referencePosition(scene, item.node, primitive, v, weights0[item.node.index()], world0);
        const glm::dvec3 p1 = referencePosition(
            scene, item.node, primitive, v, scene.node(item.node).weights, scene.worldMatrices());
        const glm::dvec2 expected =
            ndc(viewProjection * glm::dvec4(p1, 1.0)) - ndc(viewProjection * glm::dvec4(p0, 1.0));
        const glm::dvec2 gpu =
            ndc(glm::dvec4(captured.clip[v])) - ndc(glm::dvec4(captured.previousClip[v]));
        maxVelocity = std::max(maxVelocity, glm::length(expected));
        maxError = std::max(maxError, glm::length(gpu - expected));
    }
    MESSAGE(model << ": max velocity " << maxVelocity << " NDC/frame, max error " << maxError);
    CHECK(maxVelocity > 1e-3);
    CHECK(maxError < 1e-3 * maxVelocity + 1e-5);

    // A camera cut (history reset): the previous pose is the current one.
    scene.resetHistory();
    scene.update(t1);
    prepareFrame(gpuScene, frame, prepared);
    const CapturedVertices cut =
        captureVertices(gpuScene, prepared.deformation,
                        prepared.draws.items[size_t(it - prepared.draws.items.begin())], frame);
    double maxCutVelocity = 0.0;
    for (size_t v = 0; v < cut.clip.size(); ++v)
        maxCutVelocity =
            std::max(maxCutVelocity, glm::length(ndc(glm::dvec4(cut.clip[v])) -
                                                 ndc(glm::dvec4(cut.previousClip[v]))));
    MESSAGE(model << ": after a history reset, max velocity " << maxCutVelocity);
    CHECK(maxCutVelocity < 1e-5);
}

// The reference normal of a skinned vertex (cofactor of the blended matrix, as the spec's
// inverse transpose up to scale).
glm::dvec3 referenceNormal(const Scene& scene, NodeId node, const Primitive& primitive, size_t v) {
    const Skin& skin = scene.skins[scene.node(node).skin.index()];
    glm::dmat3 m(0.0);
    for (uint32_t s = 0; s < primitive.influenceSets; ++s) {
        const SkinInfluence& influence = primitive.influences[v * primitive.influenceSets + s];
        for (int c = 0; c < 4; ++c) {
            const uint32_t j = influence.joints[c];
            m += double(influence.weights[c]) *
                 glm::dmat3(scene.worldMatrix(skin.joints[j]) * skin.inverseBindMatrices[j]);
        }
    }
    return glm::normalize(glm::transpose(glm::inverse(m)) * glm::dvec3(primitive.normals[v]));
}

// `scene` with its skinned primitives replaced by rigid copies posed on the CPU (world
// coordinates on a new root node), so the renderer draws them through the rigid path.
Scene bakedCopy(const Scene& scene) {
    Scene baked = scene;
    Mesh posed;
    for (NodeId id : scene.meshNodes()) {
        const Node& node = scene.node(id);
        if (!node.skin.valid())
            continue;
        for (const Primitive& p : scene.meshes[node.mesh.index()].primitives) {
            Primitive rigid = p;
            rigid.influences.clear();
            rigid.influenceSets = 0;
            rigid.jointBounds.clear();
            rigid.targets.clear();
            rigid.targetBounds.clear();
            rigid.bounds = Aabb{};
            for (size_t v = 0; v < p.positions.size(); ++v) {
                rigid.positions[v] = glm::vec3(
                    referencePosition(scene, id, p, v, node.weights, scene.worldMatrices()));
                rigid.normals[v] = glm::vec3(referenceNormal(scene, id, p, v));
                rigid.bounds.extend(glm::dvec3(rigid.positions[v]));
            }
            posed.bounds.extend(rigid.bounds);
            posed.primitives.push_back(std::move(rigid));
        }
        baked.meshes[node.mesh.index()].primitives.clear(); // the skinned node draws nothing
    }
    baked.meshes.push_back(std::move(posed));
    Node root;
    root.mesh = MeshId{baked.meshes.size() - 1};
    const NodeId rootId = baked.addNode(root);
    baked.sceneRoots[baked.activeScene()].roots.push_back(rootId);
    REQUIRE(baked.finalize().empty());
    baked.update(0.0); // no animations change the baked node: it only gets its world matrix
    return baked;
}

// CesiumMan on a ground plane under a sun, seen from above the front.
struct StageResult {
    Scene scene;
    CameraView camera;
};
StageResult stagedCesiumMan(double time) {
    SceneBuilder builder;
    builder.scene = loadSample("CesiumMan");
    builder.scene.update(0.0);
    const Aabb box = builder.scene.worldBounds();
    const double r = radiusOf(box);
    const MaterialId ground = builder.addMaterial(matteMaterial({0.8f, 0.8f, 0.8f}));
    const NodeId plane = builder.addMesh(makePlane(float(2.0 * r)), ground,
                                         glm::dvec3(box.center().x, box.min.y, box.center().z));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 3.0f;
    const NodeId light =
        builder.addLight(sun, aimAlong(box.center(), glm::dvec3(-0.5, -1.0, -0.4)));
    auto& roots = builder.scene.sceneRoots[builder.scene.activeScene()].roots;
    roots.push_back(plane);
    roots.push_back(light);
    StageResult stage{builder.finish(), {}};
    stage.scene.update(time);
    stage.camera.world = glm::inverse(glm::lookAt(
        box.center() + glm::dvec3(0.0, 1.6, 2.2) * r,
        glm::dvec3(box.center().x, box.min.y, box.center().z), glm::dvec3(0.0, 1.0, 0.0)));
    stage.camera.previousWorld = stage.camera.world;
    stage.camera.camera.yfov = 0.8;
    stage.camera.camera.znear = 0.01;
    stage.camera.camera.zfar = 100.0;
    return stage;
}

RenderSettings shadowSettings() {
    RenderSettings settings = plainSettings(128, 128);
    settings.shadows.enabled = true;
    settings.shadowFactorOutput = true;
    return settings;
}

// Pixels whose light-0 shadow factor says shadowed (< 0.5 on geometry).
std::vector<uint8_t> shadowMask(const RgbaImageF& factors) {
    std::vector<uint8_t> mask(size_t(factors.width) * factors.height);
    for (int y = 0; y < factors.height; ++y)
        for (int x = 0; x < factors.width; ++x) {
            const float f = factors.at(x, y)[0];
            mask[size_t(y) * factors.width + x] = f >= 0.0f && f < 0.5f;
        }
    return mask;
}

size_t countDifferent(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    size_t n = 0;
    for (size_t i = 0; i < a.size(); ++i)
        n += a[i] != b[i];
    return n;
}

size_t countSet(const std::vector<uint8_t>& a) {
    return size_t(std::count(a.begin(), a.end(), uint8_t(1)));
}

} // namespace

TEST_SUITE("deformation") {
    TEST_CASE("deformation: GPU skinning matches the double-precision reference") {
        requireGlContext();
        checkModel("RiggedSimple", 0, 0.4);
        checkModel("SimpleSkin", 0, 0.4);
        checkModel("CesiumMan", 0, 0.4);
        checkModel("Fox", 2, 0.4); // Run
    }

    TEST_CASE("deformation: GPU morph targets match the double-precision reference") {
        requireGlContext();
        checkModel("SimpleMorph", 0, 0.4);
        checkModel("MorphPrimitivesTest", 0, 0.0);
        checkModel("MorphStressTest", 0, 0.4);
        checkModel("AnimatedMorphCube", 0, 0.3);
    }

    TEST_CASE("deformation: morph then skin on one primitive matches the reference") {
        requireGlContext();
        // SimpleSkin's skinned strip with two morph targets added: the reference morphs each
        // vertex first and skins the result (glTF's order); skinning first would differ, since
        // the joints rotate the displacement.
        Scene scene = loadSample("SimpleSkin");
        NodeId skinned;
        for (NodeId id : scene.meshNodes())
            if (scene.node(id).skin.valid())
                skinned = id;
        REQUIRE(skinned.valid());
        Primitive& p = scene.meshes[scene.node(skinned).mesh.index()].primitives[0];
        p.targets.resize(2);
        for (const glm::vec3& v : p.positions) {
            p.targets[0].positions.emplace_back(0.0f, 0.3f * v.y, 0.2f);
            p.targets[1].positions.emplace_back(0.1f, 0.0f, 0.0f);
        }
        computeDeformationBounds(p);
        const float weights[] = {0.8f, -0.5f};
        scene.setWeights(skinned, weights);
        scene.update(animationTime(scene, 0, 0.5));
        const ReferenceResult r = compareWithReference(scene);
        MESSAGE("SimpleSkin morphed and skinned: max error " << r.maxError);
        CHECK(r.deformedDraws == 1);
        CHECK(r.maxError < 1e-5);
        CHECK(r.maxDeformation > 0.1);
    }

    TEST_CASE("deformation: skinned and morphed velocities are the finite difference and a cut "
              "gives zero") {
        requireGlContext();
        checkVelocity("CesiumMan", 0);
        checkVelocity("AnimatedMorphCube", 0);
    }

    TEST_CASE("deformation: instanced vertices move by the node's previous world x instance") {
        requireGlContext();
        Scene scene = loadSample("SimpleInstancing");
        const NodeId node = scene.meshNodes().front();
        scene.update(0.0);
        const std::vector<glm::dmat4> world0 = scene.worldMatrices();
        Transform moved = scene.node(node).trs;
        moved.translation += glm::dvec3(0.4, -0.2, 0.1);
        moved.rotation = glm::angleAxis(0.2, glm::dvec3(0.0, 1.0, 0.0)) * moved.rotation;
        scene.setTransform(node, moved);
        scene.update(1.0 / 30.0);
        GpuScene gpuScene(scene);
        const FrameContext frame = frameAround(scene);
        PreparedFrame prepared;
        prepareFrame(gpuScene, frame, prepared);
        REQUIRE(prepared.draws.items.size() == 1);
        const DrawItem& item = prepared.draws.items[0];
        REQUIRE(item.instanceCount == scene.node(node).instances.size());
        const CapturedVertices captured =
            captureVertices(gpuScene, prepared.deformation, item, frame);
        const Primitive& primitive = *item.primitive->source;
        const size_t n = primitive.positions.size();
        REQUIRE(captured.clip.size() == n * item.instanceCount);
        const glm::dmat4 viewProjection = frame.viewProjection();
        double maxVelocity = 0.0, maxError = 0.0;
        for (size_t i = 0; i < item.instanceCount; ++i) {
            const glm::dmat4& instance = scene.node(node).instances[i];
            for (size_t v = 0; v < n; ++v) {
                const glm::dvec3 p0 =
                    referencePosition(scene, node, primitive, v, {}, world0, instance);
                const glm::dvec3 p1 = referencePosition(scene, node, primitive, v, {},
                                                        scene.worldMatrices(), instance);
                const glm::dvec2 expected = ndc(viewProjection * glm::dvec4(p1, 1.0)) -
                                            ndc(viewProjection * glm::dvec4(p0, 1.0));
                const glm::dvec2 gpu = ndc(glm::dvec4(captured.clip[i * n + v])) -
                                       ndc(glm::dvec4(captured.previousClip[i * n + v]));
                maxVelocity = std::max(maxVelocity, glm::length(expected));
                maxError = std::max(maxError, glm::length(gpu - expected));
            }
        }
        MESSAGE("SimpleInstancing moved: max velocity " << maxVelocity << ", max error "
                                                        << maxError);
        CHECK(maxVelocity > 1e-2);
        CHECK(maxError < 1e-3 * maxVelocity + 1e-5);
    }

    TEST_CASE("deformation: shutter velocities of skinned and morphed vertices are exact") {
        requireGlContext();
        // The velocity source `shutter`: open and close clip positions from the joint matrices
        // and weights evaluated at the shutter's ends, against the reference posed there.
        for (const std::string model : {"CesiumMan", "AnimatedMorphCube"}) {
            Scene scene = loadSample(model);
            const double t = animationTime(scene, 0, 0.4);
            scene.update(t);
            const FrameContext frame = frameAround(scene);
            ShutterMotion shutter =
                ShutterMotion::evaluate(scene, ShutterInterval::centred(t, 1.0 / 30.0, 1.0));
            shutter.cameraOpen = shutter.cameraClose = glm::inverse(frame.view);
            GpuScene gpuScene(scene);
            PreparedFrame prepared;
            prepareFrame(gpuScene, frame, prepared, &shutter);
            const DrawItem& item =
                *std::find_if(prepared.draws.items.begin(), prepared.draws.items.end(),
                              [](const DrawItem& i) { return i.deformed(); });
            const CapturedVertices captured =
                captureVertices(gpuScene, prepared.deformation, item, frame, &shutter);
            const Primitive& primitive = *item.primitive->source;
            const glm::dmat4 viewProjection = frame.viewProjection();
            double maxVelocity = 0.0, maxError = 0.0;
            for (size_t v = 0; v < primitive.positions.size(); ++v) {
                const size_t node = item.node.index();
                const glm::dvec3 open = referencePosition(
                    scene, item.node, primitive, v, shutter.openWeights[node], shutter.openWorld);
                const glm::dvec3 close = referencePosition(
                    scene, item.node, primitive, v, shutter.closeWeights[node], shutter.closeWorld);
                const glm::dvec2 expected = ndc(viewProjection * glm::dvec4(close, 1.0)) -
                                            ndc(viewProjection * glm::dvec4(open, 1.0));
                const glm::dvec2 gpu = ndc(glm::dvec4(captured.closeClip[v])) -
                                       ndc(glm::dvec4(captured.previousClip[v]));
                maxVelocity = std::max(maxVelocity, glm::length(expected));
                maxError = std::max(maxError, glm::length(gpu - expected));
            }
            MESSAGE(model << " shutter: max velocity " << maxVelocity << ", max error "
                          << maxError);
            CHECK(maxVelocity > 1e-3);
            CHECK(maxError < 1e-3 * maxVelocity + 1e-5);
        }
    }

    TEST_CASE("deformation: the shadow of a walking CesiumMan follows its pose") {
        requireGlContext();
        Renderer renderer;
        const RenderSettings settings = shadowSettings();
        std::vector<std::vector<uint8_t>> skinnedMasks;
        for (double time : {0.2, 0.75}) {
            StageResult stage = stagedCesiumMan(time);
            renderer.forgetScene();
            renderer.render(stage.scene, stage.camera, settings);
            const auto skinned = shadowMask(renderer.readShadowFactors());
            const Scene baked = bakedCopy(stage.scene);
            renderer.forgetScene();
            renderer.render(baked, stage.camera, settings);
            const auto rigid = shadowMask(renderer.readShadowFactors());
            const size_t different = countDifferent(skinned, rigid);
            MESSAGE("t = " << time << ": " << countSet(skinned) << " shadowed pixels skinned, "
                           << countSet(rigid) << " baked, " << different << " differ");
            CHECK(countSet(skinned) > 100);
            CHECK(different <= countSet(rigid) / 50); // within 2% of the shadow's area
            skinnedMasks.push_back(skinned);
        }
        const size_t moved = countDifferent(skinnedMasks[0], skinnedMasks[1]);
        MESSAGE("shadowed pixels that change between the two poses: " << moved);
        CHECK(moved > countSet(skinnedMasks[0]) / 10);
    }

    TEST_CASE("deformation: a skinned image equals the same pose baked rigid") {
        requireGlContext();
        Renderer renderer;
        RenderSettings settings = plainSettings(96, 96);
        settings.defaultLight = true;
        StageResult stage = stagedCesiumMan(0.5);
        renderer.render(stage.scene, stage.camera, settings);
        const RgbaImageF skinned = renderer.readUnblurredHdr();
        const Scene baked = bakedCopy(stage.scene);
        renderer.forgetScene();
        renderer.render(baked, stage.camera, settings);
        const RgbaImageF rigid = renderer.readUnblurredHdr();
        const float difference = maxDifferenceWithinOnePixel(rigid, skinned);
        MESSAGE("skinned vs baked: largest difference beyond a one-pixel shift " << difference);
        CHECK(difference < 0.02f);
    }

    TEST_CASE("deformation: SimpleInstancing draws every instance in one draw per primitive") {
        requireGlContext();
        Scene scene = loadSample("SimpleInstancing");
        scene.update(0.0);
        size_t instances = 0, primitives = 0;
        for (NodeId id : scene.meshNodes()) {
            const size_t p = scene.meshes[scene.node(id).mesh.index()].primitives.size();
            primitives += p;
            instances += p * std::max<size_t>(scene.node(id).instances.size(), 1);
        }
        CHECK(instances > primitives);
        Renderer renderer;
        RenderSettings settings = plainSettings(128, 128);
        settings.defaultLight = true;
        // A background no shading gives: geometry is every pixel that differs from it (the
        // boxes have no material, so the default one, metallic 1: faces turned from the light
        // are black, as in three.js).
        const glm::vec4 background(0.25f, 0.5f, 0.75f, 1.0f);
        settings.clearColor = background;
        const CameraView camera = CameraView::framing(scene, 1.0);
        const FrameStats stats = renderer.render(scene, camera, settings);
        CHECK(stats.mainDraws == primitives);
        CHECK(stats.instancesDrawn == instances);
        const RgbaImageF image = renderer.readUnblurredHdr();

        // The same boxes as one rigid node per instance.
        Scene rigid = scene;
        for (NodeId id : scene.meshNodes()) {
            for (const glm::dmat4& instance : scene.node(id).instances) {
                Node copy;
                copy.mesh = scene.node(id).mesh;
                copy.matrix = scene.worldMatrix(id) * instance;
                rigid.sceneRoots[rigid.activeScene()].roots.push_back(rigid.addNode(copy));
            }
        }
        for (NodeId id : scene.meshNodes())
            if (!scene.node(id).instances.empty())
                rigid.setMatrix(id, glm::dmat4(0.0)); // a zero matrix is not drawn
        REQUIRE(rigid.finalize().empty());
        rigid.update(0.0);
        renderer.forgetScene();
        const FrameStats rigidStats = renderer.render(rigid, camera, settings);
        CHECK(rigidStats.mainDraws == instances);
        const RgbaImageF expected = renderer.readUnblurredHdr();
        const float difference = maxDifferenceWithinOnePixel(expected, image);
        MESSAGE("instanced vs one node per instance: largest difference " << difference);
        CHECK(difference < 0.02f);

        // Each instance's box centre lands on geometry.
        const glm::dvec3 centre = scene.meshes[0].bounds.center();
        const FrameContext frame = lookingFrame(
            camera.position(), camera.position() - glm::dvec3(camera.world[2]), camera.camera.yfov);
        size_t onGeometry = 0;
        for (NodeId id : scene.meshNodes())
            for (const glm::dmat4& instance : scene.node(id).instances) {
                const glm::dvec4 clip = frame.viewProjection() * scene.worldMatrix(id) * instance *
                                        glm::dvec4(centre, 1.0);
                const glm::dvec2 p = (ndc(clip) * 0.5 + 0.5) * 128.0;
                const int x = std::clamp(int(p.x), 0, 127), y = std::clamp(127 - int(p.y), 0, 127);
                const float* pixel = image.at(x, y);
                onGeometry += std::abs(pixel[0] - background.r) +
                                  std::abs(pixel[1] - background.g) +
                                  std::abs(pixel[2] - background.b) >
                              1e-3f;
            }
        CHECK(onGeometry == instances / primitives);
    }

    TEST_CASE("deformation: skinned and instanced models 1e7 units away render as at the origin") {
        requireGlContext();
        Renderer renderer;
        RenderSettings settings = plainSettings(96, 96);
        settings.defaultLight = true;
        for (const std::string model : {"CesiumMan", "SimpleInstancing"}) {
            std::vector<RgbaImageF> images;
            for (double offset : {0.0, 1e7}) {
                Scene scene = loadSample(model);
                for (NodeId root : scene.sceneRoots[scene.activeScene()].roots) {
                    Transform trs = scene.node(root).trs;
                    const glm::dmat4 local = scene.node(root).localMatrix();
                    if (scene.node(root).matrix) {
                        glm::dmat4 moved = local;
                        moved[3] += glm::dvec4(offset, offset * 0.5, -offset, 0.0);
                        scene.setMatrix(root, moved);
                    } else {
                        trs.translation += glm::dvec3(offset, offset * 0.5, -offset);
                        scene.setTransform(root, trs);
                    }
                }
                scene.update(animationTime(scene, 0, 0.4));
                CHECK(std::abs(scene.worldBounds().center().x - offset) < 10.0); // really moved
                renderer.forgetScene();
                renderer.render(scene, CameraView::framing(scene, 1.0), settings);
                images.push_back(renderer.readUnblurredHdr());
            }
            const float difference = maxDifferenceWithinOnePixel(images[0], images[1]);
            MESSAGE(model << " at 1e7 vs at the origin: largest difference " << difference);
            CHECK(maxChannel(images[0], 0) > 0.05f);
            CHECK(difference < 0.02f);
        }
    }

    TEST_CASE("deformation: a still skinned model reuses its shadow map and skips the blur") {
        requireGlContext();
        Renderer renderer;
        RenderSettings settings = plainSettings(64, 64);
        settings.shadows.enabled = true;
        settings.motionBlur.enabled = true;
        StageResult stage = stagedCesiumMan(0.5);
        stage.scene.update(0.5); // a second update at the same time: nothing moved
        renderer.render(stage.scene, stage.camera, settings);
        const FrameStats still = renderer.render(stage.scene, stage.camera, settings);
        CHECK(still.shadowMapsReused == 1);
        CHECK(still.shadowMapsRendered == 0);
        CHECK_FALSE(still.blurRan);
        stage.scene.update(0.5 + 1.0 / 30.0); // the walk goes on
        const FrameStats moving = renderer.render(stage.scene, stage.camera, settings);
        CHECK(moving.shadowMapsRendered == 1);
        CHECK(moving.blurRan);
    }

    TEST_CASE("deformation: the bundled scene's draws keep their rigid variants") {
        requireGlContext();
        LoadReport report;
        std::optional<Scene> scene = loadGltf(PENUMBRA_DEFAULT_SCENE, report);
        REQUIRE_MESSAGE(scene, report.error);
        scene->update(0.5);
        GpuScene gpuScene(*scene);
        const FrameContext frame = frameAround(*scene);
        PreparedFrame prepared;
        prepareFrame(gpuScene, frame, prepared);
        REQUIRE(!prepared.draws.items.empty());
        CHECK_FALSE(prepared.draws.anyDeformed);
        CHECK(prepared.deformation.jointMatrices().empty());
        const PhongVariant frameVariant;
        for (const DrawItem& item : prepared.draws.items) {
            CHECK_FALSE(item.deformed());
            CHECK(ForwardPhongPass::variantFor(gpuScene, item, frameVariant).key() ==
                  ForwardPhongPass::variantFor(gpuScene, *item.primitive, frameVariant).key());
        }
    }

    TEST_CASE("deformation: images at two animation times differ only where the model moves") {
        requireGlContext();
        Renderer renderer;
        RenderSettings settings = plainSettings(128, 128);
        settings.defaultLight = true;
        StageResult a = stagedCesiumMan(0.3);
        StageResult b = stagedCesiumMan(0.9);
        renderer.render(a.scene, a.camera, settings);
        const RgbaImageF first = renderer.readUnblurredHdr();
        renderer.forgetScene();
        renderer.render(b.scene, a.camera, settings);
        const RgbaImageF second = renderer.readUnblurredHdr();
        // Where the model may be: the screen rectangle of its posed bounds at both times.
        const FrameContext frame = lookingFrame(
            a.camera.position(), a.camera.position() - glm::dvec3(a.camera.world[2]), 0.8);
        glm::dvec2 lo(1e9), hi(-1e9);
        for (const Scene* scene : {&a.scene, &b.scene}) {
            for (NodeId id : scene->meshNodes()) {
                if (!scene->node(id).skin.valid())
                    continue;
                const Aabb box = scene->nodeBounds(id);
                for (int c = 0; c < 8; ++c) {
                    const glm::dvec4 clip =
                        frame.viewProjection() * glm::dvec4(c & 1 ? box.max.x : box.min.x,
                                                            c & 2 ? box.max.y : box.min.y,
                                                            c & 4 ? box.max.z : box.min.z, 1.0);
                    const glm::dvec2 p = (ndc(clip) * 0.5 + 0.5) * 128.0;
                    lo = glm::min(lo, glm::dvec2(p.x, 128.0 - p.y));
                    hi = glm::max(hi, glm::dvec2(p.x, 128.0 - p.y));
                }
            }
        }
        size_t inside = 0, outside = 0;
        for (int y = 0; y < 128; ++y)
            for (int x = 0; x < 128; ++x) {
                const float* p = first.at(x, y);
                const float* q = second.at(x, y);
                const bool differ = p[0] != q[0] || p[1] != q[1] || p[2] != q[2];
                const bool in = x + 1 >= lo.x && x <= hi.x && y + 1 >= lo.y && y <= hi.y;
                (in ? inside : outside) += differ;
            }
        MESSAGE("pixels that differ: " << inside << " inside the posed bounds, " << outside
                                       << " outside");
        CHECK(inside > 50);
        CHECK(outside == 0);
    }
}
#endif
