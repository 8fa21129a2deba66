// The sequence renderer on a real context: a sub-range of a camera path renders the same bytes
// as the same frames of a full run, in any order, and the same inputs give the same bytes.

#include "apps/render/SequenceRenderer.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "render/sequence/FrameSequence.h"
#include "render/sequence/ImageComparison.h"
#include "scenegraph/CameraPath.h"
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

// Pixels not of the (black) background.
size_t coveredPixels(const RgbaImage8& image) {
    size_t covered = 0;
    for (size_t i = 0; i < image.pixels.size(); i += 4)
        covered += (image.pixels[i] | image.pixels[i + 1] | image.pixels[i + 2]) != 0 ? 1 : 0;
    return covered;
}

// Two look-at keys 2.5 radii from the centre of the scene's bounds, a quarter turn apart.
CameraPath pathAround(const Scene& scene, CameraPathOptions options) {
    const Aabb bounds = scene.worldBounds();
    const glm::dvec3 c = bounds.center();
    const double r = 0.5 * glm::length(bounds.size());
    options.orientation = OrientationBlend::LookAt;
    std::vector<CameraKeyframe> keys(2);
    keys[0].time = 0.0;
    keys[0].position = c + r * glm::dvec3(1.5, 1.0, 1.7);
    keys[1].time = 1.0;
    keys[1].position = c + r * glm::dvec3(1.7, 1.0, -1.5);
    for (CameraKeyframe& key : keys)
        key.target = c;
    std::string error;
    std::optional<CameraPath> path = CameraPath::create(keys, options, error);
    REQUIRE_MESSAGE(path, error);
    return *path;
}

// The frame at t = 0.5 of a path round `scene`: its covered pixels with the planes from the
// bounds, and with the old fixed default planes 0.1 and 1000.
std::pair<size_t, size_t> coverageAroundSmallScene(Scene& scene) {
    scene.update(0.0);
    Renderer renderer;
    GpuSceneHandle upload = renderer.upload(scene);
    RenderSettings settings = tinySettings();
    settings.width = 64;
    settings.height = 48;
    CameraPathOptions oldDefaults;
    oldDefaults.znear = 0.1;
    oldDefaults.zfar = 1000.0;
    auto coverage = [&](const CameraPathOptions& options) {
        SequenceRenderer frames(renderer, scene, upload,
                                CameraSource::fromPath(pathAround(scene, options)), settings, 30.0);
        return coveredPixels(frames.renderAt(0.5).display);
    };
    return {coverage({}), coverage(oldDefaults)};
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("a camera path over a 7 mm model draws it: its planes follow the scene's bounds") {
        requireContext();
        LoadReport report;
        std::optional<Scene> box = loadGltf(PENUMBRA_TEST_DATA "/small_scale/box_7mm.gltf", report);
        REQUIRE_MESSAGE(box, report.error);
        const auto [following, fixed] = coverageAroundSmallScene(*box);
        MESSAGE("box_7mm: " << following << " of 3072 pixels covered, " << fixed
                            << " with znear 0.1");
        CHECK(following > 3072 / 10);
        CHECK(fixed == 0); // the old default near plane lies beyond the whole model
        // The committed path file (no planes either) renders it too, through the command's path.
        std::string error;
        std::optional<CameraPath> file =
            loadCameraPath(PENUMBRA_TEST_DATA "/small_scale/orbit_7mm.json", error);
        REQUIRE_MESSAGE(file, error);
        Renderer renderer;
        RenderSettings settings = tinySettings();
        settings.width = 64;
        settings.height = 48;
        const RgbaImage8 frame =
            SequenceRenderer(renderer, *box, CameraSource::fromPath(*file), settings, 30.0)
                .renderAt(1.0)
                .display;
        MESSAGE("orbit_7mm.json at t = 1: " << coveredPixels(frame) << " of 3072 pixels covered");
        CHECK(coveredPixels(frame) > 3072 / 10);
    }

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
    TEST_CASE("a camera path over MetalRoughSpheresNoTextures (7 mm) draws it") {
        requireContext();
        LoadReport report;
        std::optional<Scene> spheres =
            loadGltf(PENUMBRA_SAMPLE_ASSETS "/Models/MetalRoughSpheresNoTextures/glTF/"
                                            "MetalRoughSpheresNoTextures.gltf",
                     report);
        REQUIRE_MESSAGE(spheres, report.error);
        const auto [following, fixed] = coverageAroundSmallScene(*spheres);
        MESSAGE("MetalRoughSpheresNoTextures: " << following << " of 3072 pixels covered, " << fixed
                                                << " with znear 0.1");
        CHECK(following > 3072 / 10);
        CHECK(fixed == 0);
    }
#endif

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
