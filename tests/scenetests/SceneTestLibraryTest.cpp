// The GL-free scene-test parts: metrics and heat map, suite parsing and its errors, JUnit XML,
// frame ranges and names, and the path camera's previous frame.

#include "render/image/ImageIo.h"
#include "render/sequence/CameraSource.h"
#include "render/sequence/FrameSequence.h"
#include "render/sequence/ImageComparison.h"
#include "render/sequence/JUnitReport.h"
#include "render/sequence/SceneTestSuite.h"
#include "scenegraph/CameraPathJson.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

using namespace penumbra;

namespace {

RgbaImage8 flat(int width, int height, uint8_t value) {
    RgbaImage8 image{width, height, {}};
    image.pixels.assign(size_t(width) * height * 4, value);
    for (size_t i = 3; i < image.pixels.size(); i += 4)
        image.pixels[i] = 255;
    return image;
}

// A small XML well-formedness check: every tag closes in order, attributes are quoted, '&'
// starts a known entity, and there is one root element. Returns "" or the problem.
std::string xmlProblem(const std::string& xml) {
    std::vector<std::string> open;
    size_t i = 0, roots = 0;
    if (xml.rfind("<?xml", 0) == 0)
        i = xml.find("?>") + 2;
    while (i < xml.size()) {
        if (xml[i] == '&') {
            const size_t end = xml.find(';', i);
            const std::string entity = xml.substr(i, end - i + 1);
            if (entity != "&amp;" && entity != "&lt;" && entity != "&gt;" && entity != "&quot;" &&
                entity != "&apos;")
                return "bad entity at " + std::to_string(i);
            i = end + 1;
        } else if (xml[i] == '<') {
            const size_t end = xml.find('>', i);
            if (end == std::string::npos)
                return "unclosed tag at " + std::to_string(i);
            std::string tag = xml.substr(i + 1, end - i - 1);
            const size_t quotes = std::count(tag.begin(), tag.end(), '"');
            if (quotes % 2 || tag.find('<') != std::string::npos)
                return "bad tag '" + tag + "'";
            if (tag[0] == '/') {
                if (open.empty() || open.back() != tag.substr(1))
                    return "closing '" + tag + "' does not match";
                open.pop_back();
            } else {
                const std::string name = tag.substr(0, tag.find_first_of(" />"));
                if (open.empty())
                    ++roots;
                if (tag.back() != '/')
                    open.push_back(name);
            }
            i = end + 1;
        } else {
            if (xml[i] == '>')
                return "stray '>' at " + std::to_string(i);
            if (open.empty() && !std::isspace(static_cast<unsigned char>(xml[i])))
                return "text outside the root at " + std::to_string(i);
            ++i;
        }
    }
    if (!open.empty())
        return "'" + open.back() + "' is never closed";
    return roots == 1 ? "" : "expected one root element";
}

std::string suiteError(const std::string& text) {
    std::string error;
    CHECK_FALSE(parseSceneTestSuite(text, "/suites/s.json", error));
    return error;
}

} // namespace

TEST_CASE("image comparison of identical images passes with zero error") {
    const RgbaImage8 a = flat(16, 8, 100);
    std::string error;
    const auto result = compareImages(a, a, 0.1, error);
    REQUIRE_MESSAGE(result, error);
    CHECK(result->rmse == 0.0);
    CHECK(std::isinf(result->psnr));
    CHECK(result->pixelsOverThreshold == 0);
    CHECK(result->failures(ComparisonTolerances{}).empty());
}

TEST_CASE("image comparison measures RMSE, PSNR, max difference and the share over threshold") {
    const RgbaImage8 reference = flat(10, 10, 100);
    RgbaImage8 rendered = reference;
    // 5 of 100 pixels off by 51 levels (0.2) in red only; one more off by 5 levels in green.
    for (int p = 0; p < 5; ++p)
        rendered.pixels[size_t(p) * 4] = 151;
    rendered.pixels[50 * 4 + 1] = 105;
    std::string error;
    const auto r = compareImages(rendered, reference, 0.1, error);
    REQUIRE_MESSAGE(r, error);
    const double expectedRmse = std::sqrt((5 * 0.2 * 0.2 + (5 / 255.0) * (5 / 255.0)) / 300.0);
    CHECK(r->rmse == doctest::Approx(expectedRmse).epsilon(1e-3));
    CHECK(r->psnr == doctest::Approx(20.0 * std::log10(1.0 / expectedRmse)).epsilon(1e-3));
    CHECK(r->maxDifference == doctest::Approx(0.2).epsilon(1e-3));
    CHECK(r->pixelsOverThreshold == 5);
    CHECK(r->overThresholdShare() == doctest::Approx(0.05));
    ComparisonTolerances loose;
    loose.maxRmse = 0.1;
    loose.maxOverThreshold = 0.05;
    CHECK(r->failures(loose).empty());
    ComparisonTolerances strict;
    strict.maxRmse = 0.01;
    strict.maxOverThreshold = 0.01;
    strict.minPsnr = 40.0;
    strict.maxDifference = 0.1;
    CHECK(r->failures(strict).size() == 4);
}

