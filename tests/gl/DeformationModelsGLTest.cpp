// GPU skinning, morph targets and EXT_mesh_gpu_instancing on the small models committed in
// tests/data/deformation (written by its make_models.mjs), so a clone without the Khronos
// samples tests all three; DeformationGLTest.cpp is the second layer, on the sample models.
// The expected vertices are computed here by hand from the generator's constants (a bend of
// 90 t degrees, weights (t, t / 2), three fixed placements), not from the loaded file: the
// loader, the animation and the GPU path are all under test.

#include "DeformationHelpers.h"
#include "GlTestContext.h"
#include "StabilityHelpers.h"

#include "render/Renderer.h"
#include "render/core/CameraView.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

using namespace penumbra;
using namespace penumbra::test;

namespace {

Scene loadModel(const char* name) {
    const std::filesystem::path path =
        std::filesystem::path(PENUMBRA_TEST_DATA) / "deformation" / name;
    LoadReport report;
    std::optional<Scene> scene = loadGltf(path, report);
    INFO(path.string() << ": " << report.error);
    REQUIRE(scene);
    return std::move(*scene);
}

// skinned.gltf at time t: rows below y = 1 stay, rows above turn about (0, 1, 0) by 90 t
// degrees about +z, the row at y = 1 is half of each.
glm::dvec3 bentRibbon(const glm::dvec3& rest, double t) {
    const double angle = 0.5 * std::numbers::pi * std::clamp(t, 0.0, 1.0);
    const auto upper = [&](const glm::dvec3& p) {
        const double a = p.x, b = p.y - 1.0;
        return glm::dvec3(a * std::cos(angle) - b * std::sin(angle),
                          1.0 + a * std::sin(angle) + b * std::cos(angle), 0.0);
    };
    if (rest.y < 1.0)
        return rest;
    if (rest.y > 1.0)
        return upper(rest);
    return 0.5 * rest + 0.5 * upper(rest);
}

// morphed.gltf at time t: weights (t, t / 2) on the top row's lift and the right column's push.
glm::dvec3 morphedRibbon(const glm::dvec3& rest, double t) {
    const double w0 = std::clamp(t, 0.0, 1.0), w1 = 0.5 * w0;
    glm::dvec3 p = rest;
    if (rest.y == 1.0)
        p += w0 * glm::dvec3(0.0, 0.6, 0.0);
    if (rest.x == 0.5)
        p += w1 * glm::dvec3(0.4, 0.0, 0.3);
    return p;
}

// instanced.gltf at time t: the node at (t, 0, -1), then instance i's T x R x S.
glm::dvec3 placedSquare(const glm::dvec3& rest, size_t instance, double t) {
    const glm::dvec3 translations[3] = {{-1.5, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.5, 0.2, 0.0}};
    const glm::dquat rotations[3] = {
        glm::dquat(1.0, 0.0, 0.0, 0.0),
        glm::angleAxis(std::numbers::pi / 4.0, glm::dvec3(0.0, 0.0, 1.0)),
        glm::angleAxis(std::numbers::pi / 6.0, glm::dvec3(0.0, 1.0, 0.0))};
    const glm::dvec3 scales[3] = {{1.0, 1.0, 1.0}, {0.5, 0.5, 0.5}, {0.8, 1.2, 1.0}};
    const glm::dvec3 node(std::clamp(t, 0.0, 1.0), 0.0, -1.0);
    return node + translations[instance] + rotations[instance] * (scales[instance] * rest);
}

using ExpectedPosition =
    std::function<glm::dvec3(const glm::dvec3& rest, size_t instance, double t)>;

struct Comparison {
    double maxPositionError = 0.0, maxVelocityError = 0.0;
    double maxDeformation = 0.0, maxVelocity = 0.0; // so the pose and the motion are real
    size_t vertices = 0, instances = 0;
};

glm::dvec2 ndc(const glm::dvec4& clip) {
    return glm::dvec2(clip) / clip.w;
}

// The model's one draw at t1 after a frame at t0: phong.vert's world positions against
// `expected` at t1, its velocities (NDC) against the projected difference of `expected` at t0
// and t1, for every instance and vertex.
Comparison compareDraw(Scene& scene, double t0, double t1, const ExpectedPosition& expected) {
    scene.resetHistory();
    scene.update(t0);
    scene.update(t1);
    GpuScene gpuScene(scene);
    const FrameContext frame = lookingFrame({0.3, 1.0, 6.0}, {0.0, 0.8, -0.5});
    PreparedFrame prepared;
    prepareFrame(gpuScene, frame, prepared);
    REQUIRE(prepared.draws.items.size() == 1);
    const DrawItem& item = prepared.draws.items.front();
    const CapturedVertices captured = captureVertices(gpuScene, prepared.deformation, item, frame);
    const Primitive& primitive = *item.primitive->source;
    const size_t n = primitive.positions.size();
    Comparison c;
    c.instances = std::max<size_t>(item.instanceCount, 1);
    REQUIRE(captured.position.size() == n * c.instances);
    const glm::dmat4 viewProjection = frame.viewProjection();
    for (size_t i = 0; i < c.instances; ++i)
        for (size_t v = 0; v < n; ++v) {
            const glm::dvec3 rest(primitive.positions[v]);
            const glm::dvec3 now = expected(rest, i, t1), before = expected(rest, i, t0);
            const glm::dvec3 gpu = glm::dvec3(captured.position[i * n + v]) + frame.cameraPosition;
            c.maxPositionError = std::max(c.maxPositionError, glm::length(gpu - now));
            c.maxDeformation =
                std::max(c.maxDeformation, glm::length(now - expected(rest, i, 0.0)));
            const glm::dvec2 velocity = ndc(viewProjection * glm::dvec4(now, 1.0)) -
                                        ndc(viewProjection * glm::dvec4(before, 1.0));
            const glm::dvec2 gpuVelocity = ndc(glm::dvec4(captured.clip[i * n + v])) -
                                           ndc(glm::dvec4(captured.previousClip[i * n + v]));
            c.maxVelocity = std::max(c.maxVelocity, glm::length(velocity));
            c.maxVelocityError = std::max(c.maxVelocityError, glm::length(gpuVelocity - velocity));
            ++c.vertices;
        }
    MESSAGE(c.vertices << " vertices in " << c.instances << " instance(s): position error "
                       << c.maxPositionError << ", velocity error " << c.maxVelocityError << " of "
                       << c.maxVelocity << " NDC");
    return c;
}

// The rest positions are the generator's grid (so the hand-made expectations apply).
void requireGrid(const Scene& scene, const std::vector<double>& xs, const std::vector<double>& ys) {
    const Primitive& p = scene.meshes.at(0).primitives.at(0);
    REQUIRE(p.positions.size() == xs.size() * ys.size());
    for (size_t v = 0; v < p.positions.size(); ++v) {
        CAPTURE(v);
        CHECK(p.positions[v].x == doctest::Approx(xs[v % xs.size()]));
        CHECK(p.positions[v].y == doctest::Approx(ys[v / xs.size()]));
        CHECK(p.positions[v].z == 0.0f);
    }
}

} // namespace

