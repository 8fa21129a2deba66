// The viewer's GL-free parts: the clock, the camera controller, the path recorder and the
// settings panel's model.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "AnimationClock.h"
#include "CameraController.h"
#include "ClipMenu.h"
#include "PathRecorder.h"
#include "SettingsPanelModel.h"

#include "render/core/CameraView.h"
#include "scenegraph/CameraPathJson.h"
#include "scenegraph/GltfLoader.h"
#include "scenegraph/VertexBounds.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <set>

using namespace penumbra;

namespace {

Scene boxScene() {
    Scene scene;
    Mesh mesh;
    Primitive primitive;
    primitive.positions = {{-1, 0, -2}, {3, 2, 1}, {0, 1, 0}};
    primitive.indices = {0, 1, 2};
    mesh.primitives.push_back(primitive);
    mesh.bounds.extend(glm::dvec3(-1, 0, -2));
    mesh.bounds.extend(glm::dvec3(3, 2, 1));
    scene.meshes.push_back(mesh);
    Node node;
    node.mesh = MeshId(size_t(0));
    scene.addNode(node);
    scene.sceneRoots.push_back({"", {NodeId(size_t(0))}});
    REQUIRE(scene.finalize().empty());
    scene.update(0.0);
    return scene;
}

} // namespace

TEST_CASE("AnimationClock plays at speed, pauses, and wraps (reporting the jump)") {
    AnimationClock clock;
    clock.setDuration(2.0);
    CHECK_FALSE(clock.advance(0.5));
    CHECK(clock.time() == doctest::Approx(0.5));
    clock.setSpeed(2.0);
    CHECK_FALSE(clock.advance(0.25));
    CHECK(clock.time() == doctest::Approx(1.0));
    CHECK(clock.advance(0.75)); // 2.5 -> 0.5
    CHECK(clock.time() == doctest::Approx(0.5));
    clock.setSpeed(-1.0);
    CHECK(clock.advance(1.0)); // -0.5 -> 1.5
    CHECK(clock.time() == doctest::Approx(1.5));
    clock.setPlaying(false);
    CHECK_FALSE(clock.advance(10.0));
    CHECK(clock.time() == doctest::Approx(1.5));
}

TEST_CASE("CameraController::frame matches CameraView::framing, and near/far enclose the bounds") {
    const Scene scene = boxScene();
    const double aspect = 400.0 / 240.0;
    CameraController controller;
    controller.frame(exactWorldBounds(scene), aspect); // as ViewerApp frames, and framing does
    const CameraView mine = controller.view(scene.worldBounds());
    const CameraView reference = CameraView::framing(scene, aspect);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            CHECK(mine.world[c][r] == doctest::Approx(reference.world[c][r]).epsilon(1e-9));
    CHECK(mine.camera.znear == doctest::Approx(reference.camera.znear));
    CHECK(mine.camera.zfar == doctest::Approx(reference.camera.zfar));
    CHECK(mine.previousWorld == mine.world); // a cut: no motion from the jump
}

TEST_CASE("CameraController keeps the previous pose until a cut") {
    const Scene scene = boxScene();
    CameraController controller;
    controller.frame(scene.worldBounds(), 1.0);
    controller.commitFrame();
    const glm::dmat4 before = controller.view(scene.worldBounds()).world;
    controller.orbit(40.0, 0.0);
    CameraView moved = controller.view(scene.worldBounds());
    CHECK(moved.previousWorld == before);
    CHECK(moved.world != before);
    controller.cut();
    moved = controller.view(scene.worldBounds());
    CHECK(moved.previousWorld == moved.world);
}

TEST_CASE("CameraController::takeOver keeps another camera's pose") {
    const Scene scene = boxScene();
    CameraController source;
    source.frame(scene.worldBounds(), 1.5);
    source.orbit(100.0, -30.0);
    CameraView view = source.view(scene.worldBounds());
    view.camera.yfov = 0.6;
    CameraController controller;
    controller.takeOver(view, scene.worldBounds());
    const CameraView taken = controller.view(scene.worldBounds());
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            CHECK(taken.world[c][r] == doctest::Approx(view.world[c][r]).epsilon(1e-9));
    CHECK(controller.yfov() == doctest::Approx(0.6));
}

TEST_CASE("PathRecorder: increasing key times, playback through the keys, JSON round trip") {
    const Scene scene = boxScene();
    CameraController camera;
    camera.frame(scene.worldBounds(), 1.0);
    PathRecorder recorder;
    std::string error;
    recorder.add(0.0, camera.view(scene.worldBounds()));
    CHECK_FALSE(recorder.build(error));
    CHECK(error.find("at least 2") != std::string::npos);
    camera.orbit(80.0, 10.0);
    const CameraView second = camera.view(scene.worldBounds());
    recorder.add(0.0, second); // paused: goes one second later
    CHECK(recorder.lastTime() == doctest::Approx(1.0));
    std::optional<CameraPath> path = recorder.build(error);
    REQUIRE_MESSAGE(path, error);
    const glm::dmat4 atSecond = path->sample(1.0).worldMatrix();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            CHECK(atSecond[c][r] == doctest::Approx(second.world[c][r]).epsilon(1e-6));

    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "penumbra-view-recorded-path.json";
    REQUIRE(recorder.save(file.string()).empty());
    std::optional<CameraPath> loaded = loadCameraPath(file, error);
    REQUIRE_MESSAGE(loaded, error);
    CHECK(loaded->keyframes().size() == 2);
    CHECK(loaded->endTime() == doctest::Approx(1.0));
    std::filesystem::remove(file);
}

