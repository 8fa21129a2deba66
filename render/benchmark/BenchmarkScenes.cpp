#include "render/benchmark/BenchmarkScenes.h"

#include "scenegraph/GltfLoader.h"
#include "scenegraph/SceneAssembly.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace penumbra {

namespace {

constexpr double kCellSize = 2.5;
constexpr double kSpinPeriod = 4.0; // seconds per turn

struct SampleModel {
    const char* name = "";
    const char* file = ""; // under Models/
    std::optional<Scene> scene;
    glm::dmat4 fit{1.0}; // centres the model on the cell floor and scales it into the cell
    size_t triangles = 0;
};

// Scale and centre so the model's largest extent is 80% of a cell and it stands on y = 0.
glm::dmat4 fitIntoCell(Scene& scene) {
    scene.update(0.0);
    const Aabb bounds = scene.worldBounds();
    const glm::dvec3 size = bounds.size();
    const double extent = std::max({size.x, size.y, size.z, 1e-9});
    const double scale = 0.8 * kCellSize / extent;
    const glm::dvec3 foot(bounds.center().x, bounds.min.y, bounds.center().z);
    return glm::scale(glm::dmat4(1.0), glm::dvec3(scale)) * glm::translate(glm::dmat4(1.0), -foot);
}

Mesh groundPlane(double halfSize, MaterialId material) {
    Primitive quad;
    const float h = float(halfSize);
    quad.positions = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
    quad.normals.assign(4, glm::vec3(0, 1, 0));
    quad.indices = {0, 2, 1, 0, 3, 2};
    quad.material = material;
    quad.bounds.min = glm::dvec3(-h, 0, -h);
    quad.bounds.max = glm::dvec3(h, 0, h);
    Mesh mesh;
    mesh.name = "Ground";
    mesh.primitives.push_back(std::move(quad));
    mesh.bounds = mesh.primitives.front().bounds;
    return mesh;
}

// One full turn about +y over kSpinPeriod, starting at `phase` radians (LINEAR keys every
// quarter turn: slerp between them is exact for a constant angular speed).
Animation spin(NodeId node, double phase) {
    AnimationSampler sampler;
    sampler.components = 4;
    for (int key = 0; key <= 4; ++key) {
        sampler.times.push_back(float(kSpinPeriod * key / 4.0));
        const glm::dquat q =
            glm::angleAxis(phase + key * 0.5 * std::numbers::pi, glm::dvec3(0, 1, 0));
        sampler.values.insert(sampler.values.end(),
                              {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    Animation animation;
    animation.name = "Spin";
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back({0, node, AnimationPath::Rotation});
    return animation;
}

} // namespace

std::optional<Scene> buildStressScene(const std::filesystem::path& samples, size_t targetTriangles,
                                      std::string& error, StressSceneInfo* info) {
    SampleModel models[3];
    models[0].name = "DamagedHelmet";
    models[0].file = "DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
    models[1].name = "Duck";
    models[1].file = "Duck/glTF-Binary/Duck.glb";
    models[2].name = "Fox";
    models[2].file = "Fox/glTF-Binary/Fox.glb";
    for (SampleModel& model : models) {
        const std::filesystem::path path = samples / "Models" / model.file;
        LoadReport report;
        model.scene = loadGltf(path, report);
        if (!model.scene) {
            error = path.string() + ": " + report.error;
            return std::nullopt;
        }
        model.fit = fitIntoCell(*model.scene);
        model.triangles = model.scene->triangleCount();
    }

    // Largest first while the next one fits the budget; at least one model.
    std::vector<size_t> chosen;
    size_t triangles = 0;
    for (size_t m = 0; m < std::size(models); ++m) {
        while (triangles + models[m].triangles <= targetTriangles) {
            chosen.push_back(m);
            triangles += models[m].triangles;
        }
    }
    if (chosen.empty())
        chosen.push_back(std::size(models) - 1); // the smallest model
    // Interleave kinds across the grid (a fixed stride through the list) so heavy cells spread.
    const size_t count = chosen.size();
    const size_t columns = size_t(std::ceil(std::sqrt(double(count))));
    std::vector<size_t> order(count);
    size_t stride = 7;
    while (count > 1 && std::gcd(stride, count) != 1)
        ++stride;
    for (size_t i = 0; i < count; ++i)
        order[i] = chosen[(i * stride) % count];

    Scene scene;
    Material groundMaterial;
    groundMaterial.name = "Ground";
    groundMaterial.baseColorFactor = glm::vec4(0.55f, 0.55f, 0.5f, 1.0f);
    groundMaterial.roughnessFactor = 0.9f;
    groundMaterial.metallicFactor = 0.0f;
    scene.materials.push_back(groundMaterial);
    const double half = 0.5 * kCellSize * double(columns) + kCellSize;
    scene.meshes.push_back(groundPlane(half, MaterialId{0u}));
    Node ground;
    ground.name = "Ground";
    ground.mesh = MeshId{0u};
    scene.sceneRoots.push_back({"Stress", {scene.addNode(ground)}});

    std::optional<SceneAsset> assets[std::size(models)];
    StressSceneInfo summary;
    for (size_t i = 0; i < count; ++i) {
        const size_t m = order[i];
        const double x = (double(i % columns) - 0.5 * double(columns - 1)) * kCellSize;
        const double z = (double(i / columns) - 0.5 * double(columns - 1)) * kCellSize;
        Node cell;
        cell.name = std::string(models[m].name) + "Cell" + std::to_string(i);
        cell.trs.translation = glm::dvec3(x, 0.0, z);
        const NodeId cellId = scene.addNode(cell);
        scene.sceneRoots.front().roots.push_back(cellId);
        scene.animations.push_back(spin(cellId, 0.7 * double(i)));
        const std::string name = std::string(models[m].name) + std::to_string(i);
        if (!assets[m])
            assets[m] = appendScene(scene, *models[m].scene, models[m].fit, name, false, cellId);
        else
            instantiate(scene, *assets[m], models[m].fit, name, cellId);
        (m == 0 ? summary.helmets : m == 1 ? summary.ducks : summary.foxes) += 1;
    }

    Light sun;
    sun.name = "Sun";
    sun.type = LightType::Directional;
    sun.intensity = 3.0f;
    scene.lights.push_back(sun);
    Node sunNode;
    sunNode.name = "Sun";
    sunNode.light = LightId{0u};
    sunNode.trs.rotation =
        glm::quatLookAt(glm::normalize(glm::dvec3(-0.4, -1.0, -0.6)), glm::dvec3(0, 1, 0));
    scene.sceneRoots.front().roots.push_back(scene.addNode(sunNode));

    Camera camera;
    camera.name = "StressCamera";
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = 8.0 * half;
    scene.cameras.push_back(camera);
    Node cameraNode;
    cameraNode.name = "StressCamera";
    cameraNode.camera = CameraId{0u};
    const glm::dvec3 eye(1.1 * half, 0.9 * half, 1.1 * half);
    cameraNode.matrix = glm::inverse(glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0)));
    scene.sceneRoots.front().roots.push_back(scene.addNode(cameraNode));

    if (std::string problem = scene.finalize(); !problem.empty()) {
        error = "stress scene: " + problem;
        return std::nullopt;
    }
    summary.triangles = scene.triangleCount();
    if (info)
        *info = summary;
    return scene;
}

void addLightRing(Scene& scene, size_t count) {
    scene.updateWorldTransforms();
    const Aabb bounds = scene.worldBounds();
    const glm::dvec3 centre = bounds.empty() ? glm::dvec3(0.0) : bounds.center();
    const double radius = bounds.empty() ? 5.0 : 0.5 * glm::length(bounds.size());
    for (size_t i = 0; i < count; ++i) {
        const double angle = 2.0 * std::numbers::pi * double(i) / double(count);
        Light light;
        light.name = "Ring" + std::to_string(i);
        light.type = LightType::Point;
        // Inverse-square: the same illuminance at the centre (about 1 lux in all) whatever the
        // count, so images stay comparable across the table.
        light.intensity = float(radius * radius * 2.0 / double(count));
        light.color = glm::vec3(0.9f + 0.1f * float(i % 2), 0.9f, 0.8f + 0.2f * float(i % 3 == 0));
        // The table measures shading cost per light; shadow maps are capped (8 + 4 slots) and
        // measured in the shadow sweeps instead.
        light.castsShadows = false;
        scene.lights.push_back(light);
        Node node;
        node.name = light.name;
        node.light = LightId{scene.lights.size() - 1};
        node.trs.translation =
            centre + glm::dvec3(radius * std::cos(angle), 0.6 * radius, radius * std::sin(angle));
        const NodeId id = scene.addNode(node);
        if (scene.sceneRoots.empty())
            scene.sceneRoots.push_back({"Scene", {}});
        scene.sceneRoots[scene.activeScene() < scene.sceneRoots.size() ? scene.activeScene() : 0]
            .roots.push_back(id);
    }
    scene.finalize();
}

} // namespace penumbra
