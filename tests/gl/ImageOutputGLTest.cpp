// Read-back and image files: PNG holds the display image's bytes, EXR the linear HDR colour, and a
// frame leaves no GL error behind.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "render/image/ImageIo.h"

#include <doctest/doctest.h>

#include <GL/glew.h>

#include <algorithm>
#include <cmath>

using namespace penumbra;
using namespace penumbra::test;

namespace {

struct RenderedFrame {
    RgbaImage8 display;
    RgbaImageF hdr;
};

RenderedFrame renderLitSphere() {
    requireGlContext();
    SceneBuilder builder;
    Material material = matteMaterial({0.9f, 0.4f, 0.2f});
    material.emissiveFactor = {0.0f, 0.0f, 3.0f}; // over 1: only the EXR keeps it
    builder.addMesh(makeSphere(1.0, 32, 16), builder.addMaterial(material), glm::dvec3(0.0));
    Light light;
    light.type = LightType::Directional;
    light.intensity = 3.0f;
    builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.3, -0.5, -1.0)));
    Camera camera;
    camera.znear = 0.5;
    camera.zfar = 10.0;
    const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.0, 0.0, 4.0), glm::dvec3(0.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    RenderSettings settings;
    settings.width = 48;
    settings.height = 32;    // not square: catches row/column mix-ups
    settings.keepHdr = true; // the EXR side
    Renderer renderer;
    renderer.render(scene, cameraNode, settings);
    return {renderer.readDisplay(), renderer.readHdr()};
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("image output: PNG keeps the display bytes, EXR the linear HDR colour") {
        const RenderedFrame frame = renderLitSphere();
        REQUIRE(frame.display.width == 48);
        REQUIRE(frame.display.height == 32);
        const auto folder = std::filesystem::temp_directory_path();
        const auto png = folder / "penumbra-output-test.png";
        const auto exr = folder / "penumbra-output-test.exr";
        const auto jpg = folder / "penumbra-output-test.jpg";
        CHECK(writeImage(png, frame.display, frame.hdr) == "");
        CHECK(writeImage(exr, frame.display, frame.hdr) == "");
        CHECK(writeImage(jpg, frame.display, frame.hdr) == "");
        CHECK(writeImage(folder / "penumbra-output-test.xyz", frame.display, frame.hdr)
                  .find("unknown extension '.xyz'") != std::string::npos);

        std::string error;
        const auto readPng = readImage8(png, error);
        REQUIRE_MESSAGE(readPng, error);
        CHECK(readPng->pixels == frame.display.pixels);
        const auto readJpg = readImage8(jpg, error);
        REQUIRE_MESSAGE(readJpg, error);
        CHECK(readJpg->width == 48);

        const auto readExr = readImageF(exr, error);
        REQUIRE_MESSAGE(readExr, error);
        REQUIRE(readExr->pixels.size() == frame.hdr.pixels.size());
        float brightestBlue = 0.0f;
        for (size_t i = 0; i < frame.hdr.pixels.size(); ++i) {
            // Half floats: 11 significant bits.
            CHECK(readExr->pixels[i] ==
                  doctest::Approx(frame.hdr.pixels[i]).epsilon(1e-3).scale(1e-3));
            if (i % 4 == 2)
                brightestBlue = std::max(brightestBlue, readExr->pixels[i]);
        }
        CHECK(brightestBlue > 2.9f); // linear and unclamped

        // The display image is the HDR colour clamped and sRGB-encoded (default tone mapping).
        const float* hdr = frame.hdr.at(24, 16);
        const uint8_t* ldr = frame.display.at(24, 16);
        for (int k = 0; k < 3; ++k) {
            const double c = std::clamp(double(hdr[k]), 0.0, 1.0);
            const double encoded =
                c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
            CHECK(std::abs(int(ldr[k]) - int(std::lround(encoded * 255))) <= 1);
        }
    }

    TEST_CASE("a frame leaves no OpenGL error") {
        renderLitSphere();
        CHECK(glGetError() == GL_NO_ERROR);
    }

} // TEST_SUITE