TEST_CASE("image comparison with threshold 0 counts every pixel that differs at all") {
    const RgbaImage8 reference = flat(8, 4, 100);
    RgbaImage8 rendered = reference;
    rendered.pixels[3 * 4 + 2] = 101; // one level in blue
    rendered.pixels[9 * 4 + 0] = 97;  // three levels in red
    rendered.pixels[20 * 4 + 3] = 0;  // alpha is not compared
    std::string error;
    const auto r = compareImages(rendered, reference, 0.0, error);
    REQUIRE_MESSAGE(r, error);
    CHECK(r->pixelsOverThreshold == 2);
    CHECK(r->maxLevels() == 3);
    CHECK(r->maxX == 1);
    CHECK(r->maxY == 1);
    CHECK(r->meanDifference == doctest::Approx(4.0 / 255.0 / 96.0).epsilon(1e-4));
}

TEST_CASE("float image comparison measures the values' own differences") {
    RgbaImageF reference;
    reference.width = 4;
    reference.height = 2;
    reference.pixels.assign(4 * 2 * 4, 1.5f);
    RgbaImageF rendered = reference;
    rendered.pixels[5 * 4 + 1] = 4.0f;  // 2.5 over in green: HDR values are not clamped
    rendered.pixels[6 * 4 + 0] = 1.25f; // 0.25 under in red
    std::string error;
    const auto r = compareImages(rendered, reference, 0.0, error);
    REQUIRE_MESSAGE(r, error);
    CHECK(r->pixelsOverThreshold == 2);
    CHECK(r->maxDifference == doctest::Approx(2.5));
    CHECK(r->maxX == 1);
    CHECK(r->maxY == 1);
    CHECK(r->rmse == doctest::Approx(std::sqrt((2.5 * 2.5 + 0.25 * 0.25) / 24.0)));
    const auto loose = compareImages(rendered, reference, 0.5, error);
    REQUIRE_MESSAGE(loose, error);
    CHECK(loose->pixelsOverThreshold == 1);
    RgbaImageF smaller = reference;
    smaller.height = 1;
    smaller.pixels.resize(4 * 4);
    CHECK_FALSE(compareImages(rendered, smaller, 0.0, error));
    CHECK(error == "the render is 4x2 but the reference is 4x1");
}

TEST_CASE("image comparison refuses different sizes") {
    std::string error;
    CHECK_FALSE(compareImages(flat(4, 4, 0), flat(4, 5, 0), 0.1, error));
    CHECK(error == "the render is 4x4 but the reference is 4x5");
}

TEST_CASE("difference heat map marks differing pixels and dims the rest") {
    const RgbaImage8 reference = flat(4, 1, 200);
    RgbaImage8 rendered = reference;
    rendered.pixels[4 * 1] = 203; // small difference: blue
    rendered.pixels[4 * 2] = 0;   // large: red
    const RgbaImage8 map = differenceHeatMap(rendered, reference, 0.1);
    CHECK(map.at(0, 0)[0] == 50); // a quarter of the grey
    CHECK(map.at(0, 0)[0] == map.at(0, 0)[2]);
    CHECK(map.at(1, 0)[2] == 255);
    CHECK(map.at(2, 0)[0] == 255);
    CHECK(map.at(2, 0)[1] == 0);
}

