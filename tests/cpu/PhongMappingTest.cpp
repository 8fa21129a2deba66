// The glTF -> classic Phong state mapping, by value.

#include "scenegraph/PhongMapping.h"

#include <doctest/doctest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <numbers>

using namespace penumbra;

TEST_CASE("roughness -> shininess: (2 / r^4 - 2) / 4, clamped to [0, 8192]") {
    CHECK(shininessFromRoughness(0.5f) == doctest::Approx((2.0 / 0.0625 - 2.0) / 4.0)); // 7.5
    CHECK(shininessFromRoughness(0.25f) == doctest::Approx((2.0 / std::pow(0.25, 4) - 2) / 4));
    CHECK(shininessFromRoughness(0.9f) == doctest::Approx((2.0 / std::pow(0.9, 4) - 2) / 4));
    CHECK(shininessFromRoughness(0.0f) == 8192.0f);
    CHECK(shininessFromRoughness(1.0f) == 0.0f); // (2 - 2) / 4: a constant lobe
    CHECK(shininessFromRoughness(std::nanf("")) == 0.0f);
}

TEST_CASE("lobe scale: (s + 2) / 2 from s = 1 up, s + 1/2 below, continuous at 1") {
    CHECK(specularLobeScale(7.5f) == doctest::Approx(4.75));
    CHECK(specularLobeScale(1.0f) == doctest::Approx(1.5));
    CHECK(specularLobeScale(0.999f) == doctest::Approx(1.5).epsilon(1e-3));
    CHECK(specularLobeScale(0.26f) == doctest::Approx(0.76));
    CHECK(specularLobeScale(0.0f) == doctest::Approx(0.5));
}

// The classic term reflects m_s l_s (R.V)^s with l_s = E / pi and no N.L, so its directional
// albedo (reflected over incident power, summed over the hemisphere of light directions) is
// k / pi * integral of (R.V)^s over the hemisphere. Integrated here by a midpoint rule in
// (theta, phi) at normal view, where R.V = cos(theta): 2 k / (s + 1). A white metal (F0 = 1)
// under energy-compensated GGX reflects all of it, and so does the constant lobe at r = 1.
TEST_CASE("the rough end's lobe: albedo 1.5 at s = 1 falling to exactly F0 at r = 1") {
    auto albedo = [](float s) {
        const int steps = 2000;
        double sum = 0.0;
        for (int i = 0; i < steps; ++i) {
            const double theta = (i + 0.5) * (std::numbers::pi / 2) / steps;
            sum += std::pow(std::cos(theta), double(s)) * std::sin(theta);
        }
        const double integral = sum * (std::numbers::pi / 2) / steps * 2.0 * std::numbers::pi;
        return specularLobeScale(s) / std::numbers::pi * integral;
    };
    CHECK(albedo(shininessFromRoughness(1.0f)) == doctest::Approx(1.0).epsilon(1e-4));
    // s >= 1 keeps the classic (s + 2) / 2, whose albedo (s + 2) / (s + 1) is 1.5 at s = 1 (the
    // old clamp gave that at every r above 0.76); from there it falls to 1 at r = 1.
    CHECK(albedo(1.0f) == doctest::Approx(1.5).epsilon(1e-4));
    double previous = 1.5;
    for (float r : {0.8f, 0.85f, 0.9f, 0.95f, 1.0f}) {
        CAPTURE(r);
        const double a = albedo(shininessFromRoughness(r));
        CHECK(a < previous);
        CHECK(a == doctest::Approx(2.0 * specularLobeScale(shininessFromRoughness(r)) /
                                   (shininessFromRoughness(r) + 1.0))
                       .epsilon(1e-3));
        previous = a;
    }
}