namespace {

const PanelControl* control(const std::string& key) {
    for (const PanelControl& c : settingsPanelControls())
        if (c.setting->key == key)
            return &c;
    return nullptr;
}

} // namespace

TEST_CASE("the settings panel has every setting but the image size, its widget by type") {
    std::set<std::string> shown;
    for (const PanelControl& c : settingsPanelControls())
        shown.insert(c.setting->key);
    std::set<std::string> expected;
    for (const Setting& s : settingsSchema())
        expected.insert(s.key);
    // The window sets the image size; the references' debug output is no viewer setting; culling
    // and the clustered-light threshold are not wired into the front ends yet.
    for (const char* notShown : {"width", "height", "shadowFactorOutput"})
        expected.erase(notShown);
    CHECK(shown == expected);
    // The ones the panel lacked before the schema.
    for (const char* key : {"shadows.adaptivePcf", "motionBlur.tapsPerPixel", "motionBlur.tileSize",
                            "depth.format", "depth.reversedZ", "skipUnneededWork"})
        CHECK_MESSAGE(control(key), key);

    REQUIRE(control("shadows.adaptivePcf"));
    CHECK(control("shadows.adaptivePcf")->widget == PanelWidget::Checkbox);
    const PanelControl* tiles = control("motionBlur.tileSize");
    REQUIRE(tiles);
    CHECK(tiles->widget == PanelWidget::SliderInt);
    CHECK(tiles->sliderMin == 0.0); // 0 (off) or 4..256
    CHECK(tiles->sliderMax == 256.0);
    const PanelControl* velocity = control("motionBlur.source");
    REQUIRE(velocity);
    CHECK(velocity->widget == PanelWidget::Combo);
    CHECK(velocity->items == std::vector<std::string>{"object", "camera", "shutter"});
    const PanelControl* depth = control("depth.format");
    REQUIRE(depth);
    CHECK(depth->items == std::vector<std::string>{"16", "24", "32f"});
    CHECK(control("ambient")->widget == PanelWidget::ColourEdit);
    CHECK(control("shadows.constantBias")->widget == PanelWidget::SliderFloat);
    CHECK(control("shadows.mapSizePerLight")->widget == PanelWidget::PerLightSize);
    const PanelControl* exposure = control("exposure");
    CHECK(exposure->sliderMin == 0.01); // the useful span of 0..1e6
    CHECK(exposure->sliderMax == 100.0);
    CHECK(exposure->logarithmic);
}

TEST_CASE("panel edits write the settings, inside the schema's range") {
    RenderSettings s;
    const PanelControl& velocity = *control("motionBlur.source");
    CHECK(panelComboIndex(velocity, s) == 0);
    setPanelComboIndex(velocity, s, 2);
    CHECK((s.motionBlur.source == VelocitySource::Shutter));
    const PanelControl& pcf = *control("shadows.pcf");
    CHECK(panelComboIndex(pcf, s) == 2); // grid16, third in the enum
    setPanelComboIndex(pcf, s, 5);
    CHECK((s.shadows.pcf == PcfMode::Nearest));

    const PanelControl& tiles = *control("motionBlur.tileSize");
    setPanelNumber(tiles, s, 1); // between off and 4: the nearer, off
    CHECK(s.motionBlur.tileSize == 0);
    setPanelNumber(tiles, s, 3);
    CHECK(s.motionBlur.tileSize == 4);
    setPanelNumber(tiles, s, 300);
    CHECK(s.motionBlur.tileSize == 256);
    setPanelNumber(*control("depth.reversedZ"), s, 0.0);
    CHECK_FALSE(s.depth.reversedZ);
    setPanelNumber(*control("shadows.poissonRadius"), s, 0.1);
    CHECK(s.shadows.poissonRadius == 0.5f);
    CHECK(s.validate() == "");
}

TEST_CASE("the clip menu: all, none and each clip, with the selection each stands for") {
    LoadReport report;
    const std::optional<Scene> scene = loadGltf(PENUMBRA_TEST_DATA "/animation/clips.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    const std::vector<ClipMenuEntry> entries = clipMenuEntries(scene->animations);
    REQUIRE(entries.size() == 5);
    const char* labels[] = {"all clips", "none (rest pose)", "0: Rise, 1 s", "1: Turn, 2 s",
                            "2: Sink, 1 s"};
    for (size_t i = 0; i < entries.size(); ++i)
        CHECK(entries[i].label == labels[i]);
    CHECK(entries[0].selection == AnimationSelection{});
    CHECK(entries[1].selection == AnimationSelection{false, {}});
    CHECK(entries[3].selection == AnimationSelection{false, {AnimationId{1u}}});
    // Each entry is what --animation says for the same choice.
    std::string error;
    CHECK(entries[3].selection == *parseAnimationSelection("Turn", scene->animations, error));
    CHECK(entries[1].selection == *parseAnimationSelection("none", scene->animations, error));
    CHECK(clipMenuPreview(AnimationSelection{}, entries) == "all clips");
    CHECK(clipMenuPreview(entries[4].selection, entries) == "2: Sink, 1 s");
    // Several clips from the command line have no entry of their own.
    CHECK(clipMenuPreview(*parseAnimationSelection("Sink,0", scene->animations, error), entries) ==
          "clips 2, 0");
    CHECK(clipMenuEntries({}).size() == 2);
}