TEST_CASE("reference images that are missing or corrupt give a clear error") {
    std::string error;
    CHECK_FALSE(readReference("/nonexistent/ref.png", error));
    CHECK(error == "/nonexistent/ref.png: reference image not found (run with --update to "
                   "create it)");
    CHECK_FALSE(readReference(PENUMBRA_SCENETEST_DATA "/corrupt.png", error));
    CHECK(error.find("corrupt.png: cannot read the reference image") != std::string::npos);
}

TEST_CASE("png written and read back is the same image") {
    RgbaImage8 image = flat(3, 2, 7);
    image.pixels[5] = 250;
    const auto file = std::filesystem::temp_directory_path() / "penumbra-scenetest-rt.png";
    REQUIRE(writeImage8(file, image).empty());
    std::string error;
    const auto back = readReference(file, error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->pixels == image.pixels);
}

TEST_CASE("the demo suite parses with its defaults merged into each case") {
    std::string error;
    const auto suite = loadSceneTestSuite(PENUMBRA_ASSET_DIR "/suites/demo_suite.json", error);
    REQUIRE_MESSAGE(suite, error);
    CHECK(suite->name == "demo");
    REQUIRE(suite->cases.size() == 3);
    const SceneTestCase& first = suite->cases[0];
    CHECK(first.settings.width == 160);
    CHECK(first.times.size() == 2);
    CHECK(first.referenceFor(1).filename().string() == "file-camera_1.png");
    CHECK(std::filesystem::exists(first.referenceFor(0)));
    CHECK(std::string(toString(suite->cases[1].settings.shadows.pcf)) ==
          toString(PcfMode::Poisson));
}

TEST_CASE("suite errors name the file, the case and the field") {
    const std::string scene = R"("scene": "a.gltf", "reference": "r.png")";
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(, "tiems": [1]}]})") ==
          "/suites/s.json: case 0 (x): unknown field 'tiems' (a typo?)");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "settings": {"pcf": "grid5"}}]})") ==
          "/suites/s.json: case 0 (x): settings: field 'pcf': expected one of \"grid16\", "
          "\"grid4\", \"grid64\", \"hw\", \"nearest\", \"poisson\", got \"grid5\"");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "tolerances": {"maxRmse": 3}}]})") ==
          "/suites/s.json: case 0 (x): tolerances: field 'maxRmse': 3 is outside 0..1");
    CHECK(suiteError(R"({"cases": [{"name": "x", "scene": "a.gltf"}]})") ==
          "/suites/s.json: case 0 (x): field 'reference' is missing");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(}, {"name": "x", )" + scene +
                     "}]}") ==
          "/suites/s.json: case 1 (x): a second case named 'x' (names must be unique)");
    CHECK(suiteError(R"({"cases": [{"name": "a b", )" + scene + "}]}")
              .find("field 'name': 'a b' may only use") != std::string::npos);
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(, "settings": {"width": 0}}]})")
              .find("case 0 (x): settings: width = 0") != std::string::npos);
    CHECK(suiteError("{\"cases\": [").rfind("/suites/s.json: not valid JSON", 0) == 0);
    std::string error;
    CHECK_FALSE(loadSceneTestSuite("/nonexistent/suite.json", error));
    CHECK(error == "/nonexistent/suite.json: cannot open the suite file");
}

