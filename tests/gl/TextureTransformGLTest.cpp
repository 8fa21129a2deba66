// KHR_texture_transform on the Khronos TextureTransformTest sample: each arrow quad's arrow
// must point at its green "correct" marker, not at the yellow "not applied" or red "opposite
// direction" ones. Rendered small from the front; the arrow's black pixels are found and the
// marker nearest to them must be the green one.

#include "GlTestContext.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 128;
constexpr double kHalfView = 0.75; // world units either side of the quad's centre

struct Marker {
    std::string colour;
    glm::dvec2 position; // world x, y
};

// The node's world position.
glm::dvec2 nodePosition(const Scene& scene, const std::string& name) {
    for (size_t i = 0; i < scene.nodes().size(); ++i)
        if (scene.nodes()[i].name == name)
            return glm::dvec2(scene.worldMatrix(NodeId{i})[3]);
    FAIL("no node named " << name);
    return {};
}

// The smallest distance from a black pixel of the arrow inside the quad to `point`.
double nearestArrowPixel(const RgbaImage8& frame, glm::dvec2 centre, glm::dvec2 point,
                         int& arrowPixels) {
    double nearest = std::numeric_limits<double>::infinity();
    arrowPixels = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const glm::dvec2 world =
                centre +
                glm::dvec2((x + 0.5) / kSize * 2 - 1, 1 - (y + 0.5) / kSize * 2) * kHalfView;
            if (std::abs(world.x - centre.x) > 0.48 || std::abs(world.y - centre.y) > 0.48)
                continue; // the quad is 1 x 1
            const uint8_t* p = frame.at(x, y);
            if (p[0] > 110 || p[1] > 110 || p[2] > 110) // the arrow is black, lit dark grey
                continue;
            ++arrowPixels;
            nearest = std::min(nearest, glm::length(world - point));
        }
    }
    return nearest;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("texture transform: every TextureTransformTest arrow points at its green marker") {
        requireGlContext();
        const std::filesystem::path file =
            std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) /
            "Models/TextureTransformTest/glTF/TextureTransformTest.gltf";
        LoadReport report;
        std::optional<Scene> scene = loadGltf(file, report);
        INFO(report.error);
        REQUIRE(scene);
        scene->update(0.0);

        struct Quad {
            std::string node;
            std::vector<Marker> markers; // the first is the correct one
        };
        const std::vector<Quad> quads = {
            {"Rotation",
             {{"green", nodePosition(*scene, "Rotation - Correct")},
              {"yellow", nodePosition(*scene, "Rotation - Not Supported")},
              {"red", nodePosition(*scene, "Rotation - Error")}}},
            {"Scale",
             {{"green", nodePosition(*scene, "Scale - Correct")},
              {"yellow", nodePosition(*scene, "Scale - Not Supported")}}},
            {"All", {{"green", nodePosition(*scene, "All - Correct")}}},
        };
        for (const Quad& quad : quads) {
            CAPTURE(quad.node);
            const glm::dvec2 centre = nodePosition(*scene, quad.node);
            CameraView view;
            view.camera.type = Camera::Type::Orthographic;
            view.camera.xmag = view.camera.ymag = kHalfView;
            view.camera.znear = 0.1;
            view.camera.zfar = 20.0;
            view.world = glm::translate(glm::dmat4(1.0), glm::dvec3(centre, 5.0));
            view.clearHistory();
            RenderSettings settings;
            settings.width = settings.height = kSize;
            settings.shadows.enabled = false;
            settings.motionBlur.enabled = false;
            settings.ambient = glm::vec3(0.5f);
            Renderer renderer;
            renderer.render(*scene, view, settings);
            const RgbaImage8 frame = renderer.readDisplay();

            int arrowPixels = 0;
            const double toCorrect =
                nearestArrowPixel(frame, centre, quad.markers[0].position, arrowPixels);
            CHECK(arrowPixels > 100); // the arrow is drawn
            // The tip stops just short of the green marker (its half size is 0.05 to 0.075).
            CHECK(toCorrect < 0.16);
            for (size_t i = 1; i < quad.markers.size(); ++i) {
                CAPTURE(quad.markers[i].colour);
                int ignored = 0;
                CHECK(nearestArrowPixel(frame, centre, quad.markers[i].position, ignored) >
                      toCorrect + 0.1);
            }
        }
    }
}
