// Quantized and compressed files draw as their float originals: each file in tests/data/quantized/
// (written by glTF Transform and gltfpack from the float sources there, README.md) rendered
// like penumbra-render --camera -1 renders it, against its source, on the pixels the model
// covers. Before the primitive bounds came from the dequantized positions, every
// glTF Transform output framed its stored integers (tens of thousands of units across) and
// drew an empty image.

#include "GlTestContext.h"

#include "render/core/CameraView.h"

#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>

using namespace penumbra;
using namespace penumbra::test;

namespace {

const std::filesystem::path kQuantized = std::filesystem::path(PENUMBRA_TEST_DATA) / "quantized";
constexpr int kWidth = 96, kHeight = 54;
const glm::vec4 kBackground(0.5f, 0.2f, 0.7f, 1.0f); // no model pixel has this colour

Scene load(const std::string& name) {
    LoadReport report;
    std::optional<Scene> scene = loadGltf(kQuantized / name, report);
    INFO(report.error);
    REQUIRE(scene);
    scene->update(0.0);
    return std::move(*scene);
}

// As penumbra-render --camera -1: framed on the scene's bounds, default light and settings.
RgbaImage8 render(const std::string& name) {
    requireGlContext();
    const Scene scene = load(name);
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.clearColor = kBackground;
    Renderer renderer;
    renderer.render(scene, CameraView::framing(scene, double(kWidth) / kHeight), settings);
    RgbaImage8 image = renderer.readDisplay();
    dumpImage("quantized-" + name, image);
    return image;
}

struct Agreement {
    size_t modelPixels = 0; // pixels that differ from the background in either image
    double psnr = 0.0;      // dB over those pixels' 8-bit sRGB channels; infinite when equal
};

Agreement compare(const RgbaImage8& a, const RgbaImage8& b) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    const uint8_t* background = a.at(0, 0); // the corners are empty in every framed scene
    REQUIRE(std::equal(background, background + 3, b.at(0, 0)));
    Agreement out;
    double squares = 0.0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool model = false;
            for (int c = 0; c < 3; ++c)
                model = model || std::abs(a.at(x, y)[c] - background[c]) > 3 ||
                        std::abs(b.at(x, y)[c] - background[c]) > 3;
            if (!model)
                continue;
            ++out.modelPixels;
            for (int c = 0; c < 3; ++c) {
                const double d = (a.at(x, y)[c] - b.at(x, y)[c]) / 255.0;
                squares += d * d;
            }
        }
    const double mse = out.modelPixels ? squares / (3.0 * double(out.modelPixels)) : 0.0;
    out.psnr = mse > 0.0 ? 10.0 * std::log10(1.0 / mse) : INFINITY;
    return out;
}

Agreement renderAndCompare(const std::string& source, const std::string& output) {
    const Agreement a = compare(render(source), render(output));
    MESSAGE(output << " against " << source << ": " << a.modelPixels << " model pixels, PSNR "
                   << a.psnr << " dB");
    return a;
}

} // namespace

TEST_CASE("quantized: framing a joined, quantized copy sees it as its original") {
    // pair-quantize.glb holds both boxes in one mesh under BoxA's rotated node, so its
    // transformed box is looser than the boxes (tests/cpu/QuantizedBoundsTest.cpp); framing
    // the vertices puts the camera where the original's is, to the positions' 14-bit step.
    const Scene source = load("pair.gltf");
    const Scene joined = load("pair-quantize.glb");
    const CameraView a = CameraView::framing(source, 16.0 / 9.0);
    const CameraView b = CameraView::framing(joined, 16.0 / 9.0);
    const double distance = glm::length(a.position() - source.worldBounds().center());
    CHECK(glm::length(a.position() - b.position()) < 1e-3 * distance);
    CHECK(std::abs(a.camera.znear - b.camera.znear) < 1e-3 * distance);
    CHECK(std::abs(a.camera.zfar - b.camera.zfar) < 1e-3 * distance);
}

