// Every committed reference image passes an independent check (tests/references.json): the
// golden images and the scene-suite references are regenerated from the renderer itself, so on
// their own they keep whatever it does. Each entry names a suite case (the goldens' frames are in
// tests/gl/golden/*_frames.json); this test renders the case's frame, asserts that it renders
// the committed image (difference 0 on llvmpipe, where they are made), and runs the checks the
// entry names against references the renderer's approximations do not make: the accumulated
// motion blur, Embree's shadow rays, three.js's picture of the model. It prints which check each
// image passed and by how much.

#include "GlTestContext.h"
#include "PeerTargets.h"
#include "ThreeJsComparison.h"

#include "render/AccumulationReference.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"
#include "render/sequence/CameraSource.h"
#include "render/sequence/ImageComparison.h"
#include "render/sequence/SceneTestSuite.h"

#include "scenegraph/AnimationSelection.h"
#include "scenegraph/CameraPathJson.h"
#include "scenegraph/GltfLoader.h"

#include <GL/glew.h>
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

using namespace penumbra;
using namespace penumbra::test;

namespace {

const std::filesystem::path kRepository = std::filesystem::path(PENUMBRA_TEST_DATA) / ".." / "..";

nlohmann::json readManifest() {
    std::ifstream in(kRepository / "tests/references.json");
    REQUIRE(in);
    return nlohmann::json::parse(in);
}

bool onLlvmpipe() {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return name && std::string(name).find("llvmpipe") != std::string::npos;
}

// The case's camera, as penumbra-render --suite picks it.
CameraSource caseCamera(const SceneTestCase& c, const Scene& scene) {
    if (!c.cameraPath.empty()) {
        std::string error;
        std::optional<CameraPath> path = loadCameraPath(c.cameraPath, error);
        INFO(error);
        REQUIRE(path);
        return CameraSource::fromPath(std::move(*path));
    }
    const std::vector<NodeId> cameras = scene.cameraNodes();
    if (c.camera < 0 || cameras.empty())
        return CameraSource::framing();
    REQUIRE(size_t(c.camera) < cameras.size());
    return CameraSource::fromNode(cameras[size_t(c.camera)]);
}

struct Bounds {
    int subFrames;
    double minPsnr;
    double maxMisclassified;
};

// One frame of an entry: rendered as the suite renders it, compared with the committed image,
// then checked independently.
void checkFrame(const SceneTestCase& c, size_t index, const std::vector<std::string>& checks,
                const std::string& model, const Bounds& bounds) {
    const std::filesystem::path image = c.referenceFor(index);
    CAPTURE(image.string());
    std::string error;
    const std::optional<RgbaImage8> committed = readReference(image, error);
    INFO(error);
    REQUIRE(committed);

    LoadReport report;
    std::optional<Scene> scene = loadGltf(c.scene, report);
    INFO(report.error);
    REQUIRE(scene);
    // The case's clips, as penumbra-render --suite plays them ("all" by default).
    const std::optional<AnimationSelection> clips =
        parseAnimationSelection(c.animation, scene->animations, error);
    INFO(error);
    REQUIRE(clips);
    applyAnimationSelection(*scene, *clips);
    const CameraSource camera = caseCamera(c, *scene);
    const double time = c.times[index], dt = 1.0 / c.fps;
    const double aspect = double(c.settings.width) / c.settings.height;
    scene->resetHistory();
    scene->update(time - dt);
    scene->update(time);
    const CameraView view = camera.viewAt(*scene, time, dt, aspect);
    Renderer renderer;
    renderer.render(*scene, view, c.settings);
    const std::optional<ImageComparison> same =
        compareImages(renderer.readDisplay(), *committed, 0.1, error);
    INFO(error);
    REQUIRE(same);
    MESSAGE(image.filename().string()
            << " " << c.frameName(index) << ": the description renders it with max difference "
            << same->maxDifference << ", RMSE " << same->rmse);
    if (onLlvmpipe())
        CHECK(same->maxDifference == 0.0); // the references are made on llvmpipe
    else
        MESSAGE("not on llvmpipe: the render is not required to equal the reference; the checks "
                "below run on the committed image where they can");

    for (const std::string& check : checks) {
        if (check == "accumulation") {
            const CameraAtTime cameraAt = [&](const Scene& s, double t) {
                return camera.viewAt(s, t, dt, aspect);
            };
            const RgbaImageF truth = renderAccumulationReference(
                renderer, *scene, cameraAt, c.settings, time, dt, bounds.subFrames);
            const std::optional<ImageComparison> against = compareImages(
                *committed, displayImage(truth, c.settings.exposure, c.settings.toneMapping), 0.1,
                error);
            REQUIRE(against);
            MESSAGE(image.filename().string()
                    << " " << c.frameName(index) << ": accumulation reference (" << bounds.subFrames
                    << " sub-frames): PSNR " << against->psnr
                    << " dB, bound >= " << bounds.minPsnr);
            CHECK(against->psnr >= bounds.minPsnr);
        } else if (check == "embreeShadows") {
            RenderSettings measured = c.settings;
            measured.shadowFactorOutput = true;
            scene->resetHistory();
            scene->update(time - dt);
            scene->update(time);
            renderer.render(*scene, view, measured);
            const ShadowReference truth = traceShadowReference(
                *scene, view, c.settings.width, c.settings.height, renderer.frameLights());
            const ShadowAgreement a = compareShadows(renderer.readShadowFactors(), truth);
            MESSAGE(image.filename().string()
                    << " " << c.frameName(index) << ": Embree shadow reference: "
                    << a.comparedPixels << " px compared, misclassified " << a.misclassifiedPercent
                    << " %, bound <= " << bounds.maxMisclassified);
            CHECK(a.comparedPixels > 0);
            CHECK(a.misclassifiedPercent <= bounds.maxMisclassified);
        } else if (check == "threejs") {
            const auto found = std::find_if(peerCases().begin(), peerCases().end(),
                                            [&](const PeerCase& p) { return p.model == model; });
            REQUIRE_MESSAGE(found != peerCases().end(), "no peer case named '" << model << "'");
            const std::optional<PeerFigures> f = compareWithThreeJs(*found, error);
            INFO(error);
            REQUIRE(f);
            MESSAGE(image.filename().string()
                    << ": three.js comparison of " << model << ": " << f->summary());
            for (const std::string& failure : peerTargetFailures(model, *f, peerKnownGaps()))
                FAIL_CHECK(failure);
        } else {
            FAIL_CHECK("tests/references.json: unknown check '" << check << "'");
        }
    }
}

// Runs the manifest's entries whose suite needs the sample models (or does not); returns the
// images they covered.
std::set<std::filesystem::path> runEntries(bool sampleAssets) {
    const nlohmann::json manifest = readManifest();
    const nlohmann::json& kinds = manifest.at("checks");
    const Bounds bounds{kinds.at("accumulation").at("subFrames").get<int>(),
                        kinds.at("accumulation").at("minPsnr").get<double>(),
                        kinds.at("embreeShadows").at("maxMisclassifiedPercent").get<double>()};
    std::set<std::filesystem::path> covered;
    for (const nlohmann::json& entry : manifest.at("references")) {
        const std::filesystem::path suiteFile = kRepository / entry.at("suite").get<std::string>();
        std::ifstream in(suiteFile);
        std::stringstream text;
        text << in.rdbuf();
        if ((text.str().find("$PENUMBRA_SAMPLE_ASSETS") != std::string::npos) != sampleAssets)
            continue;
        std::string error;
        const std::optional<SceneTestSuite> suite = loadSceneTestSuite(suiteFile, error);
        INFO(error);
        REQUIRE(suite);
        const std::string name = entry.at("case").get<std::string>();
        const auto found = std::find_if(suite->cases.begin(), suite->cases.end(),
                                        [&](const SceneTestCase& c) { return c.name == name; });
        REQUIRE_MESSAGE(found != suite->cases.end(), suiteFile.string()
                                                         << ": no case '" << name << "'");
        const auto checks = entry.at("checks").get<std::vector<std::string>>();
        CHECK(!checks.empty());
        for (size_t i = 0; i < found->times.size(); ++i) {
            checkFrame(*found, i, checks, entry.value("model", ""), bounds);
            covered.insert(std::filesystem::weakly_canonical(found->referenceFor(i)));
        }
    }
    return covered;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("independent checks: the repository's reference images pass theirs") {
        requireGlContext();
        const std::set<std::filesystem::path> covered = runEntries(false);
        CHECK(covered.size() >= 6); // demo.png, the demo suite's four, the consumer's framed.png
    }

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
    TEST_CASE("independent checks: the sample models' reference images pass theirs") {
        requireGlContext();
        setenv("PENUMBRA_SAMPLE_ASSETS", PENUMBRA_SAMPLE_ASSETS, 1); // the suites name it
        const std::set<std::filesystem::path> covered = runEntries(true);
        CHECK(covered.size() >= 9);
    }
#endif

    TEST_CASE("independent checks: every committed reference image has an entry") {
        // Entries are matched by the images their suite cases name, which needs no rendering;
        // a suite that needs the sample models is read with a placeholder folder.
        setenv("PENUMBRA_SAMPLE_ASSETS", "/placeholder", 0);
        const nlohmann::json manifest = readManifest();
        std::set<std::filesystem::path> named;
        for (const nlohmann::json& entry : manifest.at("references")) {
            std::string error;
            const auto suite =
                loadSceneTestSuite(kRepository / entry.at("suite").get<std::string>(), error);
            INFO(error);
            REQUIRE(suite);
            for (const SceneTestCase& c : suite->cases)
                if (c.name == entry.at("case").get<std::string>())
                    for (size_t i = 0; i < c.times.size(); ++i)
                        named.insert(std::filesystem::weakly_canonical(c.referenceFor(i)));
        }
        size_t images = 0;
        for (const nlohmann::json& folder : manifest.at("folders"))
            for (const auto& file :
                 std::filesystem::directory_iterator(kRepository / folder.get<std::string>()))
                if (file.path().extension() == ".png") {
                    ++images;
                    CAPTURE(file.path().string());
                    CHECK(named.count(std::filesystem::weakly_canonical(file.path())) == 1);
                }
        CHECK(images == named.size());
        MESSAGE(images << " committed reference images, each with an independent check");
    }
}
