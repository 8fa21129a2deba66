// The sequence renderer on a real context: a sub-range of a camera path renders the same bytes
// as the same frames of a full run, in any order, and the same inputs give the same bytes.

#include "apps/render/SequenceRenderer.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "render/sequence/FrameSequence.h"
#include "render/sequence/ImageComparison.h"
#include "scenegraph/CameraPathJson.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

using namespace penumbra;

namespace {

// One context for the process. No context is a failure, never a skip.
void requireContext() {
    static std::unique_ptr<EglContext> context;
    static std::string error;
    if (!context) {
        context = EglContext::tryCreate({}, error);
        if (context)
            error = loadGlFunctions();
    }
    REQUIRE_MESSAGE((context && error.empty()), "no OpenGL 4.5 context: " << error);
}

CameraPath demoPath() {
    std::string error;
    std::optional<CameraPath> path =
        loadCameraPath(PENUMBRA_ASSET_DIR "/paths/demo_orbit.json", error);
    REQUIRE_MESSAGE(path, error);
    return *path;
}

Scene demoScene() {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(PENUMBRA_DEFAULT_SCENE, report);
    REQUIRE_MESSAGE(scene, report.error);
    return std::move(*scene);
}

RenderSettings tinySettings() {
    RenderSettings settings;
    settings.width = 96;
    settings.height = 54;
    settings.shadows.mapSize = 256;
    settings.motionBlur.shutter = 1.0f; // long blur: any stale history would show
    return settings;
}

// Frames `frames` of the path at 6 fps, each rendered by one fresh renderer in the given order.
std::vector<RgbaImage8> render(const CameraSource& camera, const std::vector<int>& frames) {
    Scene scene = demoScene();
    Renderer renderer;
    SequenceRenderer sequence(renderer, scene, camera, tinySettings(), 6.0);
    FrameSequence timing{.start = 0.0, .fps = 6.0, .count = 72};
    std::vector<RgbaImage8> images;
    for (int f : frames)
        images.push_back(sequence.renderAt(timing.timeOf(f)).display);
    return images;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("sequence frames A to B equal the same frames of a full run byte for byte") {
        requireContext();
        for (const CameraSource& camera : {CameraSource::fromPath(demoPath()),
                                           CameraSource::fromNode(demoScene().cameraNodes()[0])}) {
            const std::vector<RgbaImage8> full = render(camera, {0, 1, 2, 3, 4, 5, 6, 7});
            const std::vector<RgbaImage8> part =
                render(camera, {5, 3, 4}); // own order, own process state
            CHECK(part[0].pixels == full[5].pixels);
            CHECK(part[1].pixels == full[3].pixels);
            CHECK(part[2].pixels == full[4].pixels);
            // The frames differ from each other, so equal bytes mean something.
            CHECK(full[3].pixels != full[4].pixels);
        }
    }

    TEST_CASE("sequence rendering is deterministic") {
        requireContext();
        const CameraSource camera = CameraSource::fromPath(demoPath());
        const std::vector<RgbaImage8> first = render(camera, {10, 11});
        const std::vector<RgbaImage8> second = render(camera, {10, 11});
        CHECK(first[0].pixels == second[0].pixels);
        CHECK(first[1].pixels == second[1].pixels);
    }

    TEST_CASE("motion blur along a path follows the frame rate") {
        requireContext();
        // The same time at 6 fps and at 24 fps: the camera moves four times less per frame, so the
        // blurred image is closer to the unblurred one.
        Scene scene = demoScene();
        Renderer renderer;
        RenderSettings unblurred = tinySettings();
        unblurred.motionBlur.enabled = false;
        const CameraSource camera = CameraSource::fromPath(demoPath());
        auto difference = [](const RgbaImage8& a, const RgbaImage8& b) {
            std::string error;
            const std::optional<ImageComparison> c = compareImages(a, b, 0.0, error);
            REQUIRE_MESSAGE(c, error);
            return c->meanDifference;
        };
        const RgbaImage8 sharp =
            SequenceRenderer(renderer, scene, camera, unblurred, 6.0).renderAt(2.0).display;
        const RgbaImage8 slow =
            SequenceRenderer(renderer, scene, camera, tinySettings(), 6.0).renderAt(2.0).display;
        const RgbaImage8 fast =
            SequenceRenderer(renderer, scene, camera, tinySettings(), 24.0).renderAt(2.0).display;
        CHECK(difference(sharp, slow) > 1.5 * difference(sharp, fast));
        MESSAGE("difference to unblurred at 6 fps " << difference(sharp, slow) << ", at 24 fps "
                                                    << difference(sharp, fast));
        CHECK(difference(sharp, fast) > 0.0);
    }

    TEST_CASE("sequence frames with the caller's upload equal those with their own") {
        requireContext();
        Scene scene = demoScene();
        const CameraSource camera = CameraSource::fromPath(demoPath());
        Renderer renderer;
        GpuSceneHandle shared = renderer.upload(scene);
        const RgbaImage8 own =
            SequenceRenderer(renderer, scene, camera, tinySettings(), 6.0).renderAt(1.5).display;
        const RgbaImage8 withShared =
            SequenceRenderer(renderer, scene, shared, camera, tinySettings(), 6.0)
                .renderAt(1.5)
                .display;
        CHECK(withShared.pixels == own.pixels);

        // A handle of another scene (or none) is refused.
        Scene other = demoScene();
        GpuSceneHandle otherUpload = renderer.upload(other);
        const std::string message = "SequenceRenderer: the GPU scene handle is not an upload of "
                                    "the scene it is given with";
        CHECK_THROWS_WITH_AS(
            SequenceRenderer(renderer, scene, otherUpload, camera, tinySettings(), 6.0),
            message.c_str(), std::invalid_argument);
        GpuSceneHandle none;
        CHECK_THROWS_WITH_AS(SequenceRenderer(renderer, scene, none, camera, tinySettings(), 6.0),
                             message.c_str(), std::invalid_argument);
    }

} // TEST_SUITE
