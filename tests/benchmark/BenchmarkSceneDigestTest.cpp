// The generated benchmark scenes pinned value for value: each test builds a scene and compares
// its digest (SceneDigest.h: every node, world matrix, vertex, material, light, camera and
// animation key, hashed by their exact bits) with the one captured before the builders were
// split into steps (issue 15), so any change to what a builder makes fails here, naming the
// part that changed. A builder change that is meant to change a scene updates these values
// (the failure message prints the new digest).

#include "SceneDigest.h"

#include "render/benchmark/BenchmarkScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <sstream>

using namespace penumbra;

namespace {

std::string text(const SceneDigest& digest) {
    std::ostringstream out;
    out << digest;
    return out.str();
}

// FNV-1a of no bytes: the part is empty (no skins, no animations).
constexpr uint64_t kEmptyHash = 0xcbf29ce484222325ull;

void checkDigest(const SceneDigest& actual, const SceneDigest& expected) {
    INFO("the scene's digest now:\n", text(actual));
    CHECK(actual.nodes == expected.nodes);
    CHECK(actual.meshes == expected.meshes);
    CHECK(actual.materials == expected.materials);
    CHECK(actual.textures == expected.textures);
    CHECK(actual.images == expected.images);
    CHECK(actual.cameras == expected.cameras);
    CHECK(actual.lights == expected.lights);
    CHECK(actual.animations == expected.animations);
    CHECK(actual.skins == expected.skins);
    CHECK(actual.hierarchy == expected.hierarchy);
    CHECK(actual.worldMatrices == expected.worldMatrices);
    CHECK(actual.geometry == expected.geometry);
    CHECK(actual.appearance == expected.appearance);
    CHECK(actual.lightsCameras == expected.lightsCameras);
    CHECK(actual.animationKeys == expected.animationKeys);
    CHECK(actual.skinning == expected.skinning);
}

// The motion scene's animations cover 0 .. 4 s; 1.3 s is the benchmark's evaluated frame.
constexpr std::initializer_list<double> kMotionTimes = {0.0, 1.3, 3.9};

CitySceneOptions smallCity() {
    CitySceneOptions options;
    options.buildings = 100;
    options.lights = 16;
    options.shadowedLights = 2;
    return options;
}

} // namespace

TEST_CASE("the motion scene without sample models is exactly the pinned one") {
    std::string error;
    MotionSceneInfo info;
    std::optional<Scene> scene = buildMotionScene({}, error, &info);
    REQUIRE_MESSAGE(scene, error);
    CHECK(info.spinners == 8);
    CHECK(info.skinnedModel.empty());
    CHECK(info.triangles == 10 + 9 * 12);
    // The room, 8 spinners, the dolly, the sun, the camera.
    checkDigest(digestScene(*scene, kMotionTimes), {.nodes = 12,
                                                    .meshes = 4,
                                                    .materials = 4,
                                                    .textures = 1,
                                                    .images = 1,
                                                    .cameras = 1,
                                                    .lights = 1,
                                                    .animations = 10,
                                                    .skins = 0,
                                                    .hierarchy = 0x8ef1cdb8c6e7b2ebull,
                                                    .worldMatrices = 0x7d5265ffb3a81150ull,
                                                    .geometry = 0x3a06760c2e5d3648ull,
                                                    .appearance = 0x12036a5fdc7fa5f7ull,
                                                    .lightsCameras = 0x9cd59ec1381ac2b2ull,
                                                    .animationKeys = 0xf4d238c4ac67bd47ull,
                                                    .skinning = kEmptyHash});
}