TEST_CASE("renderer tolerances: the first entry the GL renderer string contains wins") {
    std::string error;
    const auto suite = parseSceneTestSuite(
        R"({"defaults": {"scene": "a.gltf", "tolerances": {"pixelThreshold": 0.2},
                         "rendererTolerances": [
                             {"renderer": "llvmpipe", "tolerances": {"maxRmse": 0, "maxDifference": 0}},
                             {"renderer": "LLVM", "tolerances": {"maxRmse": 0.5}}]},
            "cases": [{"name": "x", "reference": "x.png", "tolerances": {"maxRmse": 0.005}},
                      {"name": "y", "reference": "y.png",
                       "rendererTolerances": [{"renderer": "NVIDIA", "tolerances": {"maxRmse": 0.02}}]}]})",
        "/suites/s.json", error);
    REQUIRE_MESSAGE(suite, error);
    const SceneTestCase& x = suite->cases[0];
    CHECK(x.tolerances.maxRmse == 0.005);
    const RendererTolerances* llvmpipe = x.tolerancesFor("llvmpipe (LLVM 15.0.6, 256 bits)");
    REQUIRE(llvmpipe);
    CHECK(llvmpipe->renderer == "llvmpipe");
    CHECK(llvmpipe->tolerances.maxRmse == 0.0);
    CHECK(llvmpipe->tolerances.maxDifference == 0.0);
    CHECK(llvmpipe->tolerances.pixelThreshold == 0.2);          // the case's, not overridden
    CHECK(llvmpipe->tolerances.maxOverThreshold == 0.01);       // the default
    CHECK(x.tolerancesFor("LLVMPIPE")->renderer == "llvmpipe"); // any case
    CHECK(x.tolerancesFor("AMD Radeon (radeonsi, LLVM 15.0.6)")->renderer == "LLVM");
    CHECK(x.tolerancesFor("NVIDIA H100 80GB HBM3/PCIe/SSE2") == nullptr);
    // A case's own list replaces the defaults' one.
    const SceneTestCase& y = suite->cases[1];
    CHECK(y.tolerancesFor("llvmpipe (LLVM 15.0.6, 256 bits)") == nullptr);
    REQUIRE(y.tolerancesFor("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
    CHECK(y.tolerancesFor("NVIDIA H100 80GB HBM3/PCIe/SSE2")->tolerances.maxRmse == 0.02);
    CHECK(y.tolerancesFor("NVIDIA H100 80GB HBM3/PCIe/SSE2")->tolerances.pixelThreshold == 0.2);
}

TEST_CASE("renderer tolerances: errors name the entry and the field") {
    const std::string scene = R"("scene": "a.gltf", "reference": "r.png")";
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "rendererTolerances": {"renderer": "llvmpipe"}}]})") ==
          "/suites/s.json: case 0 (x): field 'rendererTolerances': expected an array, got "
          "{\"renderer\":\"llvmpipe\"}");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "rendererTolerances": [{"renderer": "llvmpipe"}]}]})") ==
          "/suites/s.json: case 0 (x): rendererTolerances[0]: needs both 'renderer' and "
          "'tolerances'");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "rendererTolerances": [{"renderer": "", "tolerances": {}}]}]})") ==
          "/suites/s.json: case 0 (x): rendererTolerances[0]: field 'renderer': expected a "
          "non-empty string, got \"\"");
    CHECK(suiteError(R"({"defaults": {"rendererTolerances": [{"renderer": "llvmpipe",
                     "tolerances": {"maxRmse": 2}}]}, "cases": [{"name": "x", )" +
                     scene + "}]}") ==
          "/suites/s.json: defaults: rendererTolerances[0]: tolerances: field 'maxRmse': 2 is "
          "outside 0..1");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene +
                     R"(, "rendererTolerances": [{"renderer": "a", "tolerance": {}}]}]})")
              .find("rendererTolerances[0]: unknown field 'tolerance'") != std::string::npos);
}

TEST_CASE("renderer tolerances: our suites hold llvmpipe, which made their references, to 0") {
    std::string error;
    const auto suite = loadSceneTestSuite(PENUMBRA_ASSET_DIR "/suites/demo_suite.json", error);
    REQUIRE_MESSAGE(suite, error);
    for (const SceneTestCase& c : suite->cases) {
        CAPTURE(c.name);
        const RendererTolerances* exact = c.tolerancesFor("llvmpipe (LLVM 15.0.6, 256 bits)");
        REQUIRE(exact);
        CHECK(exact->tolerances.maxRmse == 0.0);
        CHECK(exact->tolerances.maxOverThreshold == 0.0);
        CHECK(exact->tolerances.maxDifference == 0.0);
        CHECK(c.tolerancesFor("NVIDIA H100 80GB HBM3/PCIe/SSE2") == nullptr);
        CHECK(c.tolerances.maxRmse > 0.0); // other drivers keep the suite's slack
    }
}

TEST_CASE("suite paths resolve against the suite file's folder") {
    std::string error;
    const auto suite = parseSceneTestSuite(
        R"({"defaults": {"scene": "scenes/a.gltf"},
            "cases": [{"name": "x", "path": "p.json", "reference": "refs/x.png", "times": [0, 1, 2]}]})",
        "/suites/s.json", error);
    REQUIRE_MESSAGE(suite, error);
    const SceneTestCase& c = suite->cases[0];
    CHECK(c.scene.string() == "/suites/scenes/a.gltf");
    CHECK(c.cameraPath.string() == "/suites/p.json");
    CHECK(c.referenceFor(2).string() == "/suites/refs/x_2.png");
    CHECK(c.frameName(1) == "t=1");
    CHECK(c.fileStem(2) == "x_2");
}

