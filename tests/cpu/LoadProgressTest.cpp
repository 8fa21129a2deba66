// LoadProgress: what the loader reports while it runs, and stopping a load early.
#include "scenegraph/LoadProgress.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

using namespace penumbra;

TEST_CASE("load progress: a snapshot holds the stage and its counts") {
    LoadProgress progress;
    CHECK(progress.snapshot().stage == LoadStage::Reading);
    progress.begin(LoadStage::DecodingImages, 5);
    progress.step();
    progress.step();
    progress.step();
    const LoadProgress::Snapshot s = progress.snapshot();
    CHECK(s.stage == LoadStage::DecodingImages);
    CHECK(s.done == 3);
    CHECK(s.total == 5);
    progress.begin(LoadStage::BuildingMeshes, 300'000'000); // more than fits: clamped, not wrapped
    CHECK(progress.snapshot().stage == LoadStage::BuildingMeshes);
    CHECK(progress.snapshot().done == 0);
    CHECK(progress.snapshot().total == (1u << 28) - 1);
    CHECK(std::string(loadStageName(LoadStage::DecodingImages)) == "decoding images");
}

TEST_CASE("load progress: a load ends at Done, and a cancelled one fails with its message") {
    LoadProgress progress;
    LoadOptions options;
    options.progress = &progress;
    LoadReport report;
    std::optional<Scene> scene = loadGltf(PENUMBRA_DEFAULT_SCENE, report, options);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(progress.snapshot().stage == LoadStage::Done);

    // The demo has an image and meshes, so the load meets a checkpoint and stops there.
    LoadProgress cancelled;
    cancelled.requestCancel();
    options.progress = &cancelled;
    LoadReport cancelledReport;
    CHECK_FALSE(loadGltf(PENUMBRA_DEFAULT_SCENE, cancelledReport, options));
    CHECK(cancelledReport.error == std::string(PENUMBRA_DEFAULT_SCENE) + ": loading cancelled");
    CHECK(cancelled.snapshot().stage == LoadStage::Done);
}
