#include "render/benchmark/BenchmarkScenes.h"

#include "scenegraph/GltfLoader.h"
#include "scenegraph/SceneAssembly.h"

#include "render/core/ViewFrustum.h"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <span>
#include <stdexcept>

namespace penumbra {

namespace {

// A root of the scene's first scene (every generated scene has one, made by its builder).
NodeId addRoot(Scene& scene, Node node) {
    const NodeId id = scene.addNode(std::move(node));
    scene.sceneRoots.front().roots.push_back(id);
    return id;
}

// The generated scenes' sun: 3 lux from above and behind the default camera (or along
// `direction`), casting shadows, the scene's light 0 (its first light) and a root of its first
// scene.
void addSun(Scene& scene, glm::dvec3 direction = glm::dvec3(-0.4, -1.0, -0.6)) {
    Light sun;
    sun.name = "Sun";
    sun.type = LightType::Directional;
    sun.intensity = 3.0f;
    scene.lights.push_back(sun);
    Node sunNode;
    sunNode.name = "Sun";
    sunNode.light = LightId{scene.lights.size() - 1};
    sunNode.trs.rotation = glm::quatLookAt(glm::normalize(direction), glm::dvec3(0, 1, 0));
    addRoot(scene, std::move(sunNode));
}

// Every generated scene ends the same way: finalize() checks the hierarchy the builder made and
// builds the update order; only then is the triangle count (over that order) known, so the
// summary is completed and handed over here. Returns nullopt with `error` "label: problem".
template <typename Info>
std::optional<Scene> finishScene(Scene scene, const std::string& label, Info summary, Info* info,
                                 std::string& error) {
    if (std::string problem = scene.finalize(); !problem.empty()) {
        error = label + ": " + problem;
        return std::nullopt;
    }
    if constexpr (requires { summary.triangles; }) // the city's summary counts none
        summary.triangles = scene.triangleCount();
    if (info)
        *info = summary;
    return scene;
}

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

// Turns about `axis` once per `period` seconds for `turns` turns, starting at `phase` radians
// (LINEAR keys every quarter turn: slerp between them is exact for a constant angular speed).
Animation spin(NodeId node, double phase, double period = kSpinPeriod, int turns = 1,
               glm::dvec3 axis = glm::dvec3(0, 1, 0)) {
    AnimationSampler sampler;
    sampler.components = 4;
    for (int key = 0; key <= 4 * turns; ++key) {
        sampler.times.push_back(float(period * key / 4.0));
        const glm::dquat q = glm::angleAxis(phase + key * 0.5 * std::numbers::pi, axis);
        sampler.values.insert(sampler.values.end(),
                              {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    Animation animation;
    animation.name = "Spin";
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back({0, node, AnimationPath::Rotation});
    return animation;
}

// A unit box standing on y = 0 (x, z in -0.5..0.5, y in 0..1), outward normals, 24 vertices.
Primitive unitBox(MaterialId material) {
    Primitive box;
    const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                  {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const glm::vec3& n : normals) {
        // Two axes spanning the face, with u x v = n so the face winds counter-clockwise.
        const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(0, 0, n.y) : glm::vec3(-n.z, 0, n.x);
        const glm::vec3 v = glm::cross(n, u);
        const uint32_t first = uint32_t(box.positions.size());
        for (const glm::vec2 corner :
             {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
            const glm::vec3 p = 0.5f * (n + corner.x * u + corner.y * v);
            box.positions.push_back(p + glm::vec3(0.0f, 0.5f, 0.0f));
            box.normals.push_back(n);
        }
        box.indices.insert(box.indices.end(),
                           {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    box.material = material;
    box.bounds.min = glm::dvec3(-0.5, 0.0, -0.5);
    box.bounds.max = glm::dvec3(0.5, 1.0, 0.5);
    return box;
}

// splitmix64: a fixed hash, so the city is the same on every platform and run.
double hashUnit(uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    x ^= x >> 31;
    return double(x >> 11) * (1.0 / 9007199254740992.0);
}

// The generated scenes' ground: a square plane of `halfSize` on y = 0 in `material`, the first
// root of the scene's first scene (named `sceneName`), which this creates.
void addGround(Scene& scene, Material material, double halfSize, std::string sceneName) {
    scene.materials.push_back(std::move(material));
    scene.meshes.push_back(groundPlane(halfSize, MaterialId{scene.materials.size() - 1}));
    Node ground;
    ground.name = "Ground";
    ground.mesh = MeshId{scene.meshes.size() - 1};
    scene.sceneRoots.push_back({std::move(sceneName), {scene.addNode(ground)}});
}

// Loads each of `models` from samples/Models and fits it into a cell. Returns "" or the file
// that failed and why.
std::string loadSampleModels(const std::filesystem::path& samples, std::span<SampleModel> models) {
    for (SampleModel& model : models) {
        const std::filesystem::path path = samples / "Models" / model.file;
        LoadReport report;
        model.scene = loadGltf(path, report);
        if (!model.scene)
            return path.string() + ": " + report.error;
        model.fit = fitIntoCell(*model.scene);
        model.triangles = model.scene->triangleCount();
    }
    return "";
}

// Which model each cell holds: as many of each (largest first) as fit the triangle budget, at
// least one of the smallest; then spread over the grid by a fixed stride through the list,
// coprime to the count, so the heavy cells do not bunch up.
std::vector<size_t> chooseInstances(std::span<const SampleModel> models, size_t targetTriangles) {
    std::vector<size_t> chosen;
    size_t triangles = 0;
    for (size_t m = 0; m < models.size(); ++m) {
        while (triangles + models[m].triangles <= targetTriangles) {
            chosen.push_back(m);
            triangles += models[m].triangles;
        }
    }
    if (chosen.empty())
        chosen.push_back(models.size() - 1); // the smallest model
    const size_t count = chosen.size();
    std::vector<size_t> order(count);
    size_t stride = 7;
    while (count > 1 && std::gcd(stride, count) != 1)
        ++stride;
    for (size_t i = 0; i < count; ++i)
        order[i] = chosen[(i * stride) % count];
    return order;
}

// One spinning cell node per instance, row by row on a grid `columns` wide (phase by cell), the
// model below it: the first instance of a model appends its scene, the later ones share its
// meshes (instantiate()). Returns how many of each model it placed.
StressSceneInfo addStressCells(Scene& scene, std::span<const SampleModel> models,
                               const std::vector<size_t>& order, size_t columns) {
    std::vector<std::optional<SceneAsset>> assets(models.size());
    StressSceneInfo placed;
    for (size_t i = 0; i < order.size(); ++i) {
        const size_t m = order[i];
        const double x = (double(i % columns) - 0.5 * double(columns - 1)) * kCellSize;
        const double z = (double(i / columns) - 0.5 * double(columns - 1)) * kCellSize;
        Node cell;
        cell.name = std::string(models[m].name) + "Cell" + std::to_string(i);
        cell.trs.translation = glm::dvec3(x, 0.0, z);
        const NodeId cellId = addRoot(scene, std::move(cell));
        scene.animations.push_back(spin(cellId, 0.7 * double(i)));
        const std::string name = std::string(models[m].name) + std::to_string(i);
        if (!assets[m])
            assets[m] = appendScene(scene, *models[m].scene, models[m].fit, name, false, cellId);
        else
            instantiate(scene, *assets[m], models[m].fit, name, cellId);
        (m == 0 ? placed.helmets : m == 1 ? placed.ducks : placed.foxes) += 1;
    }
    return placed;
}

// Looking down the grid's diagonal from above one corner, far enough to see all of it.
void addStressCamera(Scene& scene, double half) {
    Camera camera;
    camera.name = "StressCamera";
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = 8.0 * half;
    scene.cameras.push_back(camera);
    Node cameraNode;
    cameraNode.name = "StressCamera";
    cameraNode.camera = CameraId{scene.cameras.size() - 1};
    const glm::dvec3 eye(1.1 * half, 0.9 * half, 1.1 * half);
    cameraNode.matrix = glm::inverse(glm::lookAt(eye, glm::dvec3(0.0), glm::dvec3(0, 1, 0)));
    addRoot(scene, std::move(cameraNode));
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
    if (std::string problem = loadSampleModels(samples, models); !problem.empty()) {
        error = problem;
        return std::nullopt;
    }
    const std::vector<size_t> order = chooseInstances(models, targetTriangles);
    const size_t columns = size_t(std::ceil(std::sqrt(double(order.size()))));

    Scene scene;
    Material groundMaterial;
    groundMaterial.name = "Ground";
    groundMaterial.baseColorFactor = glm::vec4(0.55f, 0.55f, 0.5f, 1.0f);
    groundMaterial.roughnessFactor = 0.9f;
    groundMaterial.metallicFactor = 0.0f;
    const double half = 0.5 * kCellSize * double(columns) + kCellSize;
    addGround(scene, groundMaterial, half, "Stress");
    const StressSceneInfo summary = addStressCells(scene, models, order, columns);
    addSun(scene);
    addStressCamera(scene, half);
    return finishScene(std::move(scene), "stress scene", summary, info, error);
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
    // The ring only adds root nodes with lights, so the hierarchy stays valid.
    if (std::string problem = scene.finalize(); !problem.empty())
        throw std::logic_error("addLightRing(): " + problem);
}

// --- The city --------------------------------------------------------------------------------

namespace {

constexpr double kCityCell = 12.0, kFootprint = 8.0;

// The city's cells: a near-square grid, `columns` wide, the last of its `rows` maybe short,
// centred on the origin.
struct CityGrid {
    size_t count, columns, rows;

    explicit CityGrid(size_t buildings)
        : count(std::max<size_t>(buildings, 1)),
          columns(size_t(std::ceil(std::sqrt(double(count))))),
          rows((count + columns - 1) / columns) {}

    // Where cell (column, row) stands on the ground; half steps reach the streets between cells.
    glm::dvec3 cellCentre(double column, double row) const {
        return glm::dvec3((column - 0.5 * double(columns - 1)) * kCityCell, 0.0,
                          (row - 0.5 * double(rows - 1)) * kCityCell);
    }
};

// Three facade materials, each with its own unit-box mesh (meshes 0..2, so a building picks its
// facade by picking a mesh), then the asphalt ground plane: the city's first root.
void addFacadesAndGround(Scene& scene, const CityGrid& grid) {
    const glm::vec3 colours[3] = {{0.55f, 0.55f, 0.52f}, {0.6f, 0.4f, 0.3f}, {0.45f, 0.5f, 0.6f}};
    for (const glm::vec3& colour : colours) {
        Material material;
        material.name = "Facade";
        material.baseColorFactor = glm::vec4(colour, 1.0f);
        material.roughnessFactor = 0.8f;
        material.metallicFactor = 0.0f;
        scene.materials.push_back(material);
        Mesh mesh;
        mesh.name = "Building";
        mesh.primitives.push_back(unitBox(MaterialId{scene.materials.size() - 1}));
        mesh.bounds = mesh.primitives.front().bounds;
        scene.meshes.push_back(std::move(mesh));
    }
    Material asphalt;
    asphalt.name = "Ground";
    asphalt.baseColorFactor = glm::vec4(0.3f, 0.3f, 0.32f, 1.0f);
    asphalt.roughnessFactor = 0.95f;
    asphalt.metallicFactor = 0.0f;
    const double half = 0.5 * kCityCell * double(std::max(grid.columns, grid.rows)) + kCityCell;
    addGround(scene, asphalt, half, "City");
}

// The street camera, needed before the buildings (they are counted, and maybe kept, by whether
// it sees them) and the lamps (placed from where it looks).
struct StreetView {
    Camera camera;
    glm::dvec3 eye, forward;
    glm::dmat4 view;
};

// In the street east of the centre column at 1.7 m, looking north (-z) along it, a little down
// and to the left.
StreetView streetView(const CityGrid& grid) {
    const size_t centreColumn = grid.columns / 2, centreRow = grid.rows / 2;
    const glm::dvec3 ground = grid.cellCentre(double(centreColumn) + 0.5, double(centreRow));
    StreetView street;
    street.eye = ground + glm::dvec3(0.0, 1.7, 0.0);
    street.forward = glm::normalize(glm::dvec3(-0.08, -0.05, -1.0));
    street.camera.name = "Street";
    street.camera.yfov = 0.8;
    street.camera.znear = 0.2;
    street.camera.zfar = 300.0;
    street.view = glm::lookAt(street.eye, street.eye + street.forward, glm::dvec3(0, 1, 0));
    return street;
}

// What the street camera sees at `aspect`, with the reversed-Z projection the renderer draws it
// with, so "visible" here is what the renderer's culling keeps.
ViewFrustum streetFrustum(const StreetView& street, double aspect) {
    FrameContext frame;
    frame.cameraPosition = street.eye;
    frame.view = street.view;
    frame.projection = street.camera.reversedZProjection(aspect);
    frame.reversedZ = true;
    return ViewFrustum(frame);
}

// One box per cell, its height and facade from a fixed hash of the cell's index (the same city
// on every run); with `visibleOnly` only those inside `frustum`. Counts both into `summary`.
void addBuildings(Scene& scene, const CityGrid& grid, const ViewFrustum& frustum, bool visibleOnly,
                  CitySceneInfo& summary) {
    for (size_t i = 0; i < grid.count; ++i) {
        const size_t column = i % grid.columns, row = i / grid.columns;
        const double u = hashUnit(i);
        const double height = 6.0 + 34.0 * u * u;
        const glm::dvec3 centre = grid.cellCentre(double(column), double(row));
        Aabb bounds;
        bounds.min = centre - glm::dvec3(0.5 * kFootprint, 0.0, 0.5 * kFootprint);
        bounds.max = centre + glm::dvec3(0.5 * kFootprint, height, 0.5 * kFootprint);
        const bool visible = !frustum.outside(bounds);
        summary.visibleBuildings += visible ? 1 : 0;
        if (visibleOnly && !visible)
            continue;
        Node building;
        building.name = "Building" + std::to_string(i);
        building.mesh = MeshId{size_t(hashUnit(i + 0x5bd1e995ull) * 3.0) % 3};
        building.trs.translation = centre;
        building.trs.scale = glm::dvec3(kFootprint, height, kFootprint);
        addRoot(scene, std::move(building));
        ++summary.buildings;
    }
}

// Where a street lamp can stand, 5 m up.
struct LampSpot {
    bool midBlock;
    double distance; // to the point the lamps gather around
    glm::dvec3 position;
};

// Every intersection (cell corner, 12 m apart) and mid-block of the grid, the intersections
// first, each kind nearest a point 40 m ahead of the camera first: the lamps light what it sees.
std::vector<LampSpot> lampSpots(const CityGrid& grid, const StreetView& street) {
    const glm::dvec3 ahead = glm::normalize(glm::dvec3(street.forward.x, 0, street.forward.z));
    const glm::dvec3 focus = street.eye + 40.0 * ahead;
    std::vector<LampSpot> spots;
    for (size_t row = 0; row <= grid.rows; ++row)
        for (size_t column = 0; column <= grid.columns; ++column)
            for (glm::dvec2 at :
                 {glm::dvec2(0.5, 0.5), glm::dvec2(0.5, 0.0), glm::dvec2(0.0, 0.5)}) {
                glm::dvec3 p = grid.cellCentre(double(column) - at.x, double(row) - at.y) +
                               glm::dvec3(0, 5, 0);
                spots.push_back({at.x != at.y, glm::length(p - focus), p});
            }
    // Equal distances keep the generation order (stable): the same lamps every run.
    std::stable_sort(spots.begin(), spots.end(), [](const LampSpot& a, const LampSpot& b) {
        if (a.midBlock != b.midBlock)
            return b.midBlock;
        return a.distance < b.distance;
    });
    return spots;
}

// Up to options.lights lamps on the first spots: ranged (10 m), warm, the first
// options.shadowedLights casting shadows. Returns how many there are.
size_t addStreetLamps(Scene& scene, const CityGrid& grid, const StreetView& street,
                      const CitySceneOptions& options) {
    if (options.lights == 0)
        return 0;
    const std::vector<LampSpot> spots = lampSpots(grid, street);
    const size_t lamps = std::min(options.lights, spots.size());
    for (size_t i = 0; i < lamps; ++i) {
        Light lamp;
        lamp.name = "Lamp" + std::to_string(i);
        lamp.type = LightType::Point;
        lamp.intensity = 120.0f;
        lamp.range = 10.0f;
        lamp.color = glm::vec3(1.0f, 0.85f, 0.6f);
        lamp.castsShadows = i < options.shadowedLights;
        scene.lights.push_back(lamp);
        Node node;
        node.name = lamp.name;
        node.light = LightId{scene.lights.size() - 1};
        node.trs.translation = spots[i].position;
        addRoot(scene, std::move(node));
    }
    return lamps;
}

// The street view as the scene's one camera node (its matrix the inverse of the view).
void addStreetCamera(Scene& scene, const StreetView& street) {
    scene.cameras.push_back(street.camera);
    Node cameraNode;
    cameraNode.name = "Street";
    cameraNode.camera = CameraId{scene.cameras.size() - 1};
    cameraNode.matrix = glm::inverse(street.view);
    addRoot(scene, std::move(cameraNode));
}

} // namespace

Scene buildCityScene(const CitySceneOptions& options, CitySceneInfo* info) {
    const CityGrid grid(options.buildings);
    Scene scene;
    addFacadesAndGround(scene, grid);
    const StreetView street = streetView(grid);
    CitySceneInfo summary;
    addBuildings(scene, grid, streetFrustum(street, options.aspect), options.visibleOnly, summary);
    addSun(scene);
    summary.lights = addStreetLamps(scene, grid, street, options);
    addStreetCamera(scene, street);
    summary.extent = kCityCell * double(std::max(grid.columns, grid.rows));

    std::string error;
    std::optional<Scene> city =
        finishScene(std::move(scene), "buildCityScene()", summary, info, error);
    if (!city)
        throw std::logic_error(error); // a bug in the generator above, never the options
    return std::move(*city);
}

// --- The motion scene -------------------------------------------------------------------------

namespace {

// A checkerboard, 8 x 8 squares of 8 texels, light and dark: edges everywhere, so a blur that is
// too short, too long or too coarsely sampled shows as error against the accumulated reference.
Image checkerImage() {
    Image image;
    image.name = "Checker";
    image.source = "generated";
    image.width = image.height = 64;
    image.colorSpace = ColorSpace::Srgb;
    image.pixels.resize(size_t(image.width) * size_t(image.height) * 4);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const bool light = ((x / 8) + (y / 8)) % 2 == 0;
            uint8_t* texel = &image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4];
            texel[0] = texel[1] = texel[2] = light ? 235 : 25;
            texel[3] = 255;
        }
    return image;
}

// A quad from `origin` spanning `u` and `v` (seen from the side u x v points to, counter-
// clockwise), the texture repeated `repeats` times along each.
Primitive texturedQuad(glm::vec3 origin, glm::vec3 u, glm::vec3 v, glm::vec2 repeats,
                       MaterialId material) {
    Primitive quad;
    quad.positions = {origin, origin + u, origin + u + v, origin + v};
    quad.normals.assign(4, glm::normalize(glm::cross(u, v)));
    quad.texcoords[0] = {{0, repeats.y}, {repeats.x, repeats.y}, {repeats.x, 0}, {0, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    quad.material = material;
    for (const glm::vec3& p : quad.positions) {
        quad.bounds.min = glm::min(quad.bounds.min, glm::dvec3(p));
        quad.bounds.max = glm::max(quad.bounds.max, glm::dvec3(p));
    }
    return quad;
}

// unitBox() with the texture once across every face.
Primitive texturedUnitBox(MaterialId material) {
    Primitive box = unitBox(material);
    for (size_t face = 0; face < 6; ++face)
        box.texcoords[0].insert(box.texcoords[0].end(), {{0, 1}, {1, 1}, {1, 0}, {0, 0}});
    return box;
}

Mesh meshOf(std::string name, Primitive primitive) {
    Mesh mesh;
    mesh.name = std::move(name);
    mesh.bounds = primitive.bounds;
    mesh.primitives.push_back(std::move(primitive));
    return mesh;
}

// Translation keys (LINEAR) at `times`.
Animation path(NodeId node, const std::vector<float>& times,
               const std::vector<glm::dvec3>& positions) {
    AnimationSampler sampler;
    sampler.components = 3;
    sampler.times = times;
    for (const glm::dvec3& p : positions)
        sampler.values.insert(sampler.values.end(), {float(p.x), float(p.y), float(p.z)});
    Animation animation;
    animation.name = "Path";
    animation.samplers.push_back(std::move(sampler));
    animation.channels.push_back({0, node, AnimationPath::Translation});
    return animation;
}

// Repeats an animation's keys back to back until `until` seconds: glTF clamps past the last
// key, and a run cycle lasts well under the benchmark's evaluated time.
void repeatUntil(Animation& animation, double until) {
    const double start = animation.startTime(), period = animation.duration();
    if (!(period > 0.0))
        return;
    for (AnimationSampler& sampler : animation.samplers) {
        const size_t perKey = sampler.interpolation == Interpolation::CubicSpline
                                  ? 3 * size_t(sampler.components)
                                  : size_t(sampler.components);
        const std::vector<float> times = sampler.times, values = sampler.values;
        if (times.empty() || values.size() != times.size() * perKey)
            continue; // not a sampler the loader accepts: leave it as it is
        for (int cycle = 1; start + cycle * period <= until; ++cycle)
            for (size_t key = 0; key < times.size(); ++key) {
                const float t = float(times[key] + cycle * period);
                if (t <= sampler.times.back())
                    continue; // the previous cycle's last key is this one's first
                sampler.times.push_back(t);
                sampler.values.insert(sampler.values.end(), values.begin() + key * perKey,
                                      values.begin() + (key + 1) * perKey);
            }
    }
}

constexpr double kPanSpeed = 1.5;      // rad/s, the camera turning right about +y
constexpr double kMotionLoop = 4.0;    // seconds every animation covers
constexpr double kEvaluatedTime = 1.3; // the benchmark's evaluated frame (penumbra-bench --time)
constexpr double kEyeHeight = 1.6;
constexpr double kRoomHalf = 8.0, kWallHeight = 4.0;

// The camera's heading (its forward vector on the ground) at time t.
glm::dvec3 headingAt(double t) {
    const double yaw = -kPanSpeed * t;
    return {-std::sin(yaw), 0.0, -std::cos(yaw)};
}

MeshId addMesh(Scene& scene, Mesh mesh) {
    scene.meshes.push_back(std::move(mesh));
    return MeshId{scene.meshes.size() - 1};
}

// Every surface of the motion scene is checkered, tinted by material: 0 white, 1 orange, 2 blue,
// 3 green (the same texture under different base colours).
void addTintedCheckers(Scene& scene) {
    scene.images.push_back(checkerImage());
    Texture checker;
    checker.name = "Checker";
    checker.image = ImageId{0u};
    scene.textures.push_back(checker);
    const glm::vec3 tints[4] = {
        {1.0f, 1.0f, 1.0f}, {1.0f, 0.55f, 0.3f}, {0.4f, 0.7f, 1.0f}, {0.6f, 1.0f, 0.5f}};
    for (const glm::vec3& tint : tints) {
        Material material;
        material.name = "Checker";
        material.baseColorFactor = glm::vec4(tint, 1.0f);
        material.baseColorTexture.texture = TextureId{0u};
        material.roughnessFactor = 0.7f;
        material.metallicFactor = 0.0f;
        scene.materials.push_back(material);
    }
}

// The room: a floor and four walls, checkered (squares of 0.5 m), no ceiling (the sun), so the
// pan sweeps edges across every pixel.
void addRoom(Scene& scene) {
    const float h = float(kRoomHalf), wall = float(kWallHeight);
    Mesh room;
    room.name = "Room";
    const float squares = 2.0f * h / 4.0f; // one texture repeat: 8 squares of 0.5 m
    room.primitives.push_back(texturedQuad({-h, 0, h}, {2 * h, 0, 0}, {0, 0, -2 * h},
                                           {squares, squares}, MaterialId{0u}));
    const glm::vec3 corners[4] = {{-h, 0, -h}, {h, 0, -h}, {h, 0, h}, {-h, 0, h}};
    for (int side = 0; side < 4; ++side) {
        // Walls face inwards: from one corner to the next (counter-clockwise seen from above).
        const glm::vec3 a = corners[side], b = corners[(side + 1) % 4];
        room.primitives.push_back(texturedQuad(a, b - a, {0, wall, 0}, {squares, wall / 4.0f},
                                               MaterialId{size_t(1 + side % 3)}));
    }
    for (const Primitive& p : room.primitives) {
        room.bounds.min = glm::min(room.bounds.min, p.bounds.min);
        room.bounds.max = glm::max(room.bounds.max, p.bounds.max);
    }
    Node roomNode;
    roomNode.name = "Room";
    roomNode.mesh = addMesh(scene, std::move(room));
    addRoot(scene, std::move(roomNode));
}

// Fast rotation: boxes around the camera, one turn per 0.8 s, every 45 degrees of heading,
// alternately white about +y and orange about a tilted axis; 3-5 m away. Returns how many.
size_t addSpinners(Scene& scene) {
    const MeshId box = addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{0u})));
    const MeshId tintedBox = addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{1u})));
    size_t spinners = 0;
    for (int i = 0; i < 8; ++i) {
        const double angle = 0.25 * std::numbers::pi * i;
        const double distance = 3.0 + 2.0 * hashUnit(uint64_t(i) + 77u);
        Node spinner;
        spinner.name = "Spinner" + std::to_string(i);
        spinner.mesh = i % 2 ? tintedBox : box;
        spinner.trs.translation =
            glm::dvec3(distance * std::sin(angle), 0.6, -distance * std::cos(angle));
        const NodeId id = addRoot(scene, std::move(spinner));
        const glm::dvec3 axis =
            i % 2 ? glm::normalize(glm::dvec3(1.0, 1.0, 0.3)) : glm::dvec3(0, 1, 0);
        scene.animations.push_back(spin(id, 0.9 * i, 0.8, int(kMotionLoop / 0.8), axis));
        ++spinners;
    }
    return spinners;
}

// The dolly: a green box coming straight at the camera along the heading it has at the
// evaluated frame, 11 m to 1.5 m over the first 1.9 s (5 m/s), then still: motion along the
// view axis (the box grows on screen) where everything else moves across it.
void addDolly(Scene& scene) {
    const glm::dvec3 toward = headingAt(kEvaluatedTime);
    const glm::dvec3 side(-toward.z, 0.0, toward.x);
    const glm::dvec3 offset = 0.5 * side + glm::dvec3(0.0, kEyeHeight - 0.9, 0.0);
    Node dolly;
    dolly.name = "Dolly";
    dolly.mesh = addMesh(scene, meshOf("DollyBox", texturedUnitBox(MaterialId{3u})));
    dolly.trs.scale = glm::dvec3(0.7);
    const NodeId id = addRoot(scene, std::move(dolly));
    scene.animations.push_back(
        path(id, {0.0f, 1.9f, float(kMotionLoop)},
             {offset + 11.0 * toward, offset + 1.5 * toward, offset + 1.5 * toward}));
}

// The Fox from `samples` with its Run cycle only, repeated over the whole loop (the file's
// cycle ends before the evaluated frame). Nullopt with `error` naming the file that failed.
std::optional<Scene> loadRunningFox(const std::filesystem::path& samples, std::string& error) {
    const std::filesystem::path file = samples / "Models/Fox/glTF-Binary/Fox.glb";
    LoadReport report;
    std::optional<Scene> fox = loadGltf(file, report);
    if (!fox) {
        error = file.string() + ": " + report.error;
        return std::nullopt;
    }
    const auto run = std::find_if(fox->animations.begin(), fox->animations.end(),
                                  [](const Animation& a) { return a.name == "Run"; });
    if (run == fox->animations.end()) {
        error = file.string() + ": no animation named Run";
        return std::nullopt;
    }
    Animation running = *run;
    fox->animations.clear();
    fox->animations.push_back(std::move(running));
    repeatUntil(fox->animations.front(), kMotionLoop);
    return fox;
}

// The Fox crossing the view at the evaluated frame, 4 m away, running to the camera's left at
// 3 m/s: skinned motion on top of the pan. A carrier node follows the path; the Fox rides it.
void addFoxCrossing(Scene& scene, Scene& fox) {
    const glm::dmat4 fit = fitIntoCell(fox); // 2 m long, standing on y = 0
    const glm::dvec3 toward = headingAt(kEvaluatedTime);
    const glm::dvec3 across(toward.z, 0.0, -toward.x); // to the camera's left
    Node carrier;
    carrier.name = "FoxPath";
    const NodeId carrierId = addRoot(scene, std::move(carrier));
    const glm::dvec3 centre = 4.0 * toward;
    scene.animations.push_back(path(carrierId, {0.0f, float(kMotionLoop)},
                                    {centre - kEvaluatedTime * 3.0 * across,
                                     centre + (kMotionLoop - kEvaluatedTime) * 3.0 * across}));
    // The Fox faces +z in its file: turned about +y to run along `across`.
    const glm::dmat4 turn =
        glm::rotate(glm::dmat4(1.0), std::atan2(across.x, across.z), glm::dvec3(0, 1, 0));
    appendScene(scene, fox, turn * fit, "Fox", false, carrierId);
}

// The pan, blurring every pixel: the camera at eye height in the room's centre, turning right at
// kPanSpeed (keys every quarter second: slerp is exact for a constant angular speed).
void addPanningCamera(Scene& scene) {
    Camera camera;
    camera.name = "Pan";
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = 60.0;
    scene.cameras.push_back(camera);
    Node cameraNode;
    cameraNode.name = "Pan";
    cameraNode.camera = CameraId{scene.cameras.size() - 1};
    cameraNode.trs.translation = glm::dvec3(0.0, kEyeHeight, 0.0);
    const NodeId cameraId = addRoot(scene, std::move(cameraNode));
    AnimationSampler sampler;
    sampler.components = 4;
    for (int key = 0; key <= int(4 * kMotionLoop); ++key) {
        const double t = 0.25 * key;
        const glm::dquat q = glm::angleAxis(-kPanSpeed * t, glm::dvec3(0, 1, 0));
        sampler.times.push_back(float(t));
        sampler.values.insert(sampler.values.end(),
                              {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    Animation pan;
    pan.name = "Pan";
    pan.samplers.push_back(std::move(sampler));
    pan.channels.push_back({0, cameraId, AnimationPath::Rotation});
    scene.animations.push_back(std::move(pan));
}

} // namespace

std::optional<Scene> buildMotionScene(const std::filesystem::path& samples, std::string& error,
                                      MotionSceneInfo* info) {
    Scene scene;
    addTintedCheckers(scene);
    scene.sceneRoots.push_back({"Motion", {}});
    addRoom(scene);
    MotionSceneInfo summary;
    summary.spinners = addSpinners(scene);
    addDolly(scene);
    if (!samples.empty()) {
        std::optional<Scene> fox = loadRunningFox(samples, error);
        if (!fox)
            return std::nullopt;
        addFoxCrossing(scene, *fox);
        summary.skinnedModel = "Fox (Run)";
    }
    addSun(scene);
    addPanningCamera(scene);
    return finishScene(std::move(scene), "motion scene", summary, info, error);
}

// --- The held-out motion scene ---------------------------------------------------------------

namespace {

// Everything here differs from the motion scene's choices on purpose (the presets' knobs were
// chosen there): the room's shape and checker size, the camera's turn (left, slower, pitched
// down) and its sideways travel (parallax), the boxes' sizes, axes and speeds, a box moving up
// and down and one crossing against the pan instead of one coming at the camera, the sun.
constexpr double kHeldOutTurn = 1.3;    // rad/s, turning left about +y
constexpr double kHeldOutPitch = -0.12; // rad, looking slightly down
constexpr double kHeldOutTravel = 0.8;  // m/s along +x
constexpr double kHeldOutEye = 1.3;
constexpr double kHallHalfX = 10.0, kHallHalfZ = 6.0, kHallWall = 3.0;
constexpr double kHeldOutChecker = 3.2; // metres per texture repeat: squares of 0.4 m

glm::dvec3 heldOutEyeAt(double t) {
    return {-1.5 + kHeldOutTravel * t, kHeldOutEye, 0.5};
}

glm::dvec3 heldOutHeadingAt(double t) {
    const double yaw = kHeldOutTurn * t;
    return {-std::sin(yaw), 0.0, -std::cos(yaw)};
}

void addHall(Scene& scene) {
    const float hx = float(kHallHalfX), hz = float(kHallHalfZ), wall = float(kHallWall);
    const float repeat = float(kHeldOutChecker);
    Mesh hall;
    hall.name = "Hall";
    hall.primitives.push_back(texturedQuad({-hx, 0, hz}, {2 * hx, 0, 0}, {0, 0, -2 * hz},
                                           {2 * hx / repeat, 2 * hz / repeat}, MaterialId{0u}));
    const glm::vec3 corners[4] = {{-hx, 0, -hz}, {hx, 0, -hz}, {hx, 0, hz}, {-hx, 0, hz}};
    for (int side = 0; side < 4; ++side) {
        const glm::vec3 a = corners[side], b = corners[(side + 1) % 4];
        hall.primitives.push_back(texturedQuad(a, b - a, {0, wall, 0},
                                               {glm::length(b - a) / repeat, wall / repeat},
                                               MaterialId{size_t(3 - side % 3)}));
    }
    for (const Primitive& p : hall.primitives) {
        hall.bounds.min = glm::min(hall.bounds.min, p.bounds.min);
        hall.bounds.max = glm::max(hall.bounds.max, p.bounds.max);
    }
    Node node;
    node.name = "Hall";
    node.mesh = addMesh(scene, std::move(hall));
    addRoot(scene, std::move(node));
}

// Six boxes of 0.6-1.3 m, 2.5-5.5 m from the camera's path, some lifted, each turning once per
// 0.6-1.4 s about its own axis (x, z or tilted ones). Returns how many.
size_t addHeldOutSpinners(Scene& scene) {
    const glm::dvec3 axes[6] = {{1, 0, 0}, {0, 0, 1},   {0.3, 1, -0.8},
                                {0, 1, 0}, {1, 0.2, 1}, {-0.6, 1, 0.4}};
    const MeshId boxes[4] = {addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{0u}))),
                             addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{1u}))),
                             addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{2u}))),
                             addMesh(scene, meshOf("CheckerBox", texturedUnitBox(MaterialId{3u})))};
    for (int i = 0; i < 6; ++i) {
        const double angle = std::numbers::pi * (20.0 + 60.0 * i) / 180.0;
        const double distance = 2.5 + 3.0 * hashUnit(uint64_t(i) + 311u);
        const double size = 0.6 + 0.7 * hashUnit(uint64_t(i) + 512u);
        const double period = 0.6 + 0.8 * hashUnit(uint64_t(i) + 733u);
        Node spinner;
        spinner.name = "HeldOutSpinner" + std::to_string(i);
        spinner.mesh = boxes[i % 4];
        spinner.trs.scale = glm::dvec3(size);
        spinner.trs.translation = glm::dvec3(distance * std::sin(angle), i % 3 == 1 ? 0.8 : 0.1,
                                             0.5 - distance * std::cos(angle));
        const NodeId id = addRoot(scene, std::move(spinner));
        scene.animations.push_back(spin(id, 0.7 * i, period, int(std::ceil(kMotionLoop / period)),
                                        glm::normalize(axes[i])));
    }
    return 6;
}