TEST_CASE("JUnit XML is well-formed and counts passes, failures and errors") {
    std::vector<SceneTestResult> results{
        {"plain", "t=0", SceneTestResult::Outcome::Passed, "", "RMSE 0", 0.5},
        {"odd <name> & \"quotes\"", "t=1", SceneTestResult::Outcome::Failed,
         "RMSE 0.2 > 0.01 & <more>", "details\x01 with a control character", 0.25},
        {"broken", "t=2", SceneTestResult::Outcome::Error, "ref.png: cannot read", "", 0.0},
        {"fine", "t=3", SceneTestResult::Outcome::Passed, "", "", 0.0}};
    const std::string xml = junitXml("demo's", results);
    CHECK(xmlProblem(xml) == "");
    CHECK(xml.find(
              R"(<testsuite name="demo&apos;s" tests="4" failures="1" errors="1" time="0.750">)") !=
          std::string::npos);
    CHECK(xml.find(R"(<failure message="RMSE 0.2 &gt; 0.01 &amp; &lt;more&gt;">)") !=
          std::string::npos);
    CHECK(xml.find(R"(<error message="ref.png: cannot read">)") != std::string::npos);
    CHECK(xml.find('\x01') == std::string::npos);
    // The checker itself rejects broken XML (so the check above can fail).
    CHECK(xmlProblem("<a><b></a></b>") != "");
    CHECK(xmlProblem("<a x=\"1>text & more</a>") != "");
    const auto file = std::filesystem::temp_directory_path() / "penumbra-junit" / "r.xml";
    REQUIRE(writeJUnitReport(file, "demo", results).empty());
    CHECK(std::filesystem::file_size(file) == junitXml("demo", results).size());
}

TEST_CASE("JUnit reports read back as written and merge in order, a missing part an error") {
    const std::vector<SceneTestResult> first{
        {"plain", "t=0", SceneTestResult::Outcome::Passed, "", "RMSE 0 & <fine>", 0.5},
        {"odd \"name\"", "t=1.5", SceneTestResult::Outcome::Failed, "RMSE 0.2 > 0.01",
         "RMSE 0.2; heat map out/odd.diff.png", 0.25}};
    const std::vector<SceneTestResult> second{
        {"broken", "t=2", SceneTestResult::Outcome::Error, "ref.png: cannot read", "", 0.125}};
    const auto folder = std::filesystem::temp_directory_path() / "penumbra-junit-merge";
    std::filesystem::remove_all(folder);
    REQUIRE(writeJUnitReport(folder / "task_0.xml", "demo.x", first).empty());
    REQUIRE(writeJUnitReport(folder / "task_1.xml", "demo.x", second).empty());

    std::string error;
    const std::optional<JUnitReport> back = readJUnitReport(folder / "task_0.xml", error);
    REQUIRE_MESSAGE(back, error);
    CHECK(back->suiteName == "demo.x");
    REQUIRE(back->results.size() == 2);
    for (size_t i = 0; i < 2; ++i) {
        CHECK(back->results[i].caseName == first[i].caseName);
        CHECK(back->results[i].frameName == first[i].frameName);
        CHECK(back->results[i].outcome == first[i].outcome);
        CHECK(back->results[i].message == first[i].message);
        CHECK(back->results[i].details == first[i].details);
        CHECK(back->results[i].seconds == first[i].seconds);
    }

    const JUnitReport merged = mergeJUnitReports(
        {folder / "task_0.xml", folder / "task_9.xml", folder / "task_1.xml"}, "fallback");
    CHECK(merged.suiteName == "demo.x");
    REQUIRE(merged.results.size() == 4);
    CHECK(merged.results[2].caseName == "task_9");
    CHECK(merged.results[2].outcome == SceneTestResult::Outcome::Error);
    CHECK(merged.results[2].message == (folder / "task_9.xml").string() +
                                           ": cannot read the JUnit report (its part of the run "
                                           "did not finish)");
    CHECK(merged.results[3].caseName == "broken");
    // The merged report is the one a single run of all the cases writes, plus the missing part.
    std::vector<SceneTestResult> all = first;
    all.push_back(merged.results[2]);
    all.push_back(second[0]);
    CHECK(junitXml(merged.suiteName, merged.results) == junitXml("demo.x", all));

    std::ofstream(folder / "other.xml") << "<testsuites><testsuite>";
    CHECK_FALSE(readJUnitReport(folder / "other.xml", error));
    CHECK(error == (folder / "other.xml").string() +
                       ": not a JUnit report of penumbra-render (no complete <testsuite>)");
}

