// Bounds of quantized files (KHR_mesh_quantization), the files in tests/data/quantized/ that
// glTF Transform and gltfpack wrote from the float sources there (README.md): the boxes the
// renderer culls, fits shadows and frames with come from the dequantized positions moved by
// the nodes that carry the dequantization, never from the stored integers.

#include "scenegraph/GltfLoader.h"
#include "scenegraph/VertexBounds.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

using namespace penumbra;
namespace fs = std::filesystem;

namespace {
const fs::path kQuantized = fs::path(PENUMBRA_TEST_DATA_DIR) / "quantized";

Scene load(const std::string& name) {
    LoadReport report;
    auto scene = loadGltf(kQuantized / name, report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    scene->update(0.0);
    return std::move(*scene);
}

void checkNear(const Aabb& actual, const Aabb& expected, double tolerance) {
    for (int a = 0; a < 3; ++a) {
        INFO("axis " << a);
        CHECK(std::abs(actual.min[a] - expected.min[a]) <= tolerance);
        CHECK(std::abs(actual.max[a] - expected.max[a]) <= tolerance);
    }
}

// scene.gltf as make_sources.mjs builds it: the 5 x 3 ground at y = 0 spans x and z; BoxA
// (unit cube at y 0.5) reaches y = 1; BoxB, a 0.6 cube at y 0.35 turned 45 degrees about z,
// reaches down to 0.35 - 0.3 sqrt(2).
Aabb sceneBox() {
    Aabb box;
    box.extend(glm::dvec3(-2.5, 0.35 - 0.3 * std::sqrt(2.0), -1.5));
    box.extend(glm::dvec3(2.5, 1.0, 1.5));
    return box;
}

// One step of glTF Transform's default 14-bit positions over the scene's largest mesh (the
// 5-unit ground): 5 / (2^14 - 1), rounded up.
constexpr double kPositionStep = 3.1e-4;

} // namespace

TEST_CASE("quantized: primitive bounds are the dequantized positions' box, not the stored "
          "integers") {
    for (const std::string file : {"scene-quantize.glb", "scene-meshopt.glb",
                                   "scene-quantize-bytes.glb", "scene-gltfpack.glb"}) {
        INFO(file);
        const Scene scene = load(file);
        for (const Mesh& mesh : scene.meshes)
            for (const Primitive& p : mesh.primitives) {
                Aabb positions;
                for (const glm::vec3& v : p.positions)
                    positions.extend(glm::dvec3(v));
                // The declared min/max converted in double, the positions in float: equal to
                // a float's rounding.
                checkNear(p.bounds, positions, 1e-6);
            }
        // glTF Transform stores the positions as normalized shorts in -1..1 (the declared
        // min/max say -32767..32767) and gltfpack as plain unsigned shorts up to 2^14 - 1; the
        // nodes scale them back, so the scene has its source's size.
        checkNear(scene.worldBounds(), sceneBox(), kPositionStep);
        checkNear(exactWorldBounds(scene), sceneBox(), kPositionStep);
    }
    const Scene source = load("scene.gltf");
    checkNear(source.worldBounds(), sceneBox(), 1e-6);
}

TEST_CASE("quantized: joined under one rotated node, the boxes keep their exact bounds while "
          "the transformed box grows") {
    const Scene source = load("pair.gltf");
    const Scene joined = load("pair-quantize.glb");
    // optimize joined the two boxes into one mesh placed by BoxA's node (30 degrees about y).
    REQUIRE(joined.meshes.size() == 1);
    // BoxA: a unit cube turned 30 degrees about y at x = -1.3 reaches 0.5 (cos 30 + sin 30)
    // to either side; BoxB's top corner is 0.35 + 0.3 sqrt(2).
    const double reach = 0.5 * (std::cos(M_PI / 6.0) + std::sin(M_PI / 6.0));
    CHECK(exactWorldBounds(source).min.x == doctest::Approx(-1.3 - reach).epsilon(1e-9));
    CHECK(exactWorldBounds(source).max.y == doctest::Approx(1.0).epsilon(1e-9));
    checkNear(exactWorldBounds(joined), exactWorldBounds(source), 2e-4);
    // The box of the joined mesh, turned with its node, is looser than the vertices: this is
    // why framing uses the exact bounds (render/core/CameraView.cpp).
    const Aabb loose = joined.worldBounds();
    CHECK(loose.size().z > exactWorldBounds(source).size().z + 0.3);
}

// The box of the scene's instanced node (the one with instances), as the renderer bounds it.
Aabb instancedNodeBounds(const Scene& scene) {
    for (NodeId id : scene.meshNodes())
        if (!scene.node(id).instances.empty())
            return scene.nodeBounds(id);
    FAIL("no instanced node");
    return {};
}

TEST_CASE("quantized: instances with integer TRANSLATION, ROTATION and SCALE bound like "
          "their float copy") {
    const Scene floats = load("instanced.gltf");
    const Scene integers = load("instanced-quantized.gltf");
    // Nine boxes on a 2-unit grid (x and z from -2 to 2), scaled by (1, 0.6, 0.8), (0.8, 1,
    // 0.6) or (0.6, 0.8, 1) in turn per column, the second column turned 90 degrees about y,
    // the third about x: the first column reaches x = -2.5, the third 2 + 0.3, every row
    // z +-0.4 beyond its centre, and the middle column y +-0.5.
    Aabb expected;
    expected.extend(glm::dvec3(-2.5, -0.5, -2.4));
    expected.extend(glm::dvec3(2.3, 0.5, 2.4));
    checkNear(instancedNodeBounds(floats), expected, 1e-6);
    // The integer values decode exactly to the float file's, so the boxes agree to rounding.
    checkNear(instancedNodeBounds(integers), expected, 1e-6);
    checkNear(exactWorldBounds(integers), exactWorldBounds(floats), 1e-6);
    // gltfpack: unsigned short positions, the dequantization in every instance's matrix.
    checkNear(instancedNodeBounds(load("instanced-gltfpack.glb")), expected, 1e-3);
}
