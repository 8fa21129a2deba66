// `--specular-lobes 2`: the tail lobe (shaders/common/specular_tail.glsl) lights a smooth metal
// where the mirror direction is far from the view and the classic lobe alone is black, by the
// analytic amount: F0 (E_ss + F0 (1 - E_ss)) k2 (N.H)^s2 l_s.

#include "GlTestContext.h"
#include "PhongReference.h"
#include "TestScenes.h"

#include "scenegraph/PhongMapping.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 32;

// The shader's table (k2, s2) at roughness r, linear between its nodes as specularTail() does.
std::pair<double, double> tailAt(double roughness) {
    std::ifstream file(PENUMBRA_SHADER_DIR "/common/specular_tail.glsl");
    REQUIRE(file.good());
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string text = buffer.str();
    auto array = [&](const std::string& name) {
        const std::regex pattern("const float " + name + R"(\[\d+\] = float\[\d+\]\(([^)]*)\);)");
        std::smatch match;
        REQUIRE(std::regex_search(text, match, pattern));
        std::vector<double> values;
        std::istringstream list(match[1].str());
        for (std::string item; std::getline(list, item, ',');)
            values.push_back(std::stod(item));
        return values;
    };
    const std::vector<double> k = array("kTailWeight"), s = array("kTailShininess");
    REQUIRE(k.size() == s.size());
    const int n = int(k.size());
    const double x = std::clamp(roughness, 0.0, 1.0) * (n - 1);
    const int i = std::min(int(x), n - 2);
    const double f = x - i;
    return {k[i] + (k[i + 1] - k[i]) * f, s[i] + (s[i + 1] - s[i]) * f};
}

struct MetalQuad {
    Scene scene;
    NodeId camera;
    Light light;
};

// A white-ish metal quad facing +Z that fills the image, seen along -Z (orthographic: V = +Z
// everywhere), lit by a sun 40 degrees off the normal: the mirror direction is 80 degrees from
// the view (R.V = cos 80), the half vector 20 degrees off the normal. With a metallicRoughness
// texture the roughness comes from its one texel (G) instead of the factor.
MetalQuad metalQuad(float roughness, bool roughnessTexture) {
    SceneBuilder builder;
    Material metal;
    metal.baseColorFactor = {0.9f, 0.8f, 0.6f, 1.0f};
    metal.metallicFactor = 1.0f;
    metal.roughnessFactor = roughness;
    if (roughnessTexture) {
        Image image;
        image.width = image.height = 1;
        image.pixels = {0, uint8_t(std::lround(roughness * 255)), 255, 255};
        builder.scene.images.push_back(image);
        Texture texture;
        texture.image = ImageId{0u};
        builder.scene.textures.push_back(texture);
        metal.metallicRoughnessTexture.texture = TextureId{0u};
        metal.roughnessFactor = 1.0f;
    }
    builder.addMesh(makeQuad(1.0f, 0.0f), builder.addMaterial(metal), glm::dvec3(0.0));
    MetalQuad quad;
    quad.light.type = LightType::Directional;
    quad.light.intensity = 10.0f;
    const double angle = 40.0 * std::numbers::pi / 180.0;
    builder.addLight(quad.light,
                     aimAlong(glm::dvec3(0.0), -glm::dvec3(std::sin(angle), 0.0, std::cos(angle))));
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    quad.camera = builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
    quad.scene = builder.finish();
    return quad;
}

RgbaImage8 render(MetalQuad& quad, int lobes) {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    settings.ambient = glm::vec3(0.0f);
    settings.specularLobes = lobes;
    quad.scene.update(0.0);
    Renderer renderer;
    renderer.render(quad.scene, CameraView::fromNode(quad.scene, quad.camera), settings);
    return renderer.readDisplay();
}

void checkTail(float roughness, bool roughnessTexture) {
    MetalQuad quad = metalQuad(roughness, roughnessTexture);
    const double r = roughnessTexture ? std::lround(roughness * 255) / 255.0 : roughness;
    const auto [k2, s2] = tailAt(r);
    const double halfAngle = 20.0 * std::numbers::pi / 180.0;
    const double ls = quad.light.intensity / std::numbers::pi; // toPhongLight: E / pi
    const glm::vec3 f0(0.9f, 0.8f, 0.6f);                      // a metal's F0: its base colour
    const glm::vec3 reflectance = specularReflectance(f0, float(r));
    // The first lobe at R.V = cos 80 degrees: (s1 + 2) / 2 0.17^s1, below 1e-40 here.
    const double s1 = shininessFromRoughness(float(r));
    CHECK(specularLobeScale(float(s1)) * std::pow(std::cos(80.0 * std::numbers::pi / 180.0), s1) <
          1e-20);

    const RgbaImage8 one = render(quad, 1);
    const RgbaImage8 two = render(quad, 2);
    const uint8_t* dark = one.at(kSize / 2, kSize / 2);
    const uint8_t* lit = two.at(kSize / 2, kSize / 2);
    for (int c = 0; c < 3; ++c) {
        CAPTURE(c);
        const double expected = reflectance[c] * k2 * std::pow(std::cos(halfAngle), s2) * ls;
        CHECK(int(dark[c]) == 0);          // the classic lobe alone: black
        CHECK(encodeSrgb8(expected) > 60); // the tail is plainly visible
        CHECK(std::abs(int(lit[c]) - encodeSrgb8(expected)) <= 2);
    }
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("specular lobes 2: a smooth metal's off-mirror pixel gets the tail lobe's light") {
        requireGlContext();
        checkTail(0.25f, false);
    }

    TEST_CASE("specular lobes 2: the tail follows a metallicRoughness texture's roughness") {
        requireGlContext();
        checkTail(0.3f, true);
    }
}