TEST_CASE("frame ranges parse A to B, open ends and single frames") {
    std::string error;
    auto range = parseFrameRange("10:19", 100, error);
    REQUIRE(range);
    CHECK(range->first == 10);
    CHECK(range->count() == 10);
    CHECK(parseFrameRange("90:", 100, error)->last == 99);
    CHECK(parseFrameRange(":4", 100, error)->first == 0);
    CHECK(parseFrameRange("7", 100, error)->count() == 1);
    CHECK_FALSE(parseFrameRange("5:100", 100, error));
    CHECK(error == "--frames '5:100': frames 5..100 are not inside the sequence's 0..99");
    CHECK_FALSE(parseFrameRange("9:3", 100, error));
    CHECK_FALSE(parseFrameRange("a:b", 100, error));
    CHECK(error == "--frames 'a:b': expected A:B, A:, :B or A (frame numbers from 0)");
}

TEST_CASE("frame times and names depend only on the frame number") {
    FrameSequence sequence{.start = 1.0, .fps = 30.0, .count = 100};
    CHECK(sequence.timeOf(45) == 1.0 + 45.0 / 30.0);
    CHECK(framesFor(2.0, 30.0, false) == 61); // a clamped path includes its end
    CHECK(framesFor(2.0, 30.0, true) == 60);  // a loop's end is its start
    CHECK(framesFor(0.1, 30.0, false) == 4);
    CHECK(frameFileName("out/frame_%05d.png", 42) == "out/frame_00042.png");
    CHECK(checkFramePattern("f_%04d.png") == "");
    CHECK(checkFramePattern("100%%_%d.png") == "");
    CHECK(checkFramePattern("frame.png") != "");
    CHECK(checkFramePattern("%d_%d.png") != "");
    CHECK(checkFramePattern("%s.png") != "");
}

TEST_CASE("a path camera takes its previous frame from the path at t - dt") {
    std::string error;
    auto path = loadCameraPath(PENUMBRA_ASSET_DIR "/paths/demo_orbit.json", error);
    REQUIRE_MESSAGE(path, error);
    const CameraSource source = CameraSource::fromPath(*path);
    Scene scene;
    const CameraView view = source.viewAt(scene, 2.0, 0.25, 16.0 / 9.0);
    const glm::dmat4 now = path->sample(2.0).worldMatrix();
    const glm::dmat4 before = path->sample(1.75).worldMatrix();
    for (int c = 0; c < 4; ++c) {
        CHECK(glm::length(view.world[c] - now[c]) < 1e-12);
        CHECK(glm::length(view.previousWorld[c] - before[c]) < 1e-12);
    }
    CHECK(view.camera.yfov == doctest::Approx(path->sample(2.0).yfov));
    CHECK(glm::length(view.world[3] - view.previousWorld[3]) > 0.1); // it does move
}

