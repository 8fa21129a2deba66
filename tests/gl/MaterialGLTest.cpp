// Material and geometry features of the main pass: sRGB textures with KHR_texture_transform,
// vertex colours, alpha mask and blend order, normal maps and mirrored (negative-scale) nodes.

#include "GlTestContext.h"
#include "ImageDifference.h"
#include "PhongReference.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

// A camera at +Z looking at a unit quad (x, y in [-1, 1]) that fills the image exactly.
NodeId addFrontCamera(SceneBuilder& builder) {
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    return builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
}

Material unlit(const glm::vec4& color) {
    Material m;
    m.baseColorFactor = color;
    m.unlit = true;
    return m;
}

RenderSettings plainSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    return settings;
}

RgbaImage8 renderScene(Scene& scene, NodeId camera, const RenderSettings& settings) {
    scene.update(0.0);
    Renderer renderer;
    renderer.render(scene, CameraView::fromNode(scene, camera), settings);
    return renderer.readDisplay();
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("material: sRGB base colour texture with KHR_texture_transform round-trips exactly") {
        requireGlContext();
        SceneBuilder builder;
        // A 2x1 image: sRGB 128 grey on the left, sRGB (200, 60, 20) on the right.
        Image image;
        image.width = 2;
        image.height = 1;
        image.pixels = {128, 128, 128, 255, 200, 60, 20, 255};
        image.colorSpace = ColorSpace::Srgb;
        builder.scene.images.push_back(image);
        Texture texture;
        texture.image = ImageId{0u};
        texture.sampler.magFilter = Filter::Nearest;
        texture.sampler.minFilter = Filter::Nearest;
        texture.sampler.mipFilter = MipFilter::None;
        builder.scene.textures.push_back(texture);
        Material material = unlit(glm::vec4(1.0f));
        material.baseColorTexture.texture = TextureId{0u};
        material.baseColorTexture.transform.offset = {0.5f, 0.0f}; // swaps the halves (repeat)
        const MaterialId id = builder.addMaterial(material);
        builder.addMesh(makeQuad(1.0f, 0.0f), id, glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        // Left half now shows the right texel and the other way round, with the sRGB values the
        // image holds (decoded to linear by the texture, encoded again by the display pass).
        const uint8_t* left = frame.at(kSize / 4, kSize / 2);
        const uint8_t* right = frame.at(3 * kSize / 4, kSize / 2);
        CHECK(int(left[0]) == 200);
        CHECK(int(left[1]) == 60);
        CHECK(int(left[2]) == 20);
        CHECK(int(right[0]) == 128);
        CHECK(int(right[1]) == 128);
        CHECK(int(right[2]) == 128);
    }

    TEST_CASE(
        "material: vertex colours multiply the base colour and alpha mask cuts at the cutoff") {
        requireGlContext();
        SceneBuilder builder;
        const MaterialId background = builder.addMaterial(unlit({0.0f, 0.0f, 1.0f, 1.0f}));
        builder.addMesh(makeQuad(1.0f, -1.0f), background, glm::dvec3(0.0));
        Material masked = unlit({1.0f, 1.0f, 1.0f, 1.0f});
        masked.alphaMode = AlphaMode::Mask;
        masked.alphaCutoff = 0.5f;
        Primitive quad = makeQuad(1.0f, 0.0f);
        // Red, alpha 0 on the left edge and 1 on the right: the left half is cut away.
        quad.colors = {{1, 0, 0, 0}, {1, 0, 0, 1}, {1, 0, 0, 1}, {1, 0, 0, 0}};
        builder.addMesh(quad, builder.addMaterial(masked), glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        const uint8_t* left = frame.at(kSize / 4, kSize / 2);
        const uint8_t* right = frame.at(3 * kSize / 4, kSize / 2);
        CHECK(int(left[0]) == 0); // the blue background shows through
        CHECK(int(left[2]) == 255);
        CHECK(int(right[0]) == 255); // opaque red (alpha ignored once it passes the cutoff)
        CHECK(int(right[2]) == 0);
    }

    TEST_CASE("material: blended primitives are sorted back to front") {
        requireGlContext();
        SceneBuilder builder;
        builder.addMesh(makeQuad(1.0f, -1.0f), builder.addMaterial(unlit({0, 0, 1, 1})),
                        glm::dvec3(0.0));
        Material green = unlit({0, 1, 0, 0.5f}), red = unlit({1, 0, 0, 0.5f});
        green.alphaMode = red.alphaMode = AlphaMode::Blend;
        // Added near first, so only sorting gets the order right.
        builder.addMesh(makeQuad(1.0f, 0.5f), builder.addMaterial(green), glm::dvec3(0.0));
        builder.addMesh(makeQuad(1.0f, 0.0f), builder.addMaterial(red), glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        // Linear: blue, then red over it at 0.5, then green over that at 0.5.
        const glm::dvec3 expected = glm::dvec3(0, 1, 0) * 0.5 +
                                    (glm::dvec3(1, 0, 0) * 0.5 + glm::dvec3(0, 0, 1) * 0.5) * 0.5;
        const uint8_t* pixel = frame.at(kSize / 2, kSize / 2);
        for (int k = 0; k < 3; ++k)
            CHECK(std::abs(int(pixel[k]) - encodeSrgb8(expected[k])) <= 1);
    }

    TEST_CASE("material: a normal map tilts the shading normal as the tangent frame says") {
        requireGlContext();
        SceneBuilder builder;
        // One texel: tangent-space normal (0.6, 0, 0.8), i.e. tilted towards the tangent (+X).
        Image image;
        image.width = image.height = 1;
        image.pixels = {uint8_t(std::lround((0.6 * 0.5 + 0.5) * 255)), 128,
                        uint8_t(std::lround((0.8 * 0.5 + 0.5) * 255)), 255};
        builder.scene.images.push_back(image);
        Texture texture;
        texture.image = ImageId{0u};
        builder.scene.textures.push_back(texture);
        Material material = matteMaterial({0.8f, 0.8f, 0.8f});
        material.normalTexture.texture = TextureId{0u};
        Primitive quad = makeQuad(1.0f, 0.0f);
        quad.tangents.assign(4, glm::vec4(1, 0, 0, 1));
        const MaterialId id = builder.addMaterial(material);
        builder.addMesh(quad, id, glm::dvec3(0.0));
        Light light;
        light.type = LightType::Directional;
        light.intensity = 2.0f;
        // Light from +X and the front: the tilted normal faces it more than the flat one.
        builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(-1.0, 0.0, -1.0)));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        RenderSettings settings = plainSettings();
        settings.ambient = glm::vec3(0.0f);
        const RgbaImage8 frame = renderScene(scene, camera, settings);

        // The texel as the GPU decodes it (8-bit, linear), then TBN with T = +X, B = +Y, N = +Z.
        glm::dvec3 n(image.pixels[0] / 255.0 * 2 - 1, image.pixels[1] / 255.0 * 2 - 1,
                     image.pixels[2] / 255.0 * 2 - 1);
        n = glm::normalize(n);
        const PhongLight phong = toPhongLight(light, scene.worldMatrix(scene.lightNodes()[0]));
        const glm::dvec3 position(0.0), eye(0.0, 0.0, 5.0);
        // Orthographic: the view direction is +Z everywhere; evaluate at the centre pixel.
        const glm::dvec3 expected =
            evaluatePhong(toPhongMaterial(material), {phong}, glm::dvec3(0.0), position, n,
                          position + glm::dvec3(0, 0, 1), SpotFalloff::Smooth);
        const glm::dvec3 flat =
            evaluatePhong(toPhongMaterial(material), {phong}, glm::dvec3(0.0), position,
                          glm::dvec3(0, 0, 1), position + glm::dvec3(0, 0, 1), SpotFalloff::Smooth);
        (void)eye;
        const uint8_t* pixel = frame.at(kSize / 2, kSize / 2);
        CHECK(encodeSrgb8(expected.r) > encodeSrgb8(flat.r) + 10); // the map makes a difference
        CHECK(std::abs(int(pixel[0]) - encodeSrgb8(expected.r)) <= 2);
    }

    TEST_CASE("geometry: a mirrored node (negative scale) keeps its outside faces") {
        requireGlContext();
        auto renderBox = [](double scaleX) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f}));
            builder.addMesh(makeBox(glm::vec3(0.5f)), id, glm::dvec3(0.0),
                            glm::dvec3(scaleX, 1.0, 1.0));
            Light light;
            light.type = LightType::Directional;
            light.intensity = 2.0f;
            builder.addLight(light, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.3, -0.5, -1.0)));
            Camera camera;
            camera.yfov = 0.8;
            camera.znear = 0.1;
            camera.zfar = 20.0;
            const NodeId cameraNode =
                builder.addCamera(camera, glm::dvec3(1.5, 1.2, 2.5), glm::dvec3(0.0));
            Scene scene = builder.finish();
            RenderSettings settings = plainSettings();
            settings.shadows.enabled = true;
            return renderScene(scene, cameraNode, settings);
        };
        const RgbaImage8 normal = renderBox(1.0), mirrored = renderBox(-1.0);
        // The box is symmetric, so mirroring it must not change the picture; wrong winding would
        // cull the visible faces and show the inside instead.
        CHECK(imageDifference(normal, mirrored).maxLevels() <= 2);
    }

    TEST_CASE("geometry: a scene 5e6 units from the origin renders like the same scene at it") {
        requireGlContext();
        // Camera-relative rendering: world matrices stay double until the camera's position is
        // subtracted, so float precision (0.5 units at 5e6) never reaches the GPU.
        auto renderAt = [](const glm::dvec3& offset) {
            SceneBuilder builder;
            const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f}));
            builder.addMesh(makeSphere(1.0, 48, 24), id, offset);
            builder.addMesh(makePlane(3.0f), id, offset + glm::dvec3(0.0, -1.0, 0.0));
            Light spot;
            spot.type = LightType::Spot;
            spot.intensity = 30.0f;
            spot.outerConeAngle = 0.5f;
            spot.innerConeAngle = 0.3f;
            builder.addLight(
                spot, aimAlong(offset + glm::dvec3(0.5, 4.0, 1.0), glm::dvec3(-0.5, -4.0, -1.0)));
            Camera camera;
            camera.yfov = 0.9;
            camera.znear = 0.1;
            camera.zfar = 50.0;
            const NodeId cameraNode =
                builder.addCamera(camera, offset + glm::dvec3(2.0, 1.5, 4.0), offset);
            Scene scene = builder.finish();
            RenderSettings settings = plainSettings();
            settings.shadows.enabled = true;
            return renderScene(scene, cameraNode, settings);
        };
        const RgbaImage8 near = renderAt(glm::dvec3(0.0));
        const RgbaImage8 far = renderAt(glm::dvec3(5e6, 0.0, -5e6));
        int lit = 0;
        for (size_t i = 0; i < near.pixels.size(); i += 4)
            lit += near.pixels[i] > 60;
        CHECK(lit > 200); // the spot lights a good part of the frame
        CHECK(imageDifference(near, far).maxLevels() <= 3);
    }

} // TEST_SUITE