// Motion the tuned scene lacks: a box moving up and down (2.2 m in 0.55 s each way) ahead of
// the camera at the evaluated frame, and a slab crossing the view 5 m away at 4 m/s to the
// camera's right, against the pan (which moves the room to the right on screen, faster).
void addHeldOutMovers(Scene& scene) {
    const glm::dvec3 toward = heldOutHeadingAt(kEvaluatedTime);
    const glm::dvec3 right(-toward.z, 0.0, toward.x);
    const glm::dvec3 eye = heldOutEyeAt(kEvaluatedTime);
    const glm::dvec3 ground(eye.x, 0.0, eye.z);
    Node lift;
    lift.name = "Lift";
    lift.mesh = addMesh(scene, meshOf("LiftBox", texturedUnitBox(MaterialId{2u})));
    lift.trs.scale = glm::dvec3(0.6);
    const NodeId liftId = addRoot(scene, std::move(lift));
    const glm::dvec3 liftAt = ground + 3.5 * toward - 0.9 * right;
    std::vector<float> times;
    std::vector<glm::dvec3> heights;
    for (int key = 0; key * 0.55 <= kMotionLoop + 0.55; ++key) {
        times.push_back(float(0.55 * key));
        heights.push_back(liftAt + glm::dvec3(0.0, key % 2 ? 2.2 : 0.0, 0.0));
    }
    scene.animations.push_back(path(liftId, times, heights));

    Node slab;
    slab.name = "Slab";
    slab.mesh = addMesh(scene, meshOf("SlabBox", texturedUnitBox(MaterialId{1u})));
    slab.trs.scale = glm::dvec3(1.4, 1.1, 0.3);
    // Turned to face the camera at the evaluated frame.
    slab.trs.rotation = glm::angleAxis(kHeldOutTurn * kEvaluatedTime, glm::dvec3(0, 1, 0));
    const NodeId slabId = addRoot(scene, std::move(slab));
    const glm::dvec3 centre = ground + 5.0 * toward + glm::dvec3(0.0, 0.3, 0.0);
    scene.animations.push_back(path(slabId, {0.0f, float(kMotionLoop)},
                                    {centre - kEvaluatedTime * 4.0 * right,
                                     centre + (kMotionLoop - kEvaluatedTime) * 4.0 * right}));
}

