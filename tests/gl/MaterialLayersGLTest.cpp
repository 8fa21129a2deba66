// The layered material extensions in the main pass (shaders/common/material_layers.glsl,
// docs/materials.md): each scene is one quad whose pixel at the centre is predicted on the CPU
// from the derivation's own formulas, written out here (not PhongMapping's code), and the
// material variant switch measured as a colour change.

#include "GlTestContext.h"
#include "PhongReference.h"
#include "TestScenes.h"

#include "scenegraph/MaterialVariants.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

NodeId addFrontCamera(SceneBuilder& builder) {
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    return builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
}

RenderSettings plainSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    settings.defaultLight = false;
    settings.ambient = glm::vec3(0.0f);
    return settings;
}

RgbaImage8 renderScene(Scene& scene, NodeId camera, const RenderSettings& settings) {
    scene.update(0.0);
    Renderer renderer;
    renderer.render(scene, CameraView::fromNode(scene, camera), settings);
    return renderer.readDisplay();
}

// A directional light of radiance 1 (glTF intensity pi: toPhongLight divides by pi) shining
// along `direction`.
void addUnitLight(SceneBuilder& builder, const glm::dvec3& direction) {
    Light light;
    light.type = LightType::Directional;
    light.intensity = std::numbers::pi_v<float>;
    builder.addLight(light, aimAlong(glm::dvec3(0.0), direction));
}

// glTF's E_ss at normal view (the table docs/materials.md quotes), linear between entries.
double energy(double roughness) {
    const double table[11] = {1.0000, 0.9999, 0.9983, 0.9907, 0.9678, 0.9157,
                              0.8242, 0.6976, 0.5552, 0.4197, 0.3072};
    const double r = roughness * 10.0;
    const int i = std::min(int(r), 9);
    return table[i] + (table[i + 1] - table[i]) * (r - i);
}

// A dielectric lobe's m_s at roughness r: F0 (E + F0 (1 - E)) (s + 2) / 2, s = (2 / a^2 - 2) / 4.
double lobeSpecular(double f0, double roughness, double& shininess) {
    const double a = roughness * roughness;
    shininess = (2.0 / (a * a) - 2.0) / 4.0;
    const double scale = shininess < 1.0 ? shininess + 0.5 : (shininess + 2.0) / 2.0;
    const double e = energy(roughness);
    return f0 * (e + f0 * (1.0 - e)) * scale;
}

int centre(const RgbaImage8& frame, int channel) {
    return frame.at(kSize / 2, kSize / 2)[channel];
}

