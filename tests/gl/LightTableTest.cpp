// The frame's light table (render/core/LightTable.h) and the default-light policy
// (render/core/DefaultLight.h), on the CPU: the shader order rule with made-up shadow slots, the
// mapping between the two orders, the GpuLight packing of each light type against values
// worked out by hand, and the errors for slots the frame does not have.

#include "render/core/LightTable.h"
#include "render/core/DefaultLight.h"

#include "scenegraph/Scene.h"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

using namespace penumbra;

namespace {

// Six point lights in a row, light i at x = i with intensity pi * (i + 1), so each one's
// diffuse red is i + 1 (toPhongLight divides by pi): the test can tell them apart.
Scene sixLights() {
    Scene scene;
    for (size_t i = 0; i < 6; ++i) {
        Light light;
        light.type = LightType::Point;
        light.intensity = std::numbers::pi_v<float> * float(i + 1);
        scene.lights.push_back(light);
        Node node;
        node.light = LightId{i};
        node.trs.translation = glm::dvec3(double(i), 0.0, 0.0);
        scene.addNode(std::move(node));
    }
    REQUIRE(scene.finalize().empty());
    scene.update(0.0);
    return scene;
}

LightTable::Shadow slot2D(int slot) {
    LightTable::Shadow shadow;
    shadow.slot = slot;
    return shadow;
}

LightTable::Shadow slotCube(int slot) {
    LightTable::Shadow shadow;
    shadow.slot = slot;
    shadow.cube = true;
    return shadow;
}

std::string arrangeError(LightTable& table, size_t maps2D, size_t cubes) {
    try {
        table.arrange(maps2D, cubes, glm::dvec3(0.0), 0.0f);
    } catch (const std::logic_error& e) {
        return e.what();
    }
    return "(no error)";
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("light table: gather takes the active nodes' lights in scene order") {
        Scene scene = sixLights();
        LightTable table;
        table.gather(scene);
        REQUIRE(table.size() == 6);
        for (size_t i = 0; i < 6; ++i) {
            CAPTURE(i);
            CHECK(table.lightIds()[i] == LightId{i});
            CHECK(table.sceneLights()[i].position == glm::dvec4(double(i), 0.0, 0.0, 1.0));
            CHECK(table.sceneLights()[i].diffuse.r == doctest::Approx(double(i + 1)));
        }
        // A second gather starts over: the same six, not twelve.
        table.gather(scene);
        CHECK(table.size() == 6);
        // A node whose light index is past the scene's lights (the array shrank after
        // finalize()) is skipped, not read.
        scene.lights.pop_back();
        table.gather(scene);
        CHECK(table.size() == 5);
    }

    TEST_CASE("light table: 2D slots first, cube slots next, then the unshadowed in scene order") {
        const Scene scene = sixLights();
        LightTable table;
        table.gather(scene);
        // Scene order 0..5: unshadowed, cube 1, 2D 1, unshadowed, 2D 0, cube 0.
        table.setShadow(1, slotCube(1));
        table.setShadow(2, slot2D(1));
        table.setShadow(4, slot2D(0));
        table.setShadow(5, slotCube(0));
        table.arrange(2, 2, glm::dvec3(0.0), 0.0f);

        // 2D slot i at i, cube slot j at maps2D + j, the unshadowed after in scene order.
        const std::array<size_t, 6> expectedScene = {4, 2, 5, 1, 0, 3};
        REQUIRE(table.gpuLights().size() == 6);
        REQUIRE(table.frameLights().size() == 6);
        for (size_t at = 0; at < 6; ++at) {
            CAPTURE(at);
            const size_t i = expectedScene[at];
            CHECK(table.sceneIndex(at) == i);
            CHECK(table.shaderIndex(i) == at);
            // frameLights() is the scene light that sits there, and so is the packed light.
            CHECK(table.frameLights()[at].position == glm::dvec4(double(i), 0.0, 0.0, 1.0));
            CHECK(table.gpuLights()[at].position == glm::vec4(float(i), 0.0f, 0.0f, 1.0f));
            CHECK(table.gpuLights()[at].diffuse.r == doctest::Approx(double(i + 1)));
        }
        const std::array<glm::ivec4, 6> expectedShadow = {
            glm::ivec4(0, 0, 0, 0), glm::ivec4(1, 0, 0, 0),  glm::ivec4(0, 1, 0, 0),
            glm::ivec4(1, 1, 0, 0), glm::ivec4(-1, 0, 0, 0), glm::ivec4(-1, 0, 0, 0)};
        for (size_t at = 0; at < 6; ++at) {
            CAPTURE(at);
            CHECK(table.gpuLights()[at].shadow == expectedShadow[at]);
        }
        // The scene order is untouched.
        for (size_t i = 0; i < 6; ++i)
            CHECK(table.sceneLights()[i].position.x == double(i));
    }

    TEST_CASE("light table: without shadows the shader order is the scene order") {
        const Scene scene = sixLights();
        LightTable table;
        table.gather(scene);
        table.arrange(0, 0, glm::dvec3(0.0), 0.0f);
        for (size_t i = 0; i < 6; ++i) {
            CHECK(table.shaderIndex(i) == i);
            CHECK(table.frameLights()[i].position.x == double(i));
        }
        // Unranged point lights: lit everywhere in the clustered lists.
        CHECK(table.rangedLightCount() == 0);
        CHECK(table.clusterLights()[3].range == 0.0);
    }

    TEST_CASE("light table: packs a spot light camera-relative with its 2D shadow") {
        PhongLight spot;
        spot.type = LightType::Spot;
        spot.position = glm::dvec4(1e6 + 3.0, 2.0, -4.0, 1.0);
        spot.spotDirection = glm::dvec3(0.0, -1.0, 0.0);
        spot.diffuse = glm::vec4(0.5f, 0.25f, 0.125f, 1.0f);
        spot.specular = glm::vec4(0.1f, 0.2f, 0.3f, 1.0f);
        spot.ambient = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
        spot.cosInnerCone = 0.9f;
        spot.cosOuterCone = 0.8f;
        spot.constantAttenuation = 0.0f;
        spot.linearAttenuation = 0.0f;
        spot.quadraticAttenuation = 1.0f;
        spot.range = 12.0f;
        LightTable::Shadow shadow;
        shadow.slot = 3;
        shadow.matrix = glm::mat4(2.0f);
        shadow.normalOffset = 0.02f;
        shadow.nearPlane = 0.5f;
        shadow.farPlane = 12.0f;

        // A camera far out on x: the subtraction happens in double, so the float keeps 3.0.
        const GpuLight gpu = LightTable::pack(spot, shadow, glm::dvec3(1e6, 0.0, 0.0), 0.0005f);
        CHECK(gpu.position == glm::vec4(3.0f, 2.0f, -4.0f, 1.0f));
        CHECK(gpu.spotDirection == glm::vec4(0.0f, -1.0f, 0.0f, 0.0f));
        CHECK(gpu.diffuse == glm::vec4(0.5f, 0.25f, 0.125f, 1.0f));
        CHECK(gpu.specular == glm::vec4(0.1f, 0.2f, 0.3f, 1.0f));
        CHECK(gpu.ambient == glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
        CHECK(gpu.cone == glm::vec4(0.9f, 0.8f, 12.0f, 2.0f)); // type 2: LIGHT_SPOT
        CHECK(gpu.attenuation == glm::vec4(0.0f, 0.0f, 1.0f, 0.0f));
        CHECK(gpu.shadow == glm::ivec4(3, 0, 0, 0));
        CHECK(gpu.shadowParams == glm::vec4(0.0005f, 0.02f, 0.5f, 12.0f));
        CHECK(gpu.shadowMatrix == glm::mat4(2.0f));
    }

    TEST_CASE("light table: packs a point light with its cube and a directional one as a "
              "direction") {
        PhongLight point;
        point.type = LightType::Point;
        point.position = glm::dvec4(-1.0, 5.0, 2.0, 1.0);
        point.range = 0.0f;
        LightTable::Shadow cube;
        cube.slot = 1;
        cube.cube = true;
        cube.normalOffset = 0.004f;
        cube.nearPlane = 0.05f;
        cube.farPlane = 30.0f;
        const GpuLight gpuPoint = LightTable::pack(point, cube, glm::dvec3(1.0, 1.0, 1.0), 0.001f);
        CHECK(gpuPoint.position == glm::vec4(-2.0f, 4.0f, 1.0f, 1.0f));
        CHECK(gpuPoint.cone.w == 1.0f);                                   // LIGHT_POINT
        CHECK(gpuPoint.cone.z == 0.0f);                                   // unlimited range
        CHECK(gpuPoint.attenuation == glm::vec4(1.0f, 0.0f, 0.0f, 0.0f)); // PhongLight's default
        CHECK(gpuPoint.shadow == glm::ivec4(1, 1, 0, 0));
        CHECK(gpuPoint.shadowParams == glm::vec4(0.001f, 0.004f, 0.05f, 30.0f));
        CHECK(gpuPoint.shadowMatrix == glm::mat4(1.0f));

        PhongLight sun;
        sun.type = LightType::Directional;
        sun.position = glm::dvec4(0.0, 0.6, 0.8, 0.0);
        sun.spotDirection = glm::dvec3(0.0, -0.6, -0.8);
        // A direction does not move with the camera.
        const GpuLight gpuSun =
            LightTable::pack(sun, LightTable::Shadow{}, glm::dvec3(50.0, -7.0, 3.0), 0.001f);
        CHECK(gpuSun.position == glm::vec4(0.0f, 0.6f, 0.8f, 0.0f));
        CHECK(gpuSun.spotDirection == glm::vec4(0.0f, -0.6f, -0.8f, 0.0f));
        CHECK(gpuSun.cone.w == 0.0f); // LIGHT_DIRECTIONAL
        CHECK(gpuSun.shadow == glm::ivec4(-1, 0, 0, 0));
    }

    TEST_CASE("light table: the cluster input lists ranged point and spot lights in shader "
              "order") {
        Scene scene = sixLights();
        scene.lights[2].range = 7.0f;
        scene.lights[5].range = 3.0f;
        scene.update(0.0);
        LightTable table;
        table.gather(scene);
        table.setShadow(5, slot2D(0));
        table.arrange(1, 0, glm::dvec3(0.0, 1.0, 0.0), 0.0f);
        // Shader order: 5 (2D slot 0), then 0, 1, 2, 3, 4.
        REQUIRE(table.clusterLights().size() == 6);
        CHECK(table.rangedLightCount() == 2);
        CHECK(table.clusterLights()[0].position == glm::dvec3(5.0, -1.0, 0.0));
        CHECK(table.clusterLights()[0].range == 3.0);
        CHECK(table.clusterLights()[3].position == glm::dvec3(2.0, -1.0, 0.0));
        CHECK(table.clusterLights()[3].range == 7.0);
        CHECK(table.clusterLights()[1].range == 0.0);
    }

    TEST_CASE("light table: slots the frame does not have are errors that name the light") {
        const Scene scene = sixLights();
        LightTable table;
        table.gather(scene);

        table.setShadow(4, slot2D(2));
        CHECK(arrangeError(table, 2, 0) ==
              "LightTable::arrange(): light 4 has 2D shadow slot 2 but the frame has 2 2D maps");

        table.gather(scene);
        table.setShadow(1, slotCube(0));
        table.setShadow(3, slotCube(0));
        CHECK(arrangeError(table, 0, 2) ==
              "LightTable::arrange(): lights 1 and 3 both have cube shadow slot 0");

        // Two maps but one shadowed light: the unshadowed ones would run past the array.
        table.gather(scene);
        table.setShadow(0, slot2D(0));
        CHECK(arrangeError(table, 2, 0) == "LightTable::arrange(): 2 2D and 0 cube maps but "
                                           "fewer of the 6 lights have a slot");
    }

    TEST_CASE("default light: only a frame without scene lights gets the camera light") {
        RenderSettings settings;
        CameraView camera;
        // The camera turned 90 degrees to the left (about +Y) and moved: only the turn counts.
        camera.world = glm::translate(glm::dmat4(1.0), glm::dvec3(5.0, 6.0, 7.0)) *
                       glm::rotate(glm::dmat4(1.0), std::numbers::pi / 2, glm::dvec3(0, 1, 0));
        const std::optional<PhongLight> light = defaultLight(0, settings, camera);
        REQUIRE(light);
        CHECK(light->type == LightType::Directional);
        // It shines along (0.4, -0.6, -1) in camera space; the turn maps camera (x, y, z) to
        // world (z, y, -x), so it shines along (-1, -0.6, -0.4) / |.| in the world, and
        // position.xyz (towards the light) is the opposite.
        const double length = std::sqrt(0.4 * 0.4 + 0.6 * 0.6 + 1.0);
        CHECK(light->spotDirection.x == doctest::Approx(-1.0 / length));
        CHECK(light->spotDirection.y == doctest::Approx(-0.6 / length));
        CHECK(light->spotDirection.z == doctest::Approx(-0.4 / length));
        CHECK(light->position.x == doctest::Approx(1.0 / length));
        CHECK(light->position.y == doctest::Approx(0.6 / length));
        CHECK(light->position.z == doctest::Approx(0.4 / length));
        CHECK(light->position.w == 0.0);
        // 3 lux of white: 3 / pi of radiance.
        CHECK(light->diffuse.r == doctest::Approx(3.0 / std::numbers::pi));

        CHECK_FALSE(defaultLight(1, settings, camera));
        settings.defaultLight = false;
        CHECK_FALSE(defaultLight(0, settings, camera));
    }

    TEST_CASE("light table: the default light goes last with an invalid id") {
        const Scene scene = sixLights();
        LightTable table;
        table.gather(scene);
        PhongLight extra;
        extra.type = LightType::Directional;
        table.addDefaultLight(extra);
        REQUIRE(table.size() == 7);
        CHECK_FALSE(table.lightIds()[6].valid());
        CHECK(table.sceneLights()[6].type == LightType::Directional);
    }
}
