#include "TestScenes.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace penumbra::test {

namespace {

void finishBounds(Primitive& p) {
    p.bounds = Aabb{};
    for (const auto& v : p.positions)
        p.bounds.extend(glm::dvec3(v));
}

void addQuad(Primitive& p, glm::vec3 origin, glm::vec3 u, glm::vec3 v, glm::vec3 normal) {
    const uint32_t base = uint32_t(p.positions.size());
    const glm::vec3 corners[4] = {origin, origin + u, origin + u + v, origin + v};
    for (const auto& c : corners) {
        p.positions.push_back(c);
        p.normals.push_back(normal);
    }
    p.texcoords[0].insert(p.texcoords[0].end(), {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u})
        p.indices.push_back(base + i);
}

} // namespace

Primitive makeSphere(double radius, int slices, int stacks) {
    Primitive p;
    for (int j = 0; j <= stacks; ++j) {
        const double theta = std::numbers::pi * j / stacks;
        for (int i = 0; i <= slices; ++i) {
            const double phi = 2.0 * std::numbers::pi * i / slices;
            const glm::dvec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                               -std::sin(theta) * std::sin(phi));
            p.positions.push_back(glm::vec3(n * radius));
            p.normals.push_back(glm::vec3(n));
            p.texcoords[0].push_back(glm::vec2(float(i) / slices, float(j) / stacks));
        }
    }
    const uint32_t row = uint32_t(slices + 1);
    for (int j = 0; j < stacks; ++j) {
        for (int i = 0; i < slices; ++i) {
            const uint32_t a = uint32_t(j) * row + uint32_t(i), b = a + row;
            p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
        }
    }
    finishBounds(p);
    return p;
}

Primitive makeBox(glm::vec3 h) {
    Primitive p;
    addQuad(p, {-h.x, -h.y, h.z}, {2 * h.x, 0, 0}, {0, 2 * h.y, 0}, {0, 0, 1});   // +Z
    addQuad(p, {h.x, -h.y, -h.z}, {-2 * h.x, 0, 0}, {0, 2 * h.y, 0}, {0, 0, -1}); // -Z
    addQuad(p, {h.x, -h.y, h.z}, {0, 0, -2 * h.z}, {0, 2 * h.y, 0}, {1, 0, 0});   // +X
    addQuad(p, {-h.x, -h.y, -h.z}, {0, 0, 2 * h.z}, {0, 2 * h.y, 0}, {-1, 0, 0}); // -X
    addQuad(p, {-h.x, h.y, h.z}, {2 * h.x, 0, 0}, {0, 0, -2 * h.z}, {0, 1, 0});   // +Y
    addQuad(p, {-h.x, -h.y, -h.z}, {2 * h.x, 0, 0}, {0, 0, 2 * h.z}, {0, -1, 0}); // -Y
    finishBounds(p);
    return p;
}

Primitive makePlane(float half) {
    Primitive p;
    addQuad(p, {-half, 0, half}, {2 * half, 0, 0}, {0, 0, -2 * half}, {0, 1, 0});
    finishBounds(p);
    return p;
}

Primitive makeQuad(float half, float z) {
    Primitive p;
    p.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
    p.normals.assign(4, glm::vec3(0, 0, 1));
    p.texcoords[0] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    p.indices = {0, 1, 2, 0, 2, 3};
    finishBounds(p);
    return p;
}

Primitive makeRoom(float h) {
    Primitive p;
    // The box's faces with reversed winding and inward normals.
    addQuad(p, {-h, -h, h}, {0, 2 * h, 0}, {2 * h, 0, 0}, {0, 0, -1});
    addQuad(p, {h, -h, -h}, {0, 2 * h, 0}, {-2 * h, 0, 0}, {0, 0, 1});
    addQuad(p, {h, -h, h}, {0, 2 * h, 0}, {0, 0, -2 * h}, {-1, 0, 0});
    addQuad(p, {-h, -h, -h}, {0, 2 * h, 0}, {0, 0, 2 * h}, {1, 0, 0});
    addQuad(p, {-h, h, h}, {0, 0, -2 * h}, {2 * h, 0, 0}, {0, -1, 0});
    addQuad(p, {-h, -h, -h}, {0, 0, 2 * h}, {2 * h, 0, 0}, {0, 1, 0});
    finishBounds(p);
    return p;
}

MaterialId SceneBuilder::addMaterial(const Material& material) {
    scene.materials.push_back(material);
    return MaterialId{scene.materials.size() - 1};
}

NodeId SceneBuilder::addMesh(const Primitive& primitive, MaterialId material,
                             const glm::dvec3& position, const glm::dvec3& scale) {
    Mesh mesh;
    mesh.primitives.push_back(primitive);
    mesh.primitives.back().material = material;
    mesh.bounds = primitive.bounds;
    scene.meshes.push_back(std::move(mesh));
    Node node;
    node.mesh = MeshId{scene.meshes.size() - 1};
    node.trs.translation = position;
    node.trs.scale = scale;
    return scene.addNode(std::move(node));
}

NodeId SceneBuilder::addLight(const Light& light, const glm::dmat4& world) {
    scene.lights.push_back(light);
    Node node;
    node.light = LightId{scene.lights.size() - 1};
    node.matrix = world;
    return scene.addNode(std::move(node));
}

NodeId SceneBuilder::addCamera(const Camera& camera, const glm::dvec3& eye,
                               const glm::dvec3& target, const glm::dvec3& up) {
    scene.cameras.push_back(camera);
    Node node;
    node.camera = CameraId{scene.cameras.size() - 1};
    node.matrix = glm::inverse(glm::lookAt(eye, target, up));
    return scene.addNode(std::move(node));
}

Scene SceneBuilder::finish() {
    if (std::string error = scene.finalize(); !error.empty())
        throw std::runtime_error("test scene: " + error);
    return std::move(scene);
}

glm::dmat4 aimAlong(const glm::dvec3& position, const glm::dvec3& direction) {
    const glm::dvec3 d = glm::normalize(direction);
    const glm::dvec3 up =
        std::abs(d.y) > 0.99 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, 1.0, 0.0);
    return glm::inverse(glm::lookAt(position, position + d, up));
}

Material matteMaterial(const glm::vec3& color) {
    Material m;
    m.baseColorFactor = glm::vec4(color, 1.0f);
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 1.0f;
    return m;
}

} // namespace penumbra::test