// The quad turned about +Y by `degrees` (its normal leans towards +X).
Primitive turnedQuad(double degrees) {
    Primitive quad = makeQuad(1.0f, 0.0f);
    const glm::dmat3 turn =
        glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::dvec3(0.0, 1.0, 0.0)));
    for (auto& p : quad.positions)
        p = glm::vec3(turn * glm::dvec3(p));
    for (auto& n : quad.normals)
        n = glm::vec3(turn * glm::dvec3(n));
    return quad;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("material layers: clearcoat adds its own lobe and dims the base by its Fresnel") {
        requireGlContext();
        // A black rough dielectric facing the camera, lit along the view: its own highlight is
        // faint (roughness 1: s = 0), the coat's (roughness 0.5: s = 7.5) peaks at the centre.
        auto render = [](float coat) {
            SceneBuilder builder;
            Material m;
            m.baseColorFactor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            m.metallicFactor = 0.0f;
            m.roughnessFactor = 1.0f;
            m.clearcoat.factor = coat;
            m.clearcoat.roughness = 0.5f;
            builder.addMesh(makeQuad(1.0f, 0.0f), builder.addMaterial(m), glm::dvec3(0.0));
            addUnitLight(builder, glm::dvec3(0.0, 0.0, -1.0));
            const NodeId camera = addFrontCamera(builder);
            Scene scene = builder.finish();
            return renderScene(scene, camera, plainSettings());
        };
        double baseShininess = 0.0, coatShininess = 0.0;
        const double base = lobeSpecular(0.04, 1.0, baseShininess); // s = 0: lobe 1 everywhere
        const double coat = lobeSpecular(0.04, 0.5, coatShininess);
        CHECK(coatShininess == doctest::Approx(7.5));
        // The centre pixel's view: the ortho camera at z = 5 sees it from (0.0156, 0.0156, 5).
        const double offset = (0.5 + kSize / 2) / kSize * 2.0 - 1.0;
        const glm::dvec3 v = glm::normalize(glm::dvec3(-offset, -offset, 5.0));
        const double coatLobe = std::pow(v.z, coatShininess); // R = (0, 0, 1): R.V = v.z
        const double fresnel = 0.04 + 0.96 * std::pow(1.0 - v.z, 5.0);
        const double expected = base * (1.0 - fresnel) + coat * coatLobe;
        const RgbaImage8 plain = render(0.0f), coated = render(1.0f);
        CHECK(std::abs(centre(plain, 0) - encodeSrgb8(base)) <= 1);
        CHECK(std::abs(centre(coated, 0) - encodeSrgb8(expected)) <= 2);
        CHECK(centre(coated, 0) > centre(plain, 0) + 60); // the coat's highlight
        // Half a coat: half its lobe, the base dimmed by half its Fresnel.
        const RgbaImage8 half = render(0.5f);
        CHECK(std::abs(centre(half, 0) -
                       encodeSrgb8(base * (1.0 - 0.5 * fresnel) + 0.5 * coat * coatLobe)) <= 2);
    }

    TEST_CASE("material layers: transmission shows t (1 - metallic) of the background, through "
              "the volume's Beer-Lambert tint") {
        requireGlContext();
        SceneBuilder builder;
        Material background;
        background.baseColorFactor = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
        background.unlit = true;
        builder.addMesh(makeQuad(1.0f, -1.0f), builder.addMaterial(background), glm::dvec3(0.0));
        Material glass;
        glass.metallicFactor = 0.5f;
        glass.transmission = 1.0f;
        glass.volume.thicknessFactor = 1.0f;
        glass.volume.attenuationColor = glm::vec3(0.25f);
        glass.volume.attenuationDistance = 2.0f;
        builder.addMesh(makeQuad(1.0f, 0.0f), builder.addMaterial(glass), glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        // No light and no ambient: the glass reflects nothing. Through it: t (1 - m) = 0.5 times
        // the tint 0.25^(1 / 2) = 0.5 (thickness 1 over attenuation distance 2).
        const double share = 1.0 * (1.0 - 0.5) * std::pow(0.25, 1.0 / 2.0);
        CHECK(share == doctest::Approx(0.25));
        CHECK(std::abs(centre(frame, 2) - encodeSrgb8(share)) <= 1);
        CHECK(centre(frame, 0) == 0);
        CHECK(centre(frame, 1) == 0);
    }

    TEST_CASE("material layers: sheen is Charlie's lobe per light, the base scaled by a rim") {
        requireGlContext();
        SceneBuilder builder;
        // Black matte base turned 60 degrees: N.V = 0.5; lit along its normal: N.L = 1.
        Material m = matteMaterial({0.0f, 0.0f, 0.0f});
        m.sheen.color = glm::vec3(1.0f, 0.5f, 0.0f);
        m.sheen.roughness = 0.5f; // alpha 0.25: D ~ sin^4
        builder.addMesh(turnedQuad(60.0), builder.addMaterial(m), glm::dvec3(0.0));
        const glm::dvec3 normal(std::sin(glm::radians(60.0)), 0.0, std::cos(glm::radians(60.0)));
        addUnitLight(builder, -normal);
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        // The centre pixel's V, as in the clearcoat case (the hit is at about the origin).
        const double offset = (0.5 + kSize / 2) / kSize * 2.0 - 1.0;
        const glm::dvec3 v = glm::normalize(glm::dvec3(-offset, -offset, 5.0));
        const double alpha = 0.25, nv = glm::dot(normal, v), nl = 1.0;
        const glm::dvec3 h = glm::normalize(normal + v);
        const double nh = glm::dot(normal, h);
        // glTF's sheen BRDF D V times pi (the light's l_d is its radiance over pi), times N.L.
        const double d = (2.0 + 1.0 / alpha) * std::pow(std::sqrt(1.0 - nh * nh), 1.0 / alpha) /
                         (2.0 * std::numbers::pi);
        const double visibility = 1.0 / (4.0 * (nl + nv - nl * nv));
        const double sheen = d * visibility * std::numbers::pi * nl;
        const double rim = std::pow(1.0 - nv, 1.0 / alpha);
        // The base's own faint highlight (F0 0.04 at roughness 1: s = 0, lobe 1), scaled by
        // what the sheen leaves it: 1 - max(sheen colour) rim.
        double shininess = 0.0;
        const double base = lobeSpecular(0.04, 1.0, shininess) * (1.0 - 1.0 * rim);
        CHECK(sheen > 0.04); // a visible sheen, so the check below measures it
        CHECK(std::abs(centre(frame, 0) - encodeSrgb8(1.0 * sheen + base)) <= 2);
        CHECK(std::abs(centre(frame, 1) - encodeSrgb8(0.5 * sheen + base)) <= 2);
        CHECK(std::abs(centre(frame, 2) - encodeSrgb8(base)) <= 2);
    }

    TEST_CASE("material layers: diffuse transmission lights the surface from behind") {
        requireGlContext();
        SceneBuilder builder;
        Material m = matteMaterial({1.0f, 1.0f, 1.0f});
        m.diffuseTransmission.factor = 0.5f;
        m.diffuseTransmission.color = glm::vec3(1.0f, 0.5f, 0.25f);
        builder.addMesh(makeQuad(1.0f, 0.0f), builder.addMaterial(m), glm::dvec3(0.0));
        addUnitLight(builder, glm::dvec3(0.0, 0.0, 1.0)); // from behind: N.L = -1
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const RgbaImage8 frame = renderScene(scene, camera, plainSettings());
        // m_d (1) times the share 0.5 times the colour, times -N.L = 1.
        CHECK(std::abs(centre(frame, 0) - encodeSrgb8(0.5)) <= 1);
        CHECK(std::abs(centre(frame, 1) - encodeSrgb8(0.25)) <= 1);
        CHECK(std::abs(centre(frame, 2) - encodeSrgb8(0.125)) <= 1);
    }

    TEST_CASE("material variants: switching the scene's variant changes the drawn colour") {
        requireGlContext();
        SceneBuilder builder;
        Material red, green;
        red.unlit = green.unlit = true;
        red.baseColorFactor = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
        green.baseColorFactor = glm::vec4(0.0f, 1.0f, 0.0f, 1.0f);
        const MaterialId redId = builder.addMaterial(red), greenId = builder.addMaterial(green);
        Primitive quad = makeQuad(1.0f, 0.0f);
        quad.variantMaterials.push_back({0, greenId});
        builder.addMesh(quad, redId, glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        scene.materialVariants = {"green"};
        for (Mesh& mesh : scene.meshes)
            for (Primitive& p : mesh.primitives)
                p.fileMaterial = p.material;
        scene.update(0.0);
        Renderer renderer; // one upload: the switch is scene state the frame reads
        const RenderSettings settings = plainSettings();
        renderer.render(scene, CameraView::fromNode(scene, camera), settings);
        const RgbaImage8 before = renderer.readDisplay();
        REQUIRE(selectMaterialVariant(scene, "green") == "");
        renderer.render(scene, CameraView::fromNode(scene, camera), settings);
        const RgbaImage8 after = renderer.readDisplay();
        CHECK(centre(before, 0) == 255);
        CHECK(centre(before, 1) == 0);
        CHECK(centre(after, 0) == 0);
        CHECK(centre(after, 1) == 255);
    }

} // TEST_SUITE
