// Whole frames against committed golden images: the bundled demo scene and two Khronos sample
// models. Regenerate every golden with one command (then review the PNGs, and run the
// independent checks of tests/references.json, ReferenceImagesGLTest, in the same commit):
//
//     PENUMBRA_UPDATE_GOLDENS=1 ctest --test-dir build -R golden
//
// Tolerance, per 8-bit channel, keyed by the GL renderer string (kDriverTolerances): 0 on
// llvmpipe, which the goldens are made on and which renders these frames bit-identically; a
// stated slack for other drivers, whose rasterisers may resolve a silhouette or a shadow-map
// texel edge on the other side of a pixel centre (one pixel flips fully, hence the max), while a
// real regression moves many pixels (the shadow-less demo frame below is 4x over the loose mean).

#include "GlTestContext.h"

#include "render/image/ImageIo.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <GL/glew.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>

using namespace penumbra;
using namespace penumbra::test;

namespace {

// The loose tolerance: a driver's own rounding of edges, never a moved shadow or object.
constexpr int kMaxThreshold = 80;
constexpr double kMeanThreshold = 0.3;

struct DriverTolerance {
    const char* rendererContains; // matched case-insensitively in GL_RENDERER
    int max;                      // largest channel difference, levels
    double mean;                  // mean channel difference, levels
    const char* reason;
};

// One row per driver with a stated slack; the first match wins. Only llvmpipe has been measured
// (the CI driver): the hardware rows hold the loose tolerance until someone measures them on
// that GPU and writes the figure here.
const DriverTolerance kDriverTolerances[] = {
    {"llvmpipe", 0, 0.0,
     "Mesa's llvmpipe made the goldens and draws them bit-identically (measured max 0, mean 0 "
     "on all three, Mesa 22.3.6, LLVM 15)"},
    {"NVIDIA", kMaxThreshold, kMeanThreshold,
     "not measured: hardware rasterisation and filtering round edges differently"},
    {"Radeon", kMaxThreshold, kMeanThreshold,
     "not measured: hardware rasterisation and filtering round edges differently"},
    {"Intel", kMaxThreshold, kMeanThreshold,
     "not measured: hardware rasterisation and filtering round edges differently"},
};

std::string lowerCase(std::string text) {
    std::transform(text.begin(), text.end(), text.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return text;
}

// The row for `renderer`, or nullptr for a driver without one.
const DriverTolerance* driverTolerance(const std::string& renderer) {
    for (const DriverTolerance& row : kDriverTolerances)
        if (lowerCase(renderer).find(lowerCase(row.rendererContains)) != std::string::npos)
            return &row;
    return nullptr;
}

struct Tolerance {
    int max;
    double mean;
};

// The current context's tolerance; an unknown driver gets the loose one, with a note.
Tolerance currentTolerance() {
    const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string renderer = name ? name : "";
    if (const DriverTolerance* row = driverTolerance(renderer)) {
        MESSAGE("golden tolerance for " << renderer << ": max " << row->max << ", mean "
                                        << row->mean << " (" << std::string(row->reason) << ")");
        return {row->max, row->mean};
    }
    MESSAGE("golden tolerance: no stated slack for the renderer '"
            << renderer << "': using the loose max " << kMaxThreshold << ", mean " << kMeanThreshold
            << " (add a row to kDriverTolerances once measured)");
    return {kMaxThreshold, kMeanThreshold};
}
// Box/glTF-Draco against Box/glTF (measured on llvmpipe: see the test).
constexpr size_t kDracoPixels = 24; // of 96 x 96; measured 12, all single silhouette pixels
constexpr double kDracoMean = 0.1;  // measured 0.059

struct GoldenCase {
    std::string name; // golden file: tests/gl/golden/<name>.png
    std::filesystem::path scene;
    int width, height;
    double time;
    std::function<void(RenderSettings&)> adjust;
};

// Renders like penumbra-render: previous frame at time - 1/30, first camera or framing.
RgbaImage8 renderCase(const GoldenCase& c) {
    requireGlContext();
    LoadReport report;
    std::optional<Scene> scene = loadGltf(c.scene, report);
    INFO(report.error);
    REQUIRE(scene);
    scene->update(c.time - 1.0 / 30.0);
    scene->update(c.time);
    RenderSettings settings;
    settings.width = c.width;
    settings.height = c.height;
    if (c.adjust)
        c.adjust(settings);
    const auto cameras = scene->cameraNodes();
    const CameraView view = cameras.empty()
                                ? CameraView::framing(*scene, double(c.width) / c.height)
                                : CameraView::fromNode(*scene, cameras[0]);
    Renderer renderer;
    renderer.render(*scene, view, settings);
    return renderer.readDisplay();
}

struct Difference {
    int max = 0;
    double mean = 0.0;
};

Difference compare(const RgbaImage8& a, const RgbaImage8& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    Difference d;
    double sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) {
        if (i % 4 == 3)
            continue; // alpha is 1 everywhere
        const int delta = std::abs(int(a.pixels[i]) - int(b.pixels[i]));
        d.max = std::max(d.max, delta);
        sum += delta;
    }
    d.mean = sum / (double(a.pixels.size()) * 0.75);
    return d;
}

void checkGolden(const GoldenCase& c) {
    const RgbaImage8 image = renderCase(c);
    const std::filesystem::path golden =
        std::filesystem::path(PENUMBRA_GOLDEN_DIR) / (c.name + ".png");
    if (std::getenv("PENUMBRA_UPDATE_GOLDENS")) {
        CHECK(writeImage8(golden, image) == "");
        MESSAGE("updated " << golden.string());
        return;
    }
    std::string error;
    const std::optional<RgbaImage8> expected = readImage8(golden, error);
    INFO(error << " (regenerate with PENUMBRA_UPDATE_GOLDENS=1 ctest -R golden)");
    REQUIRE(expected);
    const Difference d = compare(image, *expected);
    MESSAGE(c.name << ": max " << d.max << ", mean " << d.mean);
    const Tolerance tolerance = currentTolerance();
    if (d.max > tolerance.max || d.mean > tolerance.mean) {
        const auto actual = std::filesystem::temp_directory_path() / (c.name + "-actual.png");
        const std::string writeError = writeImage8(actual, image);
        MESSAGE(
            (writeError.empty() ? "wrote the differing frame to " + actual.string() : writeError));
    }
    CHECK(d.max <= tolerance.max);
    CHECK(d.mean <= tolerance.mean);
}

GoldenCase demoCase() {
    return {"demo", PENUMBRA_DEFAULT_SCENE, 320, 180, 1.0, nullptr};
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("golden: the bundled demo scene (shadows, Phong, motion blur)") {
        checkGolden(demoCase());
    }

    TEST_CASE("golden: the tolerance is keyed by the renderer string") {
        REQUIRE(driverTolerance("llvmpipe (LLVM 15.0.6, 256 bits)"));
        CHECK(driverTolerance("llvmpipe (LLVM 15.0.6, 256 bits)")->max == 0);
        CHECK(driverTolerance("llvmpipe (LLVM 15.0.6, 256 bits)")->mean == 0.0);
        CHECK(driverTolerance("LLVMPIPE")->max == 0);
        REQUIRE(driverTolerance("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
        CHECK(driverTolerance("NVIDIA H100 80GB HBM3/PCIe/SSE2")->max == kMaxThreshold);
        CHECK(driverTolerance("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
        CHECK(driverTolerance("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
        CHECK(driverTolerance("softpipe") == nullptr);
        CHECK(driverTolerance("") == nullptr);
    }

    TEST_CASE("golden: the loose tolerance still catches a frame without shadows") {
        GoldenCase c = demoCase();
        c.adjust = [](RenderSettings& s) { s.shadows.enabled = false; };
        const RgbaImage8 image = renderCase(c);
        std::string error;
        const std::optional<RgbaImage8> expected =
            readImage8(std::filesystem::path(PENUMBRA_GOLDEN_DIR) / "demo.png", error);
        INFO(error);
        REQUIRE(expected);
        const Difference d = compare(image, *expected);
        MESSAGE("demo without shadows: max " << d.max << ", mean " << d.mean);
        CHECK(d.max > kMaxThreshold);
        CHECK(d.mean > kMeanThreshold);
    }

#ifdef PENUMBRA_HAVE_SAMPLE_ASSETS
    TEST_CASE("golden: BoxTextured (sRGB base colour texture, default light)") {
        checkGolden({"BoxTextured",
                     std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) /
                         "Models/BoxTextured/glTF/BoxTextured.gltf",
                     128, 128, 0.0, nullptr});
    }

    TEST_CASE("golden: LightsPunctualLamp (five point lights in the cube array, ACES)") {
        checkGolden({"LightsPunctualLamp",
                     std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) /
                         "Models/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf",
                     160, 160, 0.0, [](RenderSettings& s) {
                         s.toneMapping = ToneMapping::Aces;
                         s.exposure = 0.1f;
                     }});
    }

    TEST_CASE("Box/glTF-Draco renders the image of Box/glTF") {
        const auto models = std::filesystem::path(PENUMBRA_SAMPLE_ASSETS) / "Models/Box";
        const RgbaImage8 plain =
            renderCase({"Box", models / "glTF/Box.gltf", 96, 96, 0.0, nullptr});
        const RgbaImage8 draco =
            renderCase({"Box-Draco", models / "glTF-Draco/Box.gltf", 96, 96, 0.0, nullptr});
        const Difference d = compare(plain, draco);
        size_t differing = 0; // pixels with a channel more than 8 levels apart
        for (size_t i = 0; i < plain.pixels.size(); i += 4)
            for (size_t c = 0; c < 3; ++c)
                if (std::abs(int(plain.pixels[i + c]) - int(draco.pixels[i + c])) > 8) {
                    ++differing;
                    break;
                }
        MESSAGE("Box vs Box-Draco: max " << d.max << ", mean " << d.mean << ", " << differing
                                         << " pixels differ by more than 8 levels");
        // Draco quantized the positions to 11 bits (the box is 0.1% larger: 0.50049 for 0.5)
        // and the normals to 7: a few silhouette pixels flip, the rest agrees.
        CHECK(differing <= kDracoPixels);
        CHECK(d.mean <= kDracoMean);
    }
#endif

} // TEST_SUITE
