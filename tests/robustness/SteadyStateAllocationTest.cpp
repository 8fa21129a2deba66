// Steady state: once a scene is uploaded and its shader variants are built, a frame allocates
// no heap memory and creates no GL object. This executable links the counting operator
// new/delete (render/benchmark/AllocationCounter.h, hence its own program, apart from the other
// robustness tests), renders warm-up frames of the bundled animated scene, then counts over the
// next frames: allocations inside Renderer::render() only (the scene's own update is not the
// renderer's), and GL objects by asking the driver (GlObjectCensus).

#include "GlObjectCensus.h"
#include "RobustnessContext.h"

#include "render/Renderer.h"
#include "render/benchmark/AllocationCounter.h"
#include "render/benchmark/BenchmarkScenes.h"
#include "render/core/CameraView.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <numbers>

using namespace penumbra;

namespace {

// Frames of `path` from its first camera, or (no camera) framing its bounds.
void checkSteadyState(bool skipUnneededWork, const char* path = PENUMBRA_DEFAULT_SCENE) {
    auto context = test::makeRobustnessContext();
    LoadReport report;
    auto scene = loadGltf(path, report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(!scene->animations.empty()); // the frames must differ: an animated scene
    std::vector<NodeId> cameras = scene->cameraNodes();
    scene->update(0.0);
    const CameraView framing = CameraView::framing(*scene, 64.0 / 36.0);
    auto render = [&](Renderer& renderer, const RenderSettings& settings) {
        return cameras.empty() ? renderer.render(*scene, framing, settings)
                               : renderer.render(*scene, cameras[0], settings);
    };

    Renderer renderer(PENUMBRA_SHADER_DIR);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    settings.shadows.mapSize = 256;
    settings.skipUnneededWork = skipUnneededWork;
    const double fps = 30.0;
    int frame = 0;
    auto renderNext = [&] {
        scene->update(frame++ / fps);
        return render(renderer, settings);
    };
    for (int warmUp = 0; warmUp < 4; ++warmUp)
        renderNext();

    constexpr int kFrames = 30;
    const test::GlObjectCensus before = test::takeGlCensus();
    size_t allocations = 0, blurred = 0, mapsRendered = 0, shadowDraws = 0;
    for (int i = 0; i < kFrames; ++i) {
        scene->update(frame++ / fps);
        FrameStats stats;
        {
            AllocationCounter counter;
            stats = render(renderer, settings);
            allocations += counter.count();
        }
        blurred += stats.blurRan ? 1 : 0;
        mapsRendered += stats.shadowMapsRendered;
        shadowDraws += stats.shadowDraws;
    }
    const test::GlObjectCensus after = test::takeGlCensus();
    CHECK_MESSAGE(allocations == 0, allocations << " heap allocations in " << kFrames << " frames");
    CHECK_MESSAGE(after == before, "before: ", before.describe(), "; after: ", after.describe());
    // The frames did real work: the animation moves things, so shadows and blur ran.
    CHECK(blurred > 0);
    CHECK(mapsRendered > 0);
    CHECK(shadowDraws > 0);
}

} // namespace

TEST_CASE("steady state: animated frames allocate no heap memory and no GL object (skipping on)") {
    checkSteadyState(true);
}

TEST_CASE("steady state: animated frames allocate no heap memory and no GL object (skipping off)") {
    checkSteadyState(false);
}

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
// Skinned (joint matrices every frame) and morphed (active weights every frame) models.
TEST_CASE("steady state: a running Fox and a morphing cube allocate nothing per frame") {
    checkSteadyState(true, PENUMBRA_SAMPLE_ASSETS "/Models/Fox/glTF/Fox.gltf");
    checkSteadyState(true, PENUMBRA_SAMPLE_ASSETS
                     "/Models/AnimatedMorphCube/glTF/AnimatedMorphCube.gltf");
}
#endif

// Culling and clustered light lists: a street camera of the generated city turning on the spot,
// so the items in view and the cluster lists change every frame. After one full turn every
// list has met its largest size; the second turn allocates nothing.
TEST_CASE("steady state: a turning camera in the clustered, culled city allocates nothing") {
    auto context = test::makeRobustnessContext();
    CitySceneOptions options;
    options.buildings = 400;
    options.lights = 64;
    options.aspect = 64.0 / 36.0;
    Scene city = buildCityScene(options);
    city.update(0.0);
    const CameraView street = CameraView::fromNode(city, city.cameraNodes().front());
    constexpr int kTurn = 12; // frames per turn
    auto turned = [&](int frame) {
        const double angle = 2.0 * std::numbers::pi * double(frame % kTurn) / kTurn;
        return glm::rotate(street.world, angle, glm::dvec3(0.0, 1.0, 0.0));
    };
    Renderer renderer(PENUMBRA_SHADER_DIR);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    settings.shadows.mapSize = 256;
    auto renderFrame = [&](int frame) {
        CameraView view = street;
        view.world = turned(frame);
        view.previousWorld = turned(frame - 1 + kTurn);
        return renderer.render(city, view, settings);
    };
    for (int frame = 0; frame < kTurn; ++frame)
        renderFrame(frame);
    const test::GlObjectCensus before = test::takeGlCensus();
    size_t allocations = 0, clustered = 0, culled = 0, blurred = 0;
    for (int frame = kTurn; frame < 2 * kTurn; ++frame) {
        FrameStats stats;
        {
            AllocationCounter counter;
            stats = renderFrame(frame);
            allocations += counter.count();
        }
        clustered += stats.clusteredLights ? 1 : 0;
        culled += stats.outOfView > 0 ? 1 : 0;
        blurred += stats.blurRan ? 1 : 0;
    }
    const test::GlObjectCensus after = test::takeGlCensus();
    CHECK_MESSAGE(allocations == 0, allocations << " heap allocations in " << kTurn << " frames");
    CHECK_MESSAGE(after == before, "before: ", before.describe(), "; after: ", after.describe());
    CHECK(clustered == kTurn);
    CHECK(culled == kTurn);
    CHECK(blurred == kTurn);
}

TEST_CASE("steady state: the allocation counter sees an allocation") {
    static int* volatile sink = nullptr; // volatile: the new cannot be optimised away
    size_t seen = 0;
    {
        AllocationCounter counter;
        sink = new int(7);
        seen = counter.count();
    }
    delete sink;
    CHECK(seen == 1);
}

TEST_CASE("steady state: four shadow cascades re-rendered every frame allocate nothing") {
    auto context = test::makeRobustnessContext();
    CitySceneOptions options;
    options.buildings = 400;
    options.lights = 0;
    options.aspect = 64.0 / 36.0;
    Scene city = buildCityScene(options);
    city.update(0.0);
    const CameraView street = CameraView::fromNode(city, city.cameraNodes().front());
    constexpr int kTurn = 12; // frames per turn: each moves every cascade's slice
    auto turned = [&](int frame) {
        const double angle = 2.0 * std::numbers::pi * double(frame % kTurn) / kTurn;
        return glm::rotate(street.world, angle, glm::dvec3(0.0, 1.0, 0.0));
    };
    Renderer renderer(PENUMBRA_SHADER_DIR);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 36;
    settings.shadows.mapSize = 256;
    settings.shadows.cascades = 4;
    auto renderFrame = [&](int frame) {
        CameraView view = street;
        view.world = turned(frame);
        view.previousWorld = turned(frame - 1 + kTurn);
        return renderer.render(city, view, settings);
    };
    for (int frame = 0; frame < kTurn; ++frame)
        renderFrame(frame);
    const test::GlObjectCensus before = test::takeGlCensus();
    size_t allocations = 0, cascadeRenders = 0;
    for (int frame = kTurn; frame < 2 * kTurn; ++frame) {
        FrameStats stats;
        {
            AllocationCounter counter;
            stats = renderFrame(frame);
            allocations += counter.count();
        }
        cascadeRenders += stats.passes.shadow;
    }
    const test::GlObjectCensus after = test::takeGlCensus();
    CHECK_MESSAGE(allocations == 0, allocations << " heap allocations in " << kTurn << " frames");
    CHECK_MESSAGE(after == before, "before: ", before.describe(), "; after: ", after.describe());
    CHECK(cascadeRenders == 4 * kTurn); // every frame rendered all four tiles
}