TEST_SUITE("deformation") {
    TEST_CASE("deformation models: GPU skinning bends the generated ribbon as computed by hand") {
        requireGlContext();
        Scene scene = loadModel("skinned.gltf");
        requireGrid(scene, {-0.2, 0.2}, {0.0, 0.5, 1.0, 1.5, 2.0});
        const Comparison c =
            compareDraw(scene, 0.4, 0.5,
                        [](const glm::dvec3& p, size_t, double t) { return bentRibbon(p, t); });
        CHECK(c.maxDeformation > 0.5); // the tip turned 45 degrees: 0.77 from its rest position
        CHECK(c.maxPositionError < 1e-5);
        CHECK(c.maxVelocity > 1e-2);
        CHECK(c.maxVelocityError < 1e-3 * c.maxVelocity + 1e-6);
    }

    TEST_CASE("deformation models: GPU morphing adds the generated ribbon's weighted targets") {
        requireGlContext();
        Scene scene = loadModel("morphed.gltf");
        requireGrid(scene, {-0.5, 0.0, 0.5}, {0.0, 0.5, 1.0});
        const Comparison c =
            compareDraw(scene, 0.4, 0.5,
                        [](const glm::dvec3& p, size_t, double t) { return morphedRibbon(p, t); });
        CHECK(c.maxDeformation > 0.3); // the top row lifted by 0.3, the right column pushed
        CHECK(c.maxPositionError < 1e-5);
        CHECK(c.maxVelocity > 1e-2);
        CHECK(c.maxVelocityError < 1e-3 * c.maxVelocity + 1e-6);
    }

    TEST_CASE("deformation models: instanced squares land at node x T x R x S, in one draw") {
        requireGlContext();
        Scene scene = loadModel("instanced.gltf");
        requireGrid(scene, {-0.5, 0.5}, {0.0, 1.0});
        const Comparison c = compareDraw(scene, 0.4, 0.5, placedSquare);
        CHECK(c.instances == 3);
        CHECK(c.maxDeformation > 0.4); // the node slid 0.5 along x by t = 0.5
        CHECK(c.maxPositionError < 1e-5);
        CHECK(c.maxVelocity > 1e-3);
        CHECK(c.maxVelocityError < 1e-3 * c.maxVelocity + 1e-6);
    }

    TEST_CASE("deformation models: the bent ribbon and the squares cover the pixels their "
              "hand-computed poses project to") {
        requireGlContext();
        const int size = 64;
        const glm::vec4 background(0.25f, 0.5f, 0.75f, 1.0f);
        RenderSettings settings = plainSettings(size, size);
        settings.defaultLight = true;
        settings.clearColor = background;
        CameraView camera;
        camera.world = glm::inverse(
            glm::lookAt(glm::dvec3(0.0, 1.0, 5.0), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(0, 1, 0)));
        camera.camera.yfov = 0.9;
        camera.camera.znear = 0.1;
        camera.camera.zfar = 100.0;
        camera.clearHistory();
        // The pixel a world point projects to, computed here (a standard perspective: x and y
        // do not depend on how the renderer maps depth).
        const glm::dmat4 viewProjection =
            glm::perspective(0.9, 1.0, 0.1, 100.0) * glm::inverse(camera.world);
        const auto covered = [&](const RgbaImageF& image, const glm::dvec3& world) {
            const glm::dvec2 p =
                (ndc(viewProjection * glm::dvec4(world, 1.0)) * 0.5 + 0.5) * double(size);
            const int x = std::clamp(int(p.x), 0, size - 1);
            const int y = std::clamp(size - 1 - int(p.y), 0, size - 1);
            const float* pixel = image.at(x, y);
            return std::abs(pixel[0] - background.r) + std::abs(pixel[1] - background.g) +
                       std::abs(pixel[2] - background.b) >
                   1e-3f;
        };
        Renderer renderer;
        {
            Scene ribbon = loadModel("skinned.gltf");
            ribbon.update(1.0); // bent by 90 degrees: the upper half points along -x
            renderer.render(ribbon, camera, settings);
            const RgbaImageF image = renderer.readUnblurredHdr();
            dumpImage("deformation-model-skinned", renderer.readDisplay());
            const glm::dvec3 upperMiddle = bentRibbon({0.0, 1.75, 0.0}, 1.0); // (-0.75, 1, 0)
            CHECK(upperMiddle.x == doctest::Approx(-0.75));
            CHECK(covered(image, upperMiddle));
            CHECK(covered(image, bentRibbon({0.0, 0.4, 0.0}, 1.0))); // the lower half stays
            CHECK_FALSE(covered(image, {0.0, 1.75, 0.0}));           // where the rest pose was
        }
        {
            Scene squares = loadModel("instanced.gltf");
            squares.update(1.0); // the node at (1, 0, -1)
            renderer.forgetScene();
            renderer.render(squares, camera, settings);
            const RgbaImageF image = renderer.readUnblurredHdr();
            dumpImage("deformation-model-instanced", renderer.readDisplay());
            for (size_t i = 0; i < 3; ++i) {
                CAPTURE(i);
                CHECK(covered(image, placedSquare({0.0, 0.5, 0.0}, i, 1.0)));
            }
            // Where the first square was before the node slid (t = 0) is background now.
            CHECK_FALSE(covered(image, placedSquare({0.0, 0.5, 0.0}, 0, 0.0)));
        }
    }
}
