// Depth precision: two surfaces 1e-4 relative depth apart, at distances from 1e-2 to 1e6, with
// near/far 1e-3 / 1e7 and an infinite far plane, for every depth format with and without
// reversed-Z. Prints the z-fighting rates (the table in docs/stability.md) and asserts that the
// default (reversed-Z, 32-bit float) resolves every pair.

#include "GlTestContext.h"
#include "StabilityHelpers.h"
#include "TestScenes.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <limits>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kTiles = 9; // one pair of surfaces per tile, distance 10^(tile - 2)
constexpr int kTile = 12; // pixels per tile side
constexpr double kYfov = 0.5;

double tileDistance(int tile) {
    return std::pow(10.0, tile - 2);
}

// A unit quad facing +Z in the XY plane.
Primitive unitQuad() {
    Primitive p;
    p.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    p.normals.assign(4, glm::vec3(0, 0, 1));
    p.indices = {0, 1, 2, 0, 2, 3};
    for (const auto& v : p.positions)
        p.bounds.extend(glm::dvec3(v));
    return p;
}

// Per tile: a red quad at distance d and a green one at d * (1 + 1e-4) behind it, both covering
// the tile's screen rectangle. `farFirst` draws every green quad before the red ones, so a depth
// buffer that cannot tell them apart shows green (a strict depth test keeps the first).
Scene pairScene(double zfar, bool farFirst) {
    SceneBuilder builder;
    Material red, green;
    red.baseColorFactor = {1, 0, 0, 1};
    green.baseColorFactor = {0, 1, 0, 1};
    red.unlit = green.unlit = true;
    const MaterialId redId = builder.addMaterial(red);
    const MaterialId greenId = builder.addMaterial(green);
    const double ty = std::tan(kYfov * 0.5), tx = ty * kTiles;
    auto addQuad = [&](int tile, double distance, MaterialId material) {
        const double x0 = -1.0 + 2.0 * tile / kTiles, x1 = -1.0 + 2.0 * (tile + 1) / kTiles;
        const glm::dvec3 centre((x0 + x1) * 0.5 * tx * distance, 0.0, -distance);
        const glm::dvec3 half((x1 - x0) * 0.5 * tx * distance, ty * distance, 1.0);
        builder.addMesh(unitQuad(), material, centre, half);
    };
    for (int pass = 0; pass < 2; ++pass) {
        const bool drawFar = (pass == 0) == farFirst;
        for (int tile = 0; tile < kTiles; ++tile) {
            const double d = tileDistance(tile);
            addQuad(tile, drawFar ? d * (1.0 + 1e-4) : d, drawFar ? greenId : redId);
        }
    }
    Camera camera;
    camera.yfov = kYfov;
    camera.znear = 1e-3;
    camera.zfar = zfar;
    builder.addCamera(camera, glm::dvec3(0.0), glm::dvec3(0.0, 0.0, -1.0));
    return builder.finish();
}

struct FightRates {
    double perTile[kTiles] = {};
    double total = 0.0;
};