// The figures of tests/benchmark/CheckHeldOutMotion.cmake and docs/benchmark.md were measured
// on exactly this scene: a change to it changes them, and must update them with these values.
TEST_CASE("the held-out motion scene is exactly the pinned one") {
    MotionSceneInfo info;
    Scene scene = buildHeldOutMotionScene(&info);
    CHECK(info.spinners == 6);
    CHECK(info.skinnedModel.empty());
    CHECK(info.triangles == 10 + 8 * 12); // the hall; 6 spinners, the lift and the slab
    // The hall, 6 spinners, the lift, the slab, the sun, the camera.
    checkDigest(digestScene(scene, kMotionTimes), {.nodes = 11,
                                                   .meshes = 7,
                                                   .materials = 4,
                                                   .textures = 1,
                                                   .images = 1,
                                                   .cameras = 1,
                                                   .lights = 1,
                                                   .animations = 9,
                                                   .skins = 0,
                                                   .hierarchy = 0x518ba87dc336561eull,
                                                   .worldMatrices = 0xfe030e00ea6c0c3full,
                                                   .geometry = 0x9ae652b3c4ba53f8ull,
                                                   .appearance = 0x12036a5fdc7fa5f7ull,
                                                   .lightsCameras = 0xe37730016a2e7048ull,
                                                   .animationKeys = 0x65e469cb7268044cull,
                                                   .skinning = kEmptyHash});
}

#ifdef PENUMBRA_SAMPLE_ASSETS
// Also pins the Fox as the loader reads Fox.glb: a loader change that alters its data changes
// these values too.
TEST_CASE("the motion scene with its running Fox is exactly the pinned one") {
    std::string error;
    MotionSceneInfo info;
    std::optional<Scene> scene = buildMotionScene(PENUMBRA_SAMPLE_ASSETS, error, &info);
    REQUIRE_MESSAGE(scene, error);
    CHECK(info.skinnedModel == "Fox (Run)");
    CHECK(info.triangles == 10 + 9 * 12 + 576);
    checkDigest(digestScene(*scene, kMotionTimes), {.nodes = 40,
                                                    .meshes = 5,
                                                    .materials = 5,
                                                    .textures = 2,
                                                    .images = 2,
                                                    .cameras = 1,
                                                    .lights = 1,
                                                    .animations = 12,
                                                    .skins = 1,
                                                    .hierarchy = 0x45c59aa957ceb65cull,
                                                    .worldMatrices = 0xe44c5bf677642c5eull,
                                                    .geometry = 0xc3939e92795765b3ull,
                                                    .appearance = 0x23408bd4fae32294ull,
                                                    .lightsCameras = 0x9cd59ec1381ac2b2ull,
                                                    .animationKeys = 0x6593db81b5d3d50aull,
                                                    .skinning = 0xc2be8526dd5f653eull});
}

