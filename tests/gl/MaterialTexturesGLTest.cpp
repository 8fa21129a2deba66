// The metallicRoughness and occlusion textures (their own shader variants): a texture of one
// value must give the pixels PhongMapping gives the same value as factors, the texture's
// channels are the glTF ones (G roughness, B metallic, R occlusion), and occlusion darkens the
// ambient term by its strength.

#include "GlTestContext.h"
#include "ImageDifference.h"
#include "TestScenes.h"

#include "render/passes/PhongVariant.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdlib>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

// A 1x1 linear texture holding one RGBA value.
TextureId addSolidTexture(SceneBuilder& builder, glm::u8vec4 value) {
    Image image;
    image.width = image.height = 1;
    image.pixels = {value.r, value.g, value.b, value.a};
    builder.scene.images.push_back(image);
    Texture texture;
    texture.image = ImageId{builder.scene.images.size() - 1};
    builder.scene.textures.push_back(texture);
    return TextureId{builder.scene.textures.size() - 1};
}

// The textures a case gives the quad, each a 1x1 texture of one value (none: a null pointer).
struct SolidTextures {
    const glm::u8vec4* metallicRoughness = nullptr;
    const glm::u8vec4* occlusion = nullptr;
    const glm::u8vec4* specular = nullptr;      // KHR_materials_specular, weight in A
    const glm::u8vec4* specularColor = nullptr; // KHR_materials_specular, sRGB RGB
    const glm::u8vec4* baseColor = nullptr;     // sRGB
    const glm::vec4* vertexColor = nullptr;     // COLOR_0 on every vertex
};

// The quad under a white point light straight in front, seen by a perspective camera slightly
// off axis, so the frame holds a highlight, its falloff and the diffuse term.
RgbaImage8 render(const Material& material, const SolidTextures& textures, float ambient,
                  bool light) {
    requireGlContext();
    SceneBuilder builder;
    Material m = material;
    auto attach = [&](const glm::u8vec4* value, TextureRef& slot) {
        if (value)
            slot.texture = addSolidTexture(builder, *value);
    };
    attach(textures.metallicRoughness, m.metallicRoughnessTexture);
    attach(textures.occlusion, m.occlusionTexture);
    attach(textures.specular, m.specularTexture);
    attach(textures.specularColor, m.specularColorTexture);
    attach(textures.baseColor, m.baseColorTexture);
    Primitive quad = makeQuad(1.0f, 0.0f);
    if (textures.vertexColor)
        quad.colors.assign(quad.positions.size(), *textures.vertexColor);
    builder.addMesh(std::move(quad), builder.addMaterial(m), glm::dvec3(0.0));
    if (light) {
        Light point;
        point.type = LightType::Point;
        point.intensity = 12.0f;
        builder.addLight(point, glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, 0.2, 2.0)));
    }
    Camera camera;
    camera.yfov = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    const NodeId cameraNode =
        builder.addCamera(camera, glm::dvec3(-0.2, 0.1, 2.2), glm::dvec3(0.0));
    Scene scene = builder.finish();
    scene.update(0.0);
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    settings.ambient = glm::vec3(ambient);
    Renderer renderer;
    renderer.render(scene, CameraView::fromNode(scene, cameraNode), settings);
    return renderer.readDisplay();
}

RgbaImage8 render(const Material& material, const glm::u8vec4* metallicRoughness,
                  const glm::u8vec4* occlusion, float ambient, bool light) {
    SolidTextures textures;
    textures.metallicRoughness = metallicRoughness;
    textures.occlusion = occlusion;
    return render(material, textures, ambient, light);
}

// The sRGB decoding a GL_SRGB8_ALPHA8 texture applies to an 8-bit value.
float srgbToLinear(uint8_t value) {
    const double s = value / 255.0;
    return float(s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4));
}

int largestDifference(const RgbaImage8& a, const RgbaImage8& b) {
    return imageDifference(a, b).maxLevels();
}

double meanLevel(const RgbaImage8& image) {
    double sum = 0.0;
    for (size_t i = 0; i < image.pixels.size(); ++i)
        if (i % 4 != 3)
            sum += image.pixels[i];
    return sum / (double(image.pixels.size()) * 0.75);
}