TEST_CASE("metallic splits diffuse and specular and emission carries the strength") {
    Material m;
    m.baseColorFactor = {0.8f, 0.4f, 0.2f, 0.5f};
    m.metallicFactor = 0.25f;
    m.roughnessFactor = 0.5f;
    m.emissiveFactor = {1.0f, 0.5f, 0.0f};
    m.emissiveStrength = 4.0f;
    const PhongMaterial p = toPhongMaterial(m);
    CHECK(p.diffuse.r == doctest::Approx(0.8 * 0.75));
    CHECK(p.diffuse.g == doctest::Approx(0.4 * 0.75));
    CHECK(p.diffuse.a == doctest::Approx(0.5));
    CHECK(p.ambient.r == doctest::Approx(0.8 * 0.75)); // GL_AMBIENT_AND_DIFFUSE: m_a = m_d
    CHECK(p.baseColor.r == doctest::Approx(0.8));
    const double lobe = (7.5 + 2.0) / 2.0;
    // F0 (E + F0 (1 - E)) with E = E_ss(0.5) = 0.9157, the table's value at roughness 0.5.
    auto kept = [](double f0) { return f0 * (0.9157 + f0 * (1.0 - 0.9157)); };
    CHECK(p.specular.r == doctest::Approx(kept(0.04 * 0.75 + 0.8 * 0.25) * lobe));
    CHECK(p.specular.b == doctest::Approx(kept(0.04 * 0.75 + 0.2 * 0.25) * lobe));
    CHECK(p.shininess == doctest::Approx(7.5));
    CHECK(p.emission.r == doctest::Approx(4.0));
    CHECK(p.emission.g == doctest::Approx(2.0));

    Material unlit = m;
    unlit.unlit = true;
    const PhongMaterial u = toPhongMaterial(unlit);
    CHECK(u.emission == m.baseColorFactor);
    CHECK(u.specular == glm::vec4(0.0f));
    CHECK(glm::vec3(u.diffuse) == glm::vec3(0.0f));
}

TEST_CASE("directional light: w = 0, direction towards the light, colour * lux / pi") {
    Light sun;
    sun.type = LightType::Directional;
    sun.color = {1.0f, 0.5f, 0.25f};
    sun.intensity = 3.0f;
    // Rotated -90 degrees about x: local -Z (the light's direction) becomes world -Y.
    const glm::dmat4 world = glm::rotate(glm::dmat4(1), -glm::half_pi<double>(), {1, 0, 0});
    const PhongLight l = toPhongLight(sun, world);
    CHECK(l.position.w == 0.0);
    CHECK(l.position.y == doctest::Approx(1.0)); // towards the light: up
    CHECK(l.spotDirection.y == doctest::Approx(-1.0));
    CHECK(l.diffuse.r == doctest::Approx(3.0 / std::numbers::pi));
    CHECK(l.specular.g == doctest::Approx(1.5 / std::numbers::pi));
    CHECK(distanceAttenuation(l, 1000.0f) == 1.0f);
}

TEST_CASE("point light: inverse square inside the range window") {
    Light bulb;
    bulb.type = LightType::Point;
    bulb.range = 10.0f;
    const PhongLight l = toPhongLight(bulb, glm::translate(glm::dmat4(1), {1, 2, 3}));
    CHECK(l.position == glm::dvec4(1, 2, 3, 1));
    CHECK(distanceAttenuation(l, 2.0f) == doctest::Approx((1.0 - std::pow(0.2, 4)) / 4.0));
    CHECK(distanceAttenuation(l, 10.0f) == 0.0f);
    CHECK(distanceAttenuation(l, 20.0f) == 0.0f);
    CHECK(std::isfinite(distanceAttenuation(l, 0.0f)));
    bulb.range = 0.0f; // unlimited
    CHECK(distanceAttenuation(toPhongLight(bulb, glm::dmat4(1)), 100.0f) == doctest::Approx(1e-4));
}

TEST_CASE("spot cones: smooth (KHR) and linear (the source) falloff") {
    Light spot;
    spot.type = LightType::Spot;
    spot.innerConeAngle = 0.2f;
    spot.outerConeAngle = 0.4f;
    const PhongLight l = toPhongLight(spot, glm::dmat4(1));
    CHECK(l.cosInnerCone == doctest::Approx(std::cos(0.2)));
    CHECK(l.cosOuterCone == doctest::Approx(std::cos(0.4)));
    CHECK(spotFactor(l, std::cos(0.1f), SpotFalloff::Smooth) == 1.0f);
    CHECK(spotFactor(l, std::cos(0.5f), SpotFalloff::Smooth) == 0.0f);
    const float between = std::cos(0.3f);
    const double t = (between - std::cos(0.4)) / (std::cos(0.2) - std::cos(0.4));
    CHECK(spotFactor(l, between, SpotFalloff::Linear) == doctest::Approx(t));
    CHECK(spotFactor(l, between, SpotFalloff::Smooth) == doctest::Approx(t * t));
    // inner == outer: a hard edge, no division by zero.
    spot.innerConeAngle = spot.outerConeAngle;
    const PhongLight hard = toPhongLight(spot, glm::dmat4(1));
    CHECK(spotFactor(hard, std::cos(0.39f), SpotFalloff::Smooth) == 1.0f);
    CHECK(spotFactor(hard, std::cos(0.41f), SpotFalloff::Smooth) == 0.0f);
}