TEST_CASE("the stress scene at a 10k triangle budget is exactly the pinned one") {
    std::string error;
    StressSceneInfo info;
    std::optional<Scene> scene = buildStressScene(PENUMBRA_SAMPLE_ASSETS, 10'000, error, &info);
    REQUIRE_MESSAGE(scene, error);
    CHECK(info.ducks == 2);
    CHECK(info.foxes == 2);
    CHECK(info.triangles == 2 * 4212 + 2 * 576 + 2);
    checkDigest(digestScene(*scene, {0.0, 1.0}), {.nodes = 69,
                                                  .meshes = 3,
                                                  .materials = 3,
                                                  .textures = 2,
                                                  .images = 2,
                                                  .cameras = 1,
                                                  .lights = 1,
                                                  .animations = 10,
                                                  .skins = 2,
                                                  .hierarchy = 0x1e11425aafcea7e5ull,
                                                  .worldMatrices = 0xf34cb2946b8bd17eull,
                                                  .geometry = 0x4774fce71073e92dull,
                                                  .appearance = 0xaf68b49041fa049cull,
                                                  .lightsCameras = 0x5ec584d357cf5971ull,
                                                  .animationKeys = 0xb4ad67ed3b0fd148ull,
                                                  .skinning = 0x96b2cef1c48c3529ull});
}
#endif

TEST_CASE("a small city (100 buildings, 16 lamps, 2 casting) is exactly the pinned one") {
    CitySceneInfo info;
    Scene city = buildCityScene(smallCity(), &info);
    CHECK(info.buildings == 100);
    CHECK(info.visibleBuildings == 30);
    CHECK(info.lights == 16);
    CHECK(info.extent == 120.0); // 10 cells of 12 m
    // 100 buildings, the ground, the sun, 16 lamps, the camera.
    checkDigest(digestScene(city, {0.0}), {.nodes = 119,
                                           .meshes = 4,
                                           .materials = 4,
                                           .textures = 0,
                                           .images = 0,
                                           .cameras = 1,
                                           .lights = 17,
                                           .animations = 0,
                                           .skins = 0,
                                           .hierarchy = 0xb445f626d5288020ull,
                                           .worldMatrices = 0xd535bed3ed9ec68cull,
                                           .geometry = 0xf7cab8ea267f532cull,
                                           .appearance = 0x8b399b18c0185b7cull,
                                           .lightsCameras = 0xc4b1081eff3a3d51ull,
                                           .animationKeys = kEmptyHash,
                                           .skinning = kEmptyHash});
}

TEST_CASE("the same small city, visible buildings only, is exactly the pinned one") {
    CitySceneOptions options = smallCity();
    options.visibleOnly = true;
    CitySceneInfo info;
    Scene city = buildCityScene(options, &info);
    CHECK(info.buildings == 30);
    CHECK(info.visibleBuildings == 30);
    // The full city's meshes, materials, lights and camera; 30 of its buildings.
    checkDigest(digestScene(city, {0.0}), {.nodes = 49,
                                           .meshes = 4,
                                           .materials = 4,
                                           .textures = 0,
                                           .images = 0,
                                           .cameras = 1,
                                           .lights = 17,
                                           .animations = 0,
                                           .skins = 0,
                                           .hierarchy = 0xed4c52a0420f2e05ull,
                                           .worldMatrices = 0x9853e3d4c805707bull,
                                           .geometry = 0xf7cab8ea267f532cull,
                                           .appearance = 0x8b399b18c0185b7cull,
                                           .lightsCameras = 0xc4b1081eff3a3d51ull,
                                           .animationKeys = kEmptyHash,
                                           .skinning = kEmptyHash});
}

// The pins above are only as good as the digest: one ulp anywhere must change it, in the part
// that holds the value and nowhere else.
TEST_CASE("the scene digest changes with any one value, by one ulp, in that value's part only") {
    std::string error;
    std::optional<Scene> built = buildMotionScene({}, error);
    REQUIRE_MESSAGE(built, error);
    const Scene original = *built;
    Scene copy = original;
    const SceneDigest reference = digestScene(copy, kMotionTimes);
    CHECK(reference.skinning == kEmptyHash);

    auto digestOf = [](Scene scene) { return digestScene(scene, kMotionTimes); };
    Scene vertex = original;
    float& x = vertex.meshes[1].primitives[0].positions[5].x;
    x = std::nextafter(x, 10.0f);
    SceneDigest d = digestOf(vertex);
    CHECK(d.geometry != reference.geometry);
    d.geometry = reference.geometry;
    CHECK(d == reference); // world matrices do not depend on vertices

    // Spinner 3 (a tilted axis): key 7 (1.4 s) is one end of the segment 1.3 s samples; its z.
    Scene key = original;
    float& value = key.animations[3].samplers[0].values[7 * 4 + 2];
    value = std::nextafter(value, 10.0f);
    d = digestOf(key);
    CHECK(d.animationKeys != reference.animationKeys);
    CHECK(d.worldMatrices != reference.worldMatrices); // the spinner's pose between keys moves
    d.animationKeys = reference.animationKeys;
    d.worldMatrices = reference.worldMatrices;
    CHECK(d == reference);

    Scene light = original;
    light.lights[0].intensity = std::nextafter(light.lights[0].intensity, 10.0f);
    d = digestOf(light);
    CHECK(d.lightsCameras != reference.lightsCameras);
    d.lightsCameras = reference.lightsCameras;
    CHECK(d == reference);

    Scene texel = original;
    texel.images[0].pixels[100] ^= 1;
    d = digestOf(texel);
    CHECK(d.appearance != reference.appearance);
    d.appearance = reference.appearance;
    CHECK(d == reference);

    Scene renamed = original;
    renamed.sceneRoots.front().name += "!";
    d = digestOf(renamed);
    CHECK(d.hierarchy != reference.hierarchy);
    d.hierarchy = reference.hierarchy;
    CHECK(d == reference);
}