Material baseMaterial(float metallic, float roughness) {
    Material m;
    m.baseColorFactor = {0.8f, 0.5f, 0.2f, 1.0f};
    m.metallicFactor = metallic;
    m.roughnessFactor = roughness;
    return m;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("material textures: a uniform metallicRoughness texture gives the factors' pixels") {
        // 8-bit values that are exact: 102/255 = 0.4, 153/255 = 0.6, 51/255 = 0.2.
        struct Case {
            uint8_t roughness, metallic;
        };
        for (const Case c : {Case{102, 153}, Case{51, 255}, Case{255, 0}, Case{153, 51}}) {
            const float r = c.roughness / 255.0f, m = c.metallic / 255.0f;
            CAPTURE(r);
            CAPTURE(m);
            const RgbaImage8 factors = render(baseMaterial(m, r), nullptr, nullptr, 0.05f, true);
            // Factors 1: the texture alone decides; the R and A channels must be ignored.
            const glm::u8vec4 texel(77, c.roughness, c.metallic, 10);
            const RgbaImage8 textured =
                render(baseMaterial(1.0f, 1.0f), &texel, nullptr, 0.05f, true);
            CHECK(largestDifference(factors, textured) <= 1);
        }
        // A smooth metal and a rough dielectric differ (the texture is really read).
        const glm::u8vec4 smoothMetal(0, 51, 255, 255), roughDielectric(0, 255, 0, 255);
        const RgbaImage8 a = render(baseMaterial(1.0f, 1.0f), &smoothMetal, nullptr, 0.05f, true);
        const RgbaImage8 b =
            render(baseMaterial(1.0f, 1.0f), &roughDielectric, nullptr, 0.05f, true);
        CHECK(largestDifference(a, b) > 40);
    }

    TEST_CASE("material textures: the factors scale the metallicRoughness texture") {
        const glm::u8vec4 texel(0, 204, 204, 255); // 0.8 roughness, 0.8 metallic
        const RgbaImage8 scaled = render(baseMaterial(0.5f, 0.5f), &texel, nullptr, 0.05f, true);
        const RgbaImage8 factors = render(baseMaterial(0.4f, 0.4f), nullptr, nullptr, 0.05f, true);
        CHECK(largestDifference(scaled, factors) <= 1);
    }

    TEST_CASE("material textures: occlusion darkens the ambient term by its strength") {
        // No light: the frame is m_a a_scene only, m_a the base colour (0.8, 0.5, 0.2).
        const Material material = baseMaterial(0.0f, 1.0f);
        const RgbaImage8 open = render(material, nullptr, nullptr, 0.5f, false);
        const glm::u8vec4 half(128, 0, 0, 255);
        Material full = material;
        full.occlusionTexture.scale = 1.0f;
        const RgbaImage8 occluded = render(full, nullptr, &half, 0.5f, false);
        Material weak = material;
        weak.occlusionTexture.scale = 0.5f; // strength: 1 + 0.5 (0.502 - 1) = 0.751
        const RgbaImage8 partly = render(weak, nullptr, &half, 0.5f, false);
        // Expected sRGB red levels from linear 0.8 * 0.5 * factor.
        auto level = [](double linear) {
            const double s =
                linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
            return int(std::lround(s * 255.0));
        };
        const int centre = kSize / 2;
        CHECK(std::abs(int(open.at(centre, centre)[0]) - level(0.4)) <= 1);
        CHECK(std::abs(int(occluded.at(centre, centre)[0]) - level(0.4 * 128 / 255.0)) <= 1);
        CHECK(std::abs(int(partly.at(centre, centre)[0]) -
                       level(0.4 * (1 + 0.5 * (128 / 255.0 - 1)))) <= 1);
        // The occlusion texture does not touch direct light: with a light and no ambient the
        // frames are the same.
        const RgbaImage8 litOpen = render(material, nullptr, nullptr, 0.0f, true);
        const RgbaImage8 litOccluded = render(full, nullptr, &half, 0.0f, true);
        CHECK(largestDifference(litOpen, litOccluded) == 0);
        CHECK(meanLevel(litOpen) > 20.0);
    }

    TEST_CASE("material textures: materials without them keep their variant") {
        // The variant of a factor-only material has neither define (the demo scene's programs
        // are unchanged); one with the textures has both.
        PhongVariant plain;
        for (const ShaderDefine& d : plain.defines()) {
            CHECK(d.name != "METALLIC_ROUGHNESS_TEXTURE");
            CHECK(d.name != "OCCLUSION_TEXTURE");
        }
        PhongVariant textured;
        textured.flags = PhongVariant::MetallicRoughnessTexture | PhongVariant::OcclusionTexture;
        int found = 0;
        for (const ShaderDefine& d : textured.defines())
            found += d.name == "METALLIC_ROUGHNESS_TEXTURE" || d.name == "OCCLUSION_TEXTURE";
        CHECK(found == 2);
        CHECK(textured.key() != plain.key());
    }

    TEST_CASE(
        "material textures: uniform KHR_materials_specular textures give the factors' pixels") {
        // A smooth dielectric, so its highlight is mostly the dielectric F0 the extension sets.
        Material factors = baseMaterial(0.0f, 0.3f);
        factors.specularFactor = 102 / 255.0f; // 0.4
        factors.specularColorFactor = {1.0f, srgbToLinear(128), 0.0f};
        const RgbaImage8 expected = render(factors, SolidTextures{}, 0.05f, true);

        Material textured = baseMaterial(0.0f, 0.3f);
        const glm::u8vec4 weight(0, 0, 0, 102), colour(255, 128, 0, 255);
        SolidTextures textures;
        textures.specular = &weight;
        textures.specularColor = &colour;
        CHECK(largestDifference(render(textured, textures, 0.05f, true), expected) <= 1);

        // The factors multiply the textures: 0.5 x A 204 (0.8) is the factor 0.4.
        textured.specularFactor = 0.5f;
        const glm::u8vec4 heavier(0, 0, 0, 204);
        textures.specular = &heavier;
        CHECK(largestDifference(render(textured, textures, 0.05f, true), expected) <= 1);

        // Each texture is really read: no specular weight, or a black specular colour, removes
        // the highlight that the default F0 (0.04) gives.
        const RgbaImage8 plain = render(baseMaterial(0.0f, 0.3f), SolidTextures{}, 0.05f, true);
        const glm::u8vec4 none(255, 255, 255, 0), black(0, 0, 0, 255);
        SolidTextures noWeight, noColour;
        noWeight.specular = &none;
        noColour.specularColor = &black;
        const RgbaImage8 unweighted = render(baseMaterial(0.0f, 0.3f), noWeight, 0.05f, true);
        CHECK(largestDifference(plain, unweighted) > 30);
        CHECK(largestDifference(unweighted,
                                render(baseMaterial(0.0f, 0.3f), noColour, 0.05f, true)) <= 1);
    }

    TEST_CASE("material textures: a metal's highlight takes the texture's and vertex colour") {
        // A smooth metal's F0 is its base colour: given by a texture or COLOR_0 it must tint
        // the highlight as the same colour given as the factor does.
        const glm::u8vec4 texel(204, 102, 51, 255);
        const glm::vec4 linear(srgbToLinear(204), srgbToLinear(102), srgbToLinear(51), 1.0f);
        Material asFactor = baseMaterial(1.0f, 0.3f);
        asFactor.baseColorFactor = linear;
        const RgbaImage8 expected = render(asFactor, SolidTextures{}, 0.05f, true);
        Material white = baseMaterial(1.0f, 0.3f);
        white.baseColorFactor = glm::vec4(1.0f);
        SolidTextures texture, vertices;
        texture.baseColor = &texel;
        vertices.vertexColor = &linear;
        CHECK(largestDifference(render(white, texture, 0.05f, true), expected) <= 1);
        CHECK(largestDifference(render(white, vertices, 0.05f, true), expected) <= 1);
        // And it differs from the white metal's (the colour is really applied).
        CHECK(largestDifference(render(white, SolidTextures{}, 0.05f, true), expected) > 40);
    }
}