TEST_CASE("KHR_materials_ior and KHR_materials_specular set the dielectric F0") {
    Material m;
    CHECK(dielectricSpecular(m) == glm::vec3(0.04f)); // glTF's default ior 1.5
    m.ior = 2.0f;                                     // ((2 - 1) / (2 + 1))^2 = 1 / 9
    CHECK(dielectricSpecular(m).r == doctest::Approx(1.0 / 9.0));
    m.specularColorFactor = {1.0f, 0.5f, 20.0f};
    m.specularFactor = 0.5f;
    const glm::vec3 f0 = dielectricSpecular(m);
    CHECK(f0.r == doctest::Approx(0.5 / 9.0));
    CHECK(f0.g == doctest::Approx(0.25 / 9.0));
    CHECK(f0.b == doctest::Approx(0.5)); // 20 / 9 clamps to 1 before the specular factor
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.5f;
    const PhongMaterial p = toPhongMaterial(m);
    const double g = 0.25 / 9.0;
    CHECK(p.specular.g == doctest::Approx(g * (0.9157 + g * (1.0 - 0.9157)) * (7.5 + 2.0) / 2.0));
    CHECK(p.dielectricSpecular.g == doctest::Approx(0.25 / 9.0));
    m.ior = 0.0f; // the extension's "no refraction" value keeps the default
    m.specularColorFactor = glm::vec3(1.0f);
    m.specularFactor = 1.0f;
    CHECK(dielectricSpecular(m) == glm::vec3(0.04f));
}

TEST_CASE("KHR_texture_transform: T * R * S with R's rows [cos, sin], [-sin, cos]") {
    TextureTransform t;
    t.rotation = std::numbers::pi_v<float> / 2;
    // u' = cos u + sin v, v' = -sin u + cos v: (1, 0) -> (0, -1), (0, 1) -> (1, 0).
    const glm::vec3 u = t.matrix() * glm::vec3(1, 0, 1);
    CHECK(u.x == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(u.y == doctest::Approx(-1.0));
    const glm::vec3 v = t.matrix() * glm::vec3(0, 1, 1);
    CHECK(v.x == doctest::Approx(1.0));
    t.offset = {0.25f, 0.5f};
    t.scale = {2.0f, 3.0f};
    // Scale first, then rotate, then offset: (1, 1) -> (2, 3) -> (3, -2) -> (3.25, -1.5).
    const glm::vec3 all = t.matrix() * glm::vec3(1, 1, 1);
    CHECK(all.x == doctest::Approx(3.25));
    CHECK(all.y == doctest::Approx(-1.5));
}

TEST_CASE("KHR_materials_transmission weights the diffuse part by 1 - transmission") {
    Material m;
    m.baseColorFactor = {0.8f, 0.6f, 0.4f, 1.0f};
    m.metallicFactor = 0.5f;
    m.transmission = 0.75f;
    const PhongMaterial p = toPhongMaterial(m);
    CHECK(p.diffuseWeight == doctest::Approx(0.25));
    CHECK(p.diffuse.r == doctest::Approx(0.8 * 0.5 * 0.25));
    CHECK(p.ambient.r == doctest::Approx(0.8 * 0.5 * 0.25)); // m_a = m_d
    m.transmission = 0.0f;
    CHECK(toPhongMaterial(m).diffuse.r == doctest::Approx(0.8 * 0.5));
}

TEST_CASE(
    "specular reflectance: compensated GGX keeps F0 for a white metal, E_ss of a dielectric's") {
    CHECK(singleScatteringEnergy(0.0f) == doctest::Approx(1.0));
    CHECK(singleScatteringEnergy(1.0f) == doctest::Approx(0.3072));
    CHECK(singleScatteringEnergy(0.55f) == doctest::Approx((0.9157 + 0.8242) / 2.0));
    CHECK(singleScatteringEnergy(std::nanf("")) == doctest::Approx(0.3072)); // as roughness 1
    CHECK(specularReflectance(glm::vec3(1.0f), 1.0f) == glm::vec3(1.0f));
    const glm::vec3 dielectric = specularReflectance(glm::vec3(0.04f), 1.0f);
    CHECK(dielectric.r == doctest::Approx(0.04 * (0.3072 + 0.04 * (1.0 - 0.3072))));
    // Smooth surfaces keep their F0 unchanged.
    CHECK(specularReflectance(glm::vec3(0.04f), 0.1f).r == doctest::Approx(0.04).epsilon(1e-3));
}
