// A texture that carries its own mip chain (Image::mipLevels, a KTX2 file's levels) is drawn
// with those levels, not with a chain the renderer filters from level 0: a green level 0 whose
// smaller levels are all red draws red when minified and green when magnified, and without
// the chain it draws green both ways.

#include "GlTestContext.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <array>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;
constexpr int kTexture = 64; // 7 levels: 64x64 down to 1x1

// The frame's centre texel of an unlit quad (half-size 0.5) textured with the image, seen
// from `distance` straight on.
std::array<uint8_t, 4> centre(bool ownLevels, double distance) {
    requireGlContext();
    SceneBuilder builder;
    Image image;
    image.width = image.height = kTexture;
    for (int i = 0; i < kTexture * kTexture; ++i)
        image.pixels.insert(image.pixels.end(), {0, 255, 0, 255});
    if (ownLevels)
        for (int size = kTexture / 2; size >= 1; size /= 2) {
            std::vector<uint8_t> red;
            for (int i = 0; i < size * size; ++i)
                red.insert(red.end(), {255, 0, 0, 255});
            image.mipLevels.push_back(std::move(red));
        }
    builder.scene.images.push_back(image);
    Texture texture;
    texture.image = ImageId{0u};
    builder.scene.textures.push_back(texture);
    Material material;
    material.unlit = true;
    material.baseColorTexture.texture = TextureId{0u};
    builder.addMesh(makeQuad(0.5f, 0.0f), builder.addMaterial(material), glm::dvec3(0.0));
    Camera camera;
    camera.yfov = 1.0;
    camera.znear = 0.1;
    camera.zfar = 50.0;
    const NodeId cameraNode =
        builder.addCamera(camera, glm::dvec3(0.0, 0.0, distance), glm::dvec3(0.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    Renderer renderer;
    renderer.render(scene, CameraView::fromNode(scene, cameraNode), settings);
    const RgbaImage8 frame = renderer.readDisplay();
    const uint8_t* texel = frame.at(kSize / 2, kSize / 2);
    return {texel[0], texel[1], texel[2], texel[3]};
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("a texture's own mip levels are the ones drawn when it is minified") {
        // At distance 8 the quad covers about 7 pixels of the 64: 64 texels over 7 pixels is
        // level 3. At 0.6 it fills the frame: level 0, magnified.
        const auto far = centre(true, 8.0);
        CHECK(int(far[0]) > 200);
        CHECK(int(far[1]) < 50);
        const auto near = centre(true, 0.6);
        CHECK(int(near[0]) < 50);
        CHECK(int(near[1]) > 200);
        const auto generated = centre(false, 8.0);
        CHECK(int(generated[0]) < 50);
        CHECK(int(generated[1]) > 200);
    }
}
