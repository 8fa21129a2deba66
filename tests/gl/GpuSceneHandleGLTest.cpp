// The explicit GPU scene (render/GpuSceneHandle.h): a Scene built in the storage of a freed one
// renders its own pixels (through a handle and through the Scene overload, which keys its
// upload by Scene::identity(), not by address); two handles rendered in turn each give their
// own image and render their shadow maps anew; and the errors for an empty or stale handle.
// Each image is compared with the same scene rendered by a fresh Renderer.

#include "GlTestContext.h"
#include "ImageDifference.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <optional>
#include <stdexcept>
#include <string>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

// A coloured caster over a grey floor under a casting sun, seen from above and in front. The
// two variants differ in the caster's shape, colour and place, so their images differ.
enum class Variant { RedBox, GreenSphere };

Scene makeScene(Variant variant) {
    SceneBuilder builder;
    if (variant == Variant::RedBox)
        builder.addMesh(makeBox(glm::vec3(0.6f)),
                        builder.addMaterial(matteMaterial({0.9f, 0.1f, 0.1f})),
                        glm::dvec3(-0.8, 0.6, 0.0));
    else
        builder.addMesh(makeSphere(0.7, 24, 12),
                        builder.addMaterial(matteMaterial({0.1f, 0.9f, 0.1f})),
                        glm::dvec3(0.9, 0.7, 0.5));
    builder.addMesh(makePlane(4.0f), builder.addMaterial(matteMaterial({0.7f, 0.7f, 0.7f})),
                    glm::dvec3(0.0));
    Light sun;
    sun.type = LightType::Directional;
    sun.intensity = 2.0f;
    builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.4, -1.0, -0.3)));
    Camera camera;
    camera.yfov = 0.9;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    builder.addCamera(camera, glm::dvec3(0.0, 3.0, 5.0), glm::dvec3(0.0, 0.3, 0.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    return scene;
}

CameraView viewOf(const Scene& scene) {
    return CameraView::fromNode(scene, scene.cameraNodes().front());
}

RenderSettings smallSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.enabled = false;
    return settings;
}

// The scene as a fresh Renderer (nothing cached) draws it.
RgbaImage8 freshImage(const Scene& scene) {
    Renderer renderer;
    renderer.render(scene, viewOf(scene), smallSettings());
    return renderer.readDisplay();
}

