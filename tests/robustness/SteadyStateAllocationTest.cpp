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
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

using namespace penumbra;

namespace {

void checkSteadyState(bool skipUnneededWork) {
    auto context = test::makeRobustnessContext();
    LoadReport report;
    auto scene = loadGltf(PENUMBRA_DEFAULT_SCENE, report);
    REQUIRE_MESSAGE(scene, report.error);
    REQUIRE(!scene->animations.empty()); // the frames must differ: an animated scene
    const std::vector<NodeId> cameras = scene->cameraNodes();
    REQUIRE(!cameras.empty());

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
        return renderer.render(*scene, cameras[0], settings);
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
            stats = renderer.render(*scene, cameras[0], settings);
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