// The camera: turning left at kHeldOutTurn, pitched down, travelling sideways (keys every
// quarter second: the turn about +y at a constant speed after a fixed pitch is exact under
// slerp, the travel is linear).
void addHeldOutCamera(Scene& scene) {
    Camera camera;
    camera.name = "HeldOut";
    camera.yfov = 0.8;
    camera.znear = 0.1;
    camera.zfar = 60.0;
    scene.cameras.push_back(camera);
    Node cameraNode;
    cameraNode.name = "HeldOut";
    cameraNode.camera = CameraId{scene.cameras.size() - 1};
    const NodeId cameraId = addRoot(scene, std::move(cameraNode));
    AnimationSampler turn, travel;
    turn.components = 4;
    travel.components = 3;
    for (int key = 0; key <= int(4 * kMotionLoop); ++key) {
        const double t = 0.25 * key;
        const glm::dquat q = glm::angleAxis(kHeldOutTurn * t, glm::dvec3(0, 1, 0)) *
                             glm::angleAxis(kHeldOutPitch, glm::dvec3(1, 0, 0));
        turn.times.push_back(float(t));
        turn.values.insert(turn.values.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
        const glm::dvec3 eye = heldOutEyeAt(t);
        travel.times.push_back(float(t));
        travel.values.insert(travel.values.end(), {float(eye.x), float(eye.y), float(eye.z)});
    }
    Animation animation;
    animation.name = "HeldOutCamera";
    animation.samplers.push_back(std::move(turn));
    animation.samplers.push_back(std::move(travel));
    animation.channels.push_back({0, cameraId, AnimationPath::Rotation});
    animation.channels.push_back({1, cameraId, AnimationPath::Translation});
    scene.animations.push_back(std::move(animation));
}

} // namespace

Scene buildHeldOutMotionScene(MotionSceneInfo* info) {
    Scene scene;
    addTintedCheckers(scene);
    scene.sceneRoots.push_back({"HeldOutMotion", {}});
    addHall(scene);
    MotionSceneInfo summary;
    summary.spinners = addHeldOutSpinners(scene);
    addHeldOutMovers(scene);
    addSun(scene, glm::dvec3(0.5, -1.0, 0.3));
    addHeldOutCamera(scene);
    std::string error;
    std::optional<Scene> finished =
        finishScene(std::move(scene), "held-out motion scene", summary, info, error);
    if (!finished) // built from constants: a failure here is a bug in this file
        throw std::logic_error(error);
    return std::move(*finished);
}

} // namespace penumbra