// Fraction of each tile's interior pixels where the near (red) surface does not show in either
// draw order.
FightRates measure(Renderer& renderer, double zfar, DepthFormat format, bool reversedZ) {
    RenderSettings settings = plainSettings(kTile * kTiles, kTile);
    settings.depth.format = format;
    settings.depth.reversedZ = reversedZ;
    FightRates rates;
    std::vector<int> wrong(size_t(kTiles) * kTile * kTile, 0);
    for (bool farFirst : {false, true}) {
        Scene scene = pairScene(zfar, farFirst);
        scene.update(0.0);
        renderer.forgetScene();
        renderer.render(scene, scene.cameraNodes().front(), settings);
        const RgbaImageF hdr = renderer.readUnblurredHdr();
        REQUIRE(countNonFinite(hdr) == 0);
        for (int tile = 0; tile < kTiles; ++tile)
            for (int y = 2; y < kTile - 2; ++y)
                for (int x = 2; x < kTile - 2; ++x) {
                    const float* p = hdr.at(tile * kTile + x, y);
                    // Wrong: the far quad, or neither (depth rounded onto the cleared far
                    // value fails the strict test).
                    if (!(p[0] > 0.5f && p[1] < 0.5f))
                        wrong[size_t(tile) * kTile * kTile + size_t(y) * kTile + size_t(x)] = 1;
                }
    }
    const int interior = (kTile - 4) * (kTile - 4);
    int all = 0;
    for (int tile = 0; tile < kTiles; ++tile) {
        int count = 0;
        for (int i = 0; i < kTile * kTile; ++i)
            count += wrong[size_t(tile) * kTile * kTile + size_t(i)];
        rates.perTile[tile] = double(count) / interior;
        all += count;
    }
    rates.total = double(all) / (interior * kTiles);
    return rates;
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE(
        "depth: reversed-Z with 32-bit float depth resolves surfaces 1e-4 apart at 1e-3..1e7") {
        requireGlContext();
        Renderer renderer;
        const double inf = std::numeric_limits<double>::infinity();
        std::printf("z-fighting rate, surfaces 1e-4 relative depth apart, near 1e-3, distances "
                    "1e-2..1e6\n%-5s %-4s %-9s %-6s  per distance\n",
                    "far", "fmt", "convention", "total");
        for (double zfar : {1e7, inf}) {
            for (DepthFormat format :
                 {DepthFormat::Fixed16, DepthFormat::Fixed24, DepthFormat::Float32}) {
                for (bool reversed : {false, true}) {
                    const FightRates r = measure(renderer, zfar, format, reversed);
                    std::printf("%-5s %-4s %-9s %5.1f%%  ", zfar == inf ? "inf" : "1e7",
                                toString(format), reversed ? "reversed" : "standard",
                                r.total * 100.0);
                    for (double rate : r.perTile)
                        std::printf(" %5.1f", rate * 100.0);
                    std::printf("\n");
                    if (format == DepthFormat::Float32 && reversed) {
                        INFO("far " << zfar);
                        CHECK(r.total == 0.0); // the design's claim: no pair fights
                    }
                    if (format == DepthFormat::Float32 && !reversed) {
                        // The comparison is real: standard depth fights far from the camera.
                        CHECK(r.perTile[kTiles - 1] > 0.5);
                        CHECK(r.perTile[0] == 0.0);
                    }
                }
            }
        }
    }

    TEST_CASE("depth: every format and convention renders the same scene the same way") {
        requireGlContext();
        // A lit sphere in front of a plane, well resolved by any depth buffer: every combination
        // the benchmark sweeps must give the same image (the convention changes nothing visible).
        SceneBuilder builder;
        const MaterialId id = builder.addMaterial(matteMaterial({0.8f, 0.6f, 0.4f}));
        builder.addMesh(makeSphere(1.0, 24, 12), id, glm::dvec3(0.0));
        builder.addMesh(makeBox({3.0f, 3.0f, 0.1f}), id, glm::dvec3(0.0, 0.0, -2.0));
        Light sun;
        sun.type = LightType::Directional;
        sun.intensity = 3.0f;
        builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(-0.3, -0.5, -1.0)));
        Camera camera;
        camera.yfov = 0.9;
        camera.znear = 0.1;
        camera.zfar = 100.0;
        const NodeId cameraNode = builder.addCamera(camera, glm::dvec3(0.5, 0.5, 5.0), {});
        Scene scene = builder.finish();
        scene.update(0.0);
        Renderer renderer;
        RenderSettings settings = plainSettings(48, 48);
        settings.shadows.enabled = true;
        settings.motionBlur.enabled = true;
        settings.motionBlur.source = VelocitySource::Camera; // reads the depth buffer
        renderer.render(scene, cameraNode, settings);
        const RgbaImageF reference = renderer.readHdr();
        for (DepthFormat format :
             {DepthFormat::Fixed16, DepthFormat::Fixed24, DepthFormat::Float32})
            for (bool reversed : {false, true}) {
                settings.depth.format = format;
                settings.depth.reversedZ = reversed;
                renderer.render(scene, cameraNode, settings);
                const RgbaImageF image = renderer.readHdr();
                INFO(toString(format) << (reversed ? " reversed" : " standard"));
                CHECK(countNonFinite(image) == 0);
                CHECK(maxAbsDifference(image, reference) < 1e-3f);
                // A still camera reconstructs zero velocity from any depth convention.
                const RgbaImageF unblurred = renderer.readUnblurredHdr();
                CHECK(maxAbsDifference(image, unblurred) == 0.0f);
            }
    }

} // TEST_SUITE