// Pixels (of 64 x 64) where two images differ.
size_t differingPixels(const RgbaImage8& a, const RgbaImage8& b) {
    return imageDifference(a, b).pixelsOverThreshold;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("GPU scene handle: a Scene built in a freed one's storage renders its own pixels") {
        requireGlContext();
        const RgbaImage8 expectedA = freshImage(makeScene(Variant::RedBox));
        const RgbaImage8 expectedB = freshImage(makeScene(Variant::GreenSphere));
        // The two scenes' images differ enough that stale data would show.
        REQUIRE(differingPixels(expectedA, expectedB) > 200);

        SUBCASE("through the Scene overload") {
            Renderer renderer;
            std::optional<Scene> storage;
            storage.emplace(makeScene(Variant::RedBox));
            const Scene* addressA = &*storage;
            renderer.render(*storage, viewOf(*storage), smallSettings());
            CHECK(differingPixels(renderer.readDisplay(), expectedA) == 0);

            storage.reset();
            storage.emplace(makeScene(Variant::GreenSphere));
            REQUIRE(&*storage == addressA); // the same address: only the identity tells them apart
            const FrameStats stats = renderer.render(*storage, viewOf(*storage), smallSettings());
            CHECK(differingPixels(renderer.readDisplay(), expectedB) == 0);
            CHECK(stats.shadowMapsRendered == 1);
            CHECK(stats.shadowMapsReused == 0);
        }
        SUBCASE("through handles") {
            Renderer renderer;
            std::optional<Scene> storage;
            storage.emplace(makeScene(Variant::RedBox));
            const Scene* addressA = &*storage;
            {
                GpuSceneHandle gpuA = renderer.upload(*storage);
                renderer.render(gpuA, viewOf(*storage), smallSettings());
                CHECK(differingPixels(renderer.readDisplay(), expectedA) == 0);
            }
            storage.reset();
            storage.emplace(makeScene(Variant::GreenSphere));
            REQUIRE(&*storage == addressA);
            GpuSceneHandle gpuB = renderer.upload(*storage);
            const FrameStats stats = renderer.render(gpuB, viewOf(*storage), smallSettings());
            CHECK(differingPixels(renderer.readDisplay(), expectedB) == 0);
            CHECK(stats.shadowMapsRendered == 1);
            CHECK(stats.shadowMapsReused == 0);
        }
    }

    TEST_CASE("GPU scene handle: two handles in turn give their own images and fresh shadow "
              "maps") {
        requireGlContext();
        const Scene sceneA = makeScene(Variant::RedBox);
        const Scene sceneB = makeScene(Variant::GreenSphere);
        const RgbaImage8 expectedA = freshImage(sceneA);
        const RgbaImage8 expectedB = freshImage(sceneB);

        Renderer renderer;
        GpuSceneHandle gpuA = renderer.upload(sceneA);
        GpuSceneHandle gpuB = renderer.upload(sceneB);
        CHECK(gpuA.serial() != gpuB.serial());
        CHECK(&gpuA.scene() == &sceneA);
        for (int round = 0; round < 2; ++round) {
            CAPTURE(round);
            const FrameStats a = renderer.render(gpuA, viewOf(sceneA), smallSettings());
            CHECK(differingPixels(renderer.readDisplay(), expectedA) == 0);
            CHECK(a.shadowMapsRendered == 1);
            CHECK(a.shadowMapsReused == 0);
            const FrameStats b = renderer.render(gpuB, viewOf(sceneB), smallSettings());
            CHECK(differingPixels(renderer.readDisplay(), expectedB) == 0);
            CHECK(b.shadowMapsRendered == 1);
            CHECK(b.shadowMapsReused == 0);
        }
        // The same handle twice keeps its map (so the zeros above were the handle switch), and
        // a moved handle is the same upload.
        const FrameStats again = renderer.render(gpuB, viewOf(sceneB), smallSettings());
        CHECK(again.shadowMapsRendered == 0);
        CHECK(again.shadowMapsReused == 1);
        const uint64_t serialB = gpuB.serial();
        GpuSceneHandle movedB = std::move(gpuB);
        CHECK(movedB.serial() == serialB);
        CHECK(gpuB.empty());
        CHECK(gpuB.serial() == 0);
        const FrameStats moved = renderer.render(movedB, viewOf(sceneB), smallSettings());
        CHECK(moved.shadowMapsReused == 1);
        CHECK(differingPixels(renderer.readDisplay(), expectedB) == 0);
    }

    TEST_CASE("GPU scene handle: an empty handle and a handle whose Scene was replaced are "
              "refused") {
        requireGlContext();
        Renderer renderer;
        GpuSceneHandle empty;
        CHECK_THROWS_WITH_AS(renderer.render(empty, CameraView{}, smallSettings()),
                             "Renderer::render(): the GPU scene handle is empty (default-built or "
                             "moved from); pass one from upload()",
                             std::invalid_argument);
        CHECK_THROWS_WITH_AS(empty.scene(),
                             "GpuSceneHandle::scene(): the handle is empty (default-built or "
                             "moved from): it holds no upload",
                             std::logic_error);

        std::optional<Scene> storage;
        storage.emplace(makeScene(Variant::RedBox));
        GpuSceneHandle stale = renderer.upload(*storage);
        const uint64_t uploaded = storage->identity();
        CHECK(stale.sceneIdentity() == uploaded);
        storage.reset();
        storage.emplace(makeScene(Variant::GreenSphere));
        const std::string expected =
            "Renderer::render(): the handle's Scene was replaced since its upload (identity " +
            std::to_string(uploaded) + " then, " + std::to_string(storage->identity()) +
            " now); upload it again";
        CHECK_THROWS_WITH_AS(renderer.render(stale, viewOf(*storage), smallSettings()),
                             expected.c_str(), std::logic_error);
    }
}
