// RenderSettings::textureAnisotropy: stripes running away from a camera that looks along the
// ground at a grazing angle keep their contrast with anisotropic samples, where plain trilinear
// filtering (1) picks a mip level from the footprint's long axis and greys them out; textures
// magnified with NEAREST never get anisotropic filtering (GpuScene's rule).

#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <optional>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kWidth = 128, kHeight = 64;

// A 16x16 texture of one-texel columns, black and white, on a 20 m ground; each texel is
// 0.16 m wide, so near the middle of the view a stripe spans a few pixels across while the
// ground runs away from the camera along the stripes.
Scene stripedGround(Filter magFilter) {
    SceneBuilder builder;
    Image image;
    image.width = image.height = 16;
    for (int y = 0; y < 16; ++y) {
        for (int x = 0; x < 16; ++x) {
            const uint8_t v = x % 2 ? 255 : 0;
            image.pixels.insert(image.pixels.end(), {v, v, v, 255});
        }
    }
    builder.scene.images.push_back(image);
    Texture texture;
    texture.image = ImageId{size_t(0)};
    texture.sampler.magFilter = magFilter;
    builder.scene.textures.push_back(texture);
    Material material = matteMaterial({1.0f, 1.0f, 1.0f});
    material.unlit = true;
    material.baseColorTexture.texture = TextureId{size_t(0)};
    Primitive ground = makePlane(10.0f);
    ground.texcoords[0].clear();
    for (const glm::vec3& p : ground.positions)
        ground.texcoords[0].push_back(glm::vec2(p.x, p.z) / 2.56f);
    builder.addMesh(ground, builder.addMaterial(material), glm::dvec3(0.0));
    Camera camera;
    camera.yfov = 0.8;
    camera.znear = 0.05;
    camera.zfar = 50.0;
    builder.addCamera(camera, glm::dvec3(0.0, 0.5, 6.0), glm::dvec3(0.0, 0.0, -4.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    return scene;
}

RenderSettings settingsWith(int anisotropy) {
    RenderSettings settings;
    settings.width = kWidth;
    settings.height = kHeight;
    settings.motionBlur.enabled = false;
    settings.shadows.enabled = false;
    settings.textureAnisotropy = anisotropy;
    return settings;
}

// The scene as a fresh Renderer (nothing cached) draws it.
RgbaImage8 render(const Scene& scene, int anisotropy) {
    Renderer renderer;
    (void)renderer.render(scene, scene.cameraNodes().front(), settingsWith(anisotropy));
    return renderer.readDisplay();
}

RgbaImage8 renderHandle(Renderer& renderer, GpuSceneHandle& gpuScene, int anisotropy) {
    const Scene& scene = gpuScene.scene();
    (void)renderer.render(gpuScene, CameraView::fromNode(scene, scene.cameraNodes().front()),
                          settingsWith(anisotropy));
    return renderer.readDisplay();
}

// Mean |difference| of horizontally adjacent pixels' green channel over rows [top, bottom).
double rowContrast(const RgbaImage8& image, int top, int bottom) {
    double sum = 0.0;
    size_t count = 0;
    for (int y = top; y < bottom; ++y) {
        for (int x = 1; x < image.width; ++x) {
            const size_t at = (size_t(y) * image.width + x) * 4 + 1;
            sum += std::abs(int(image.pixels[at]) - int(image.pixels[at - 4]));
            ++count;
        }
    }
    return sum / double(count);
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("texture anisotropy: stripes along a grazing ground keep their contrast") {
        requireGlContext();
        const Scene scene = stripedGround(Filter::Linear);
        const RgbaImage8 trilinear = render(scene, 1);
        const RgbaImage8 anisotropic = render(scene, 16);
        dumpImage("anisotropy-1", trilinear);
        dumpImage("anisotropy-16", anisotropic);
        // Rows 32..39 (the horizon is near row 22): there each pixel's footprint is several
        // texels long along the stripes and under one across, so trilinear filtering reads a
        // mip level where the columns have averaged to grey, and 16 samples along the footprint
        // read the finest levels.
        const double flat = rowContrast(trilinear, 32, 40);
        const double sharp = rowContrast(anisotropic, 32, 40);
        MESSAGE("adjacent-pixel contrast in rows 32..39: trilinear " << flat << ", 16 samples "
                                                                     << sharp);
        CHECK(flat < 1.0);
        CHECK(sharp > 8.0);
        // Near the camera the footprint is short either way: both show the stripes.
        CHECK(rowContrast(trilinear, 56, 64) > 15.0);
        CHECK(rowContrast(anisotropic, 56, 64) > 15.0);
    }

    TEST_CASE("texture anisotropy: a NEAREST-magnified texture is never filtered anisotropically") {
        requireGlContext();
        const Scene scene = stripedGround(Filter::Nearest);
        CHECK(render(scene, 1).pixels == render(scene, 16).pixels);
    }

    TEST_CASE("texture anisotropy: a Scene replaced in the same storage gets its own samplers' "
              "anisotropy") {
        requireGlContext();
        // The Scene overload keeps one upload keyed by identity: the second scene, built where
        // the first lived, has another sampler (NEAREST), and the anisotropy changes with it.
        const RgbaImage8 linear1 = render(stripedGround(Filter::Linear), 1);
        const RgbaImage8 nearest16 = render(stripedGround(Filter::Nearest), 16);
        REQUIRE(linear1.pixels != nearest16.pixels);
        Renderer renderer;
        std::optional<Scene> storage;
        storage.emplace(stripedGround(Filter::Linear));
        const Scene* first = &*storage;
        (void)renderer.render(*storage, storage->cameraNodes().front(), settingsWith(1));
        CHECK(renderer.readDisplay().pixels == linear1.pixels);
        storage.reset();
        storage.emplace(stripedGround(Filter::Nearest));
        REQUIRE(&*storage == first);
        (void)renderer.render(*storage, storage->cameraNodes().front(), settingsWith(16));
        CHECK(renderer.readDisplay().pixels == nearest16.pixels);
    }

    TEST_CASE("texture anisotropy: changing it reads the upload's samplers, not the Scene's "
              "texture list edited since") {
        requireGlContext();
        Scene scene = stripedGround(Filter::Linear);
        Renderer renderer;
        GpuSceneHandle gpuScene = renderer.upload(scene);
        CHECK(renderHandle(renderer, gpuScene, 1).pixels == render(scene, 1).pixels);

        SUBCASE("a texture list in new storage, its sampler now NEAREST") {
            // The upload's GL sampler still magnifies linearly, so it takes the anisotropy:
            // the stripes keep their contrast as in the first test (reading the edited list
            // would leave the sampler trilinear, contrast under 1).
            const RgbaImage8 expected = render(scene, 16);
            std::vector<Texture> edited = scene.textures;
            edited[0].sampler.magFilter = Filter::Nearest;
            edited.push_back(edited[0]);
            scene.textures = std::move(edited);
            const RgbaImage8 image = renderHandle(renderer, gpuScene, 16);
            CHECK(rowContrast(image, 32, 40) > 8.0);
            CHECK(image.pixels == expected.pixels);
        }
        SUBCASE("an empty texture list, its storage freed") {
            // The list is empty and its storage freed: reading it per sampler goes through a
            // null pointer (code that did crashed here, SIGSEGV, also under AddressSanitizer).
            // The ground's texture is no longer one of the Scene's, so it is drawn untextured:
            // white, no stripes.
            std::vector<Texture>().swap(scene.textures);
            const RgbaImage8 image = renderHandle(renderer, gpuScene, 16);
            CHECK(rowContrast(image, 32, 40) == 0.0);
            CHECK(rowContrast(image, 56, 64) == 0.0);
            CHECK(image.at(kWidth / 2, kHeight - 1)[1] == 255);
        }
    }

    TEST_CASE("texture anisotropy: the default is 8, and 0 or 17 samples are refused") {
        CHECK(RenderSettings{}.textureAnisotropy == 8);
        RenderSettings settings;
        settings.textureAnisotropy = 0;
        CHECK(settings.validate() == "textureAnisotropy = 0 is outside 1..16");
        settings.textureAnisotropy = 17;
        CHECK(settings.validate() == "textureAnisotropy = 17 is outside 1..16");
    }
}