TEST_CASE("shutter motion: the path's and the nodes' matrices at the centred shutter's ends") {
    std::string error;
    auto path = loadCameraPath(PENUMBRA_ASSET_DIR "/paths/demo_orbit.json", error);
    REQUIRE_MESSAGE(path, error);
    Scene scene; // no nodes: only the camera moves
    REQUIRE(scene.finalize() == "");
    const ShutterMotion motion =
        CameraSource::fromPath(*path).shutterMotion(scene, 2.0, 0.25, 0.5, 16.0 / 9.0);
    // Centred on t = 2: open 2 - 0.5 * 0.25 / 2, close 2 + 0.0625.
    CHECK(motion.interval.open == doctest::Approx(1.9375));
    CHECK(motion.interval.close == doctest::Approx(2.0625));
    const glm::dmat4 open = path->sample(1.9375).worldMatrix();
    const glm::dmat4 close = path->sample(2.0625).worldMatrix();
    for (int c = 0; c < 4; ++c) {
        CHECK(glm::length(motion.cameraOpen[c] - open[c]) < 1e-12);
        CHECK(glm::length(motion.cameraClose[c] - close[c]) < 1e-12);
    }
    CHECK(motion.openWorld.empty());

    // A camera node: its own matrices from the evaluated hierarchy.
    Scene withCamera;
    Node cameraNode;
    cameraNode.camera = CameraId{0u};
    withCamera.cameras.emplace_back();
    const NodeId id = withCamera.addNode(cameraNode);
    Animation move;
    AnimationSampler sampler;
    sampler.times = {0.0f, 4.0f};
    sampler.values = {0.0f, 0.0f, 0.0f, 8.0f, 0.0f, 0.0f}; // 2 units per second along +X
    move.samplers.push_back(sampler);
    move.channels.push_back({0, id, AnimationPath::Translation});
    withCamera.animations.push_back(move);
    REQUIRE(withCamera.finalize() == "");
    withCamera.update(2.0);
    const ShutterMotion nodeMotion =
        CameraSource::fromNode(id).shutterMotion(withCamera, 2.0, 0.25, 0.5, 1.0);
    CHECK(nodeMotion.cameraOpen[3].x == doctest::Approx(2.0 * 1.9375));
    CHECK(nodeMotion.cameraClose[3].x == doctest::Approx(2.0 * 2.0625));
    CHECK(nodeMotion.openWorld.size() == 1);
}

TEST_CASE("a suite case's animation field: clip names and indices as --animation") {
    std::string error;
    const auto suite = parseSceneTestSuite(
        R"({"defaults": {"scene": "a.gltf", "animation": "Walk"},
            "cases": [{"name": "walk", "reference": "w.png"},
                      {"name": "second", "animation": 1, "reference": "s.png"},
                      {"name": "two", "animation": "0,Run", "reference": "t.png"},
                      {"name": "plain", "animation": "all", "reference": "p.png"}]})",
        "/suites/s.json", error);
    REQUIRE_MESSAGE(suite, error);
    CHECK(suite->cases[0].animation == "Walk"); // from the defaults
    CHECK(suite->cases[1].animation == "1");
    CHECK(suite->cases[2].animation == "0,Run");
    CHECK(suite->cases[3].animation == "all");
    const std::string scene = R"("scene": "a.gltf", "reference": "r.png")";
    const std::string expected = "/suites/s.json: case 0 (x): field 'animation': expected \"all\", "
                                 "\"none\", a clip index or names and indices separated by commas "
                                 "(\"0,Walk\"), got ";
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(, "animation": -1}]})") ==
          expected + "-1");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(, "animation": ["Walk"]}]})") ==
          expected + "[\"Walk\"]");
    CHECK(suiteError(R"({"cases": [{"name": "x", )" + scene + R"(, "animation": ""}]})") ==
          expected + "\"\"");
}