TEST_SUITE("gl") {

    // Floors from measured values on llvmpipe (in the MESSAGE lines; docs/loading.md) less a
    // few dB for other rasterisers. The images before the bounds fix: 7 dB, the model absent.
    TEST_CASE("quantized: glTF Transform's optimize outputs draw as their source") {
        // Positions as normalized shorts scaled back by the nodes, normals as normalized
        // shorts, texture coordinates as normalized unsigned shorts; a mirrored ramp
        // (negative scale) and a shadow on the ground. Measured: identical (infinite) for
        // quantize, 66 dB for meshopt (its filters round the normals differently).
        CHECK(renderAndCompare("scene.gltf", "scene-quantize.glb").psnr >= 50.0);
        CHECK(renderAndCompare("scene.gltf", "scene-meshopt.glb").psnr >= 50.0);
    }

    TEST_CASE("quantized: byte normals and texture coordinates, and gltfpack's integer "
              "positions, draw as their source") {
        // Measured: identical (bytes), 40 dB (gltfpack: 8-bit normals, 12-bit texture
        // coordinates, and meshopt's octahedral normals).
        CHECK(renderAndCompare("scene.gltf", "scene-quantize-bytes.glb").psnr >= 50.0);
        CHECK(renderAndCompare("scene.gltf", "scene-gltfpack.glb").psnr >= 33.0);
    }

    TEST_CASE("quantized: meshes joined under a rotated node are framed as their original") {
        // With the transformed box the camera stood back for a larger, off-centre box and the
        // model moved in the frame: 9 dB. Measured: identical here, 37 dB at 160 x 90 (the
        // 14-bit positions move the camera by a thousandth of a pixel, which can flip a
        // nearest-filtered texel edge).
        CHECK(renderAndCompare("pair.gltf", "pair-quantize.glb").psnr >= 30.0);
    }

    TEST_CASE("quantized: integer instance attributes draw exactly as their float copy") {
        // Every value of instanced-quantized.gltf decodes to the float file's exactly (README:
        // whole translations, scales n/255, right-angle rotations renormalized, positions
        // +-1 under a node scale of 0.5), so the pixels are the same.
        const Agreement exact = renderAndCompare("instanced.gltf", "instanced-quantized.gltf");
        CHECK(exact.modelPixels > 400); // measured 470 of 96 x 54
        CHECK(exact.psnr == INFINITY);
        // gltfpack -c: meshopt-compressed instances, ROTATION as normalized shorts, positions
        // as unsigned shorts with the dequantization in each instance's matrix. Measured: identical
        // here, 49 dB at 160 x 90.
        CHECK(renderAndCompare("instanced.gltf", "instanced-gltfpack.glb").psnr >= 40.0);
    }

    TEST_CASE("instancing: mirrored instances keep their outside out") {
        // Two of the four ramps mirror (an odd number of negative scale factors), one is turned
        // by two. As nodes each draw has its winding; as instances of one node the mirrored
        // ones were drawn with the node's winding, inside out: 12 dB. They are drawn in a
        // second run with the other winding: identical to the nodes (the same float matrices),
        // and gltfpack's meshopt-compressed instances of the nodes 56 dB.
        const Agreement exact = renderAndCompare("mirrored.gltf", "mirrored-instanced.gltf");
        CHECK(exact.modelPixels > 250); // measured 333 of 96 x 54
        CHECK(exact.psnr == INFINITY);
        CHECK(renderAndCompare("mirrored.gltf", "mirrored-gltfpack.glb").psnr >= 45.0);
    }

    TEST_CASE("palette: colours drawn from glTF Transform's palette through TEXCOORD_2") {
        // two-sets-palette.glb: the materials became one palette texture read through a third
        // coordinate set. With only TEXCOORD_0 and _1 drawn, the palette was sampled at the
        // mesh's own coordinates: 8 dB. Measured 49 dB at 160 x 90 (8-bit palette colours).
        CHECK(renderAndCompare("two-sets.gltf", "two-sets-palette.glb").psnr >= 40.0);
    }

} // TEST_SUITE
