// SceneLoadJob: the viewer's load off the UI thread gives what loadGltf gives, reports its
// progress while it runs, and can be stopped.
#include "SceneLoadJob.h"

#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <thread>

using namespace penumbra;

TEST_CASE("scene load job: the same scene and warnings as loading on the calling thread") {
    LoadReport direct;
    const std::optional<Scene> expected = loadGltf(PENUMBRA_DEFAULT_SCENE, direct);
    REQUIRE(expected);

    SceneLoadJob job(PENUMBRA_DEFAULT_SCENE);
    job.wait();
    REQUIRE(job.finished());
    CHECK(job.report().error.empty());
    CHECK(job.report().warnings == direct.warnings);
    std::optional<Scene> loaded = job.takeScene();
    REQUIRE(loaded);
    CHECK(loaded->nodes().size() == expected->nodes().size());
    CHECK(loaded->meshes.size() == expected->meshes.size());
    CHECK(loaded->images.size() == expected->images.size());
    CHECK(loaded->lights.size() == expected->lights.size());
    CHECK(job.progress().stage == LoadStage::Done);
}

TEST_CASE("scene load job: a file that does not load gives the loader's error") {
    const std::string missing =
        (std::filesystem::temp_directory_path() / "penumbra-no-such-file.gltf").string();
    SceneLoadJob job(missing);
    job.wait();
    CHECK_FALSE(job.takeScene());
    CHECK(job.report().error.rfind(missing + ": ", 0) == 0);
}

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
TEST_CASE("scene load job: progress is seen from the calling thread, and a cancel stops it") {
    const std::string helmet =
        std::string(PENUMBRA_SAMPLE_ASSETS) + "/Models/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
    REQUIRE_MESSAGE(std::filesystem::exists(helmet), helmet);
    {
        // Five 2048x2048 images take seconds to decode: this thread stays free meanwhile and
        // sees the counted stages go by, never past their totals.
        SceneLoadJob job(helmet);
        bool sawImages = false;
        while (!job.finished()) {
            const LoadProgress::Snapshot s = job.progress();
            CHECK((s.total == 0 ? s.done == 0 : s.done <= s.total));
            sawImages |= s.stage == LoadStage::DecodingImages && s.total == 5;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        CHECK(sawImages);
        CHECK(job.report().error.empty());
        CHECK(job.takeScene());
    }
    {
        SceneLoadJob job(helmet);
        job.cancel();
        job.wait();
        CHECK_FALSE(job.takeScene());
        CHECK(job.report().error == helmet + ": loading cancelled");
    }
}
#endif