namespace {

Scene loadSmallBox() {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(PENUMBRA_TEST_DATA "/small_scale/box_7mm.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    scene->update(0.0);
    return std::move(*scene);
}

CameraPath smallOrbit(CameraPathOptions options = {}) {
    std::string error;
    std::optional<CameraPath> loaded =
        loadCameraPath(PENUMBRA_TEST_DATA "/small_scale/orbit_7mm.json", error);
    REQUIRE_MESSAGE(loaded, error);
    options.orientation = loaded->options().orientation;
    std::optional<CameraPath> path = CameraPath::create(loaded->keyframes(), options, error);
    REQUIRE_MESSAGE(path, error);
    return *path;
}

} // namespace

TEST_CASE("a camera path without znear and zfar encloses the scene's bounds, at any size") {
    const Scene scene = loadSmallBox();
    const CameraPath path = smallOrbit();
    CHECK_FALSE(path.options().znear);
    CHECK_FALSE(path.options().zfar);
    for (double t : {0.0, 0.4, 1.0}) {
        CAPTURE(t);
        const CameraView view = CameraSource::fromPath(path).viewAt(scene, t, 1.0 / 30, 1.5);
        // The box's corners from the file: 7 mm, centre (0.003, 0.003, -0.0015).
        const glm::dvec3 centre(0.003, 0.003, -0.0015);
        const double radius = 0.0035 * std::sqrt(3.0);
        const double distance = glm::length(path.sample(t).position - centre);
        CHECK(view.camera.znear == doctest::Approx(distance - 1.5 * radius));
        CHECK(view.camera.zfar == doctest::Approx(distance + 1.5 * radius));
        // Every corner's depth lies between the planes (the old default znear 0.1 clipped all).
        const glm::dmat4 toView = view.view();
        for (int corner = 0; corner < 8; ++corner) {
            const glm::dvec3 p =
                centre +
                0.0035 * glm::dvec3(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
            const double depth = -(toView * glm::dvec4(p, 1.0)).z;
            CHECK(depth > view.camera.znear);
            CHECK(depth < view.camera.zfar);
        }
    }
    // Inside the bounds the near plane stays 1/1000 of the radius away.
    Scene inside;
    REQUIRE(inside.finalize() == "");
    Aabb box;
    box.extend(glm::dvec3(-1.0));
    box.extend(glm::dvec3(1.0));
    const ClipPlanes planes = clipPlanesAround(box, glm::dvec3(0.0));
    CHECK(planes.znear == doctest::Approx(std::sqrt(3.0) * 1e-3));
    CHECK(planes.zfar == doctest::Approx(1.5 * std::sqrt(3.0)));
    CHECK(clipPlanesAround(Aabb{}, glm::dvec3(0.0)).znear == 0.1); // nothing to enclose
}

TEST_CASE("a camera path's own znear and zfar are kept exactly") {
    const Scene scene = loadSmallBox();
    CameraPathOptions options;
    options.znear = 0.0123;
    options.zfar = 4.56;
    const CameraView both = CameraSource::fromPath(smallOrbit(options)).viewAt(scene, 0.5, 0.1, 1);
    CHECK(both.camera.znear == 0.0123);
    CHECK(both.camera.zfar == 4.56);
    // One plane given: the other from the bounds, on its side of the given one.
    options.zfar.reset();
    const CameraView nearOnly =
        CameraSource::fromPath(smallOrbit(options)).viewAt(scene, 0.5, 0.1, 1);
    CHECK(nearOnly.camera.znear == 0.0123);
    const double distance =
        glm::length(smallOrbit().sample(0.5).position - glm::dvec3(0.003, 0.003, -0.0015));
    CHECK(nearOnly.camera.zfar == doctest::Approx(distance + 1.5 * 0.0035 * std::sqrt(3.0)));
    options.znear = 1.0; // beyond the whole scene: far stays beyond near
    CHECK(CameraSource::fromPath(smallOrbit(options)).viewAt(scene, 0.5, 0.1, 1).camera.zfar ==
          2.0);
    // The demo orbit's file sets 0.1 and 100.
    std::string error;
    auto demo = loadCameraPath(PENUMBRA_ASSET_DIR "/paths/demo_orbit.json", error);
    REQUIRE_MESSAGE(demo, error);
    const CameraView view = CameraSource::fromPath(*demo).viewAt(scene, 1.0, 0.1, 1);
    CHECK(view.camera.znear == 0.1);
    CHECK(view.camera.zfar == 100.0);
    // Saved, a path writes only the planes it sets.
    const auto file = std::filesystem::temp_directory_path() / "penumbra-path-planes.json";
    REQUIRE(saveCameraPath(file, smallOrbit()) == "");
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("znear") == std::string::npos);
    CHECK(text.find("zfar") == std::string::npos);
    auto reloaded = loadCameraPath(file, error);
    REQUIRE_MESSAGE(reloaded, error);
    CHECK_FALSE(reloaded->options().znear);
    CHECK_FALSE(reloaded->options().zfar);
}

TEST_CASE("a suite case's variant names a KHR_materials_variants material set") {
    const std::string text = R"({"defaults": {"scene": "a.gltf"}, "cases": [
        {"name": "blue", "variant": "blue", "reference": "b.png"},
        {"name": "file", "reference": "f.png"}]})";
    std::string error;
    const auto suite = parseSceneTestSuite(text, "/suites/s.json", error);
    INFO(error);
    REQUIRE(suite);
    REQUIRE(suite->cases.size() == 2);
    CHECK(suite->cases[0].variant == "blue");
    CHECK(suite->cases[1].variant.empty()); // the file's materials
    CHECK(suiteError(R"({"cases": [{"name": "x", "scene": "a.gltf", "reference": "r.png",
        "variant": 3}]})") ==
          "/suites/s.json: case 0 (x): field 'variant': expected a non-empty string, got 3");
}
