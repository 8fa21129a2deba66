// Points and lines (docs/rendering.md, "Points and lines"): drawn unlit in base colour x vertex
// colour, one pixel per point and one pixel wide, LINE_LOOP closed; they write velocity and cast
// no shadow. Measured on 64x64 renders by an orthographic camera whose view is x, y in [-1, 1],
// so image pixel (px, py) has its centre at x = (px + 0.5) / 32 - 1, y = 1 - (py + 0.5) / 32.

#include "GlTestContext.h"
#include "TestScenes.h"

#include "scenegraph/DataUri.h"
#include "scenegraph/GltfLoader.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <string>
#include <vector>

using namespace penumbra;
using namespace penumbra::test;

namespace {

constexpr int kSize = 64;

// The world position (z = 0) of image pixel (px, py)'s centre.
glm::vec3 pixelCentre(int px, int py) {
    return {(float(px) + 0.5f) / 32.0f - 1.0f, 1.0f - (float(py) + 0.5f) / 32.0f, 0.0f};
}

NodeId addFrontCamera(SceneBuilder& builder) {
    Camera camera;
    camera.type = Camera::Type::Orthographic;
    camera.xmag = camera.ymag = 1.0;
    camera.znear = 0.1;
    camera.zfar = 20.0;
    return builder.addCamera(camera, glm::dvec3(0.0, 0.0, 5.0), glm::dvec3(0.0));
}

// A material that would be lit if it were a surface: a glossy dielectric, not unlit.
Material pointsMaterial() {
    Material m;
    m.baseColorFactor = {0.5f, 0.75f, 1.0f, 1.0f};
    m.metallicFactor = 0.0f;
    m.roughnessFactor = 0.3f;
    m.emissiveFactor = {0.125f, 0.0f, 0.0f}; // three.js's points and lines have no emission
    return m;
}

Primitive pixelPrimitive(PrimitiveMode mode, const std::vector<glm::ivec2>& pixels,
                         const std::vector<glm::vec4>& colors, std::vector<uint32_t> indices) {
    Primitive p;
    p.mode = mode;
    for (const glm::ivec2& px : pixels) {
        p.positions.push_back(pixelCentre(px.x, px.y));
        p.bounds.extend(glm::dvec3(p.positions.back()));
    }
    p.colors = colors;
    p.indices = std::move(indices);
    return p;
}

// Lit the way a surface would notice: the default light (shadowed) and a strong ambient term.
RenderSettings litSettings() {
    RenderSettings settings;
    settings.width = settings.height = kSize;
    settings.motionBlur.enabled = false;
    settings.ambient = glm::vec3(0.25f);
    settings.keepHdr = true;
    return settings;
}

bool isBackground(const float* pixel) {
    return pixel[0] == 0.0f && pixel[1] == 0.0f && pixel[2] == 0.0f;
}

struct Render {
    RgbaImageF hdr;
    FrameStats stats;
};

Render render(Scene& scene, NodeId camera, const RenderSettings& settings) {
    scene.update(0.0);
    Renderer renderer;
    Render out;
    out.stats = renderer.render(scene, CameraView::fromNode(scene, camera), settings);
    out.hdr = renderer.readUnblurredHdr();
    CHECK(glGetError() == GL_NO_ERROR);
    return out;
}

// A glTF file with one primitive of `mode` through the pixel centres `corners` (drawn in order,
// no indices), every vertex coloured `color`, pointsMaterial()'s base colour, and the front
// camera: what the loader makes of LINE_LOOP and LINE_STRIP is what this draws.
std::string lineFile(int mode, const std::vector<glm::ivec2>& corners, const glm::vec4& color) {
    std::vector<float> floats;
    for (const glm::ivec2& px : corners) {
        const glm::vec3 p = pixelCentre(px.x, px.y);
        floats.insert(floats.end(), {p.x, p.y, p.z});
    }
    const size_t positionBytes = floats.size() * sizeof(float);
    for (size_t i = 0; i < corners.size(); ++i)
        floats.insert(floats.end(), {color.r, color.g, color.b, color.a});
    std::vector<uint8_t> bytes(floats.size() * sizeof(float));
    std::memcpy(bytes.data(), floats.data(), bytes.size());
    const glm::vec4 base = pointsMaterial().baseColorFactor;
    nlohmann::json doc = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0, 1}}}}},
        {"nodes", {{{"mesh", 0}}, {{"camera", 0}, {"translation", {0.0, 0.0, 5.0}}}}},
        {"cameras",
         {{{"type", "orthographic"},
           {"orthographic", {{"xmag", 1.0}, {"ymag", 1.0}, {"znear", 0.1}, {"zfar", 20.0}}}}}},
        {"materials",
         {{{"pbrMetallicRoughness",
            {{"baseColorFactor", {base.r, base.g, base.b, base.a}},
             {"metallicFactor", 0.0},
             {"roughnessFactor", 0.3}}}}}},
        {"meshes",
         {{{"primitives",
            {{{"attributes", {{"POSITION", 0}, {"COLOR_0", 1}}},
              {"material", 0},
              {"mode", mode}}}}}}},
        {"buffers",
         {{{"byteLength", bytes.size()},
           {"uri", "data:application/octet-stream;base64," + encodeBase64(bytes)}}}},
        {"bufferViews",
         {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", positionBytes}},
          {{"buffer", 0},
           {"byteOffset", positionBytes},
           {"byteLength", bytes.size() - positionBytes}}}},
        {"accessors",
         {{{"bufferView", 0},
           {"componentType", 5126},
           {"count", corners.size()},
           {"type", "VEC3"},
           {"min", {-1.0, -1.0, 0.0}},
           {"max", {1.0, 1.0, 0.0}}},
          {{"bufferView", 1},
           {"componentType", 5126},
           {"count", corners.size()},
           {"type", "VEC4"}}}},
    };
    return doc.dump();
}

// The image of a LINE_LOOP (2) or LINE_STRIP (3) through (8, 8), (55, 8), (55, 55), (8, 55).
Render renderSquare(int mode, const glm::vec4& color) {
    const std::string file = lineFile(mode, {{8, 8}, {55, 8}, {55, 55}, {8, 55}}, color);
    LoadReport report;
    std::optional<Scene> scene = loadGltfFromMemory(
        {reinterpret_cast<const uint8_t*>(file.data()), file.size()}, ".", "square.gltf", report);
    REQUIRE_MESSAGE(scene, report.error);
    CHECK(report.warnings.empty());
    REQUIRE(scene->cameraNodes().size() == 1);
    return render(*scene, scene->cameraNodes()[0], litSettings());
}

} // namespace

TEST_SUITE("gl") {

    TEST_CASE("points: a POINTS primitive lights exactly its points' pixels, unlit") {
        requireGlContext();
        SceneBuilder builder;
        const std::vector<glm::ivec2> pixels = {{10, 12}, {40, 50}, {0, 0}, {63, 31}, {31, 63}};
        const std::vector<glm::vec4> colors = {{1.0f, 1.0f, 1.0f, 1.0f},
                                               {0.5f, 0.5f, 0.5f, 1.0f},
                                               {0.25f, 1.0f, 0.75f, 1.0f},
                                               {1.0f, 0.0f, 0.5f, 1.0f},
                                               {0.75f, 0.25f, 1.0f, 1.0f}};
        builder.addMesh(pixelPrimitive(PrimitiveMode::Points, pixels, colors, {}),
                        builder.addMaterial(pointsMaterial()), glm::dvec3(0.0));
        // The same points 3 units to the right, wholly outside the view: culled by their bounds.
        builder.addMesh(pixelPrimitive(PrimitiveMode::Points, pixels, colors, {}),
                        builder.addMaterial(pointsMaterial()), glm::dvec3(3.0, 0.0, 0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        const Render frame = render(scene, camera, litSettings());

        const glm::vec3 base(pointsMaterial().baseColorFactor);
        for (size_t i = 0; i < pixels.size(); ++i) {
            CAPTURE(i);
            const float* pixel = frame.hdr.at(pixels[i].x, pixels[i].y);
            // Products of binary fractions: exact in float and in the RGBA16F target.
            const glm::vec3 expected = base * glm::vec3(colors[i]);
            CHECK(pixel[0] == expected.r);
            CHECK(pixel[1] == expected.g);
            CHECK(pixel[2] == expected.b);
        }
        int lit = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                lit += isBackground(frame.hdr.at(x, y)) ? 0 : 1;
        CHECK(lit == int(pixels.size())); // one pixel each, nothing else
        // The default light casts shadows, but points cast none: its map draws nothing.
        CHECK(frame.stats.shadowDraws == 0);
        CHECK(frame.stats.mainDraws == 1);
        CHECK(frame.stats.outOfView == 1);
    }

    TEST_CASE("lines: a LINE_LOOP covers its closing segment, one pixel wide; a strip does not") {
        requireGlContext();
        const glm::vec4 color(0.5f, 1.0f, 0.25f, 1.0f);
        const Render loop = renderSquare(2, color);
        const Render strip = renderSquare(3, color);
        const glm::vec3 expected =
            glm::vec3(pointsMaterial().baseColorFactor) * glm::vec3(color); // (0.25, 0.75, 0.25)
        auto isLine = [&](const RgbaImageF& image, int x, int y) {
            const float* pixel = image.at(x, y);
            return pixel[0] == expected.r && pixel[1] == expected.g && pixel[2] == expected.b;
        };
        // Away from the corners (where the rasteriser's segment ends are its own business).
        for (int t = 12; t <= 51; ++t) {
            CAPTURE(t);
            for (const Render* frame : {&loop, &strip}) {
                const RgbaImageF& image = frame->hdr;
                CHECK(isLine(image, t, 8));  // top, 0-1
                CHECK(isLine(image, 55, t)); // right, 1-2
                CHECK(isLine(image, t, 55)); // bottom, 2-3
                // One pixel wide: the neighbours across each line are background.
                CHECK(isBackground(image.at(t, 7)));
                CHECK(isBackground(image.at(t, 9)));
                CHECK(isBackground(image.at(54, t)));
                CHECK(isBackground(image.at(56, t)));
                CHECK(isBackground(image.at(t, 54)));
                CHECK(isBackground(image.at(t, 56)));
                CHECK(isBackground(image.at(7, t)));
                CHECK(isBackground(image.at(9, t)));
            }
            CHECK(isLine(loop.hdr, 8, t)); // the closing segment 3-0
            CHECK(isBackground(strip.hdr.at(8, t)));
        }
        CHECK(isBackground(loop.hdr.at(31, 31))); // lines have no inside
        CHECK(loop.stats.shadowDraws == 0);
    }

    TEST_CASE("points and lines write velocity as the node moves") {
        requireGlContext();
        SceneBuilder builder;
        const NodeId point = builder.addMesh(
            pixelPrimitive(PrimitiveMode::Points, {{20, 30}}, {glm::vec4(1.0f)}, {}),
            builder.addMaterial(pointsMaterial()), glm::dvec3(0.0));
        const NodeId line =
            builder.addMesh(pixelPrimitive(PrimitiveMode::Lines, {{10, 50}, {30, 50}}, {}, {}),
                            builder.addMaterial(pointsMaterial()), glm::dvec3(0.0));
        const NodeId camera = addFrontCamera(builder);
        Scene scene = builder.finish();
        scene.update(0.0);
        // Both move 8 pixels right (0.25 in NDC) in one frame: velocity 0.125 texture units.
        Transform moved;
        moved.translation = glm::dvec3(0.25, 0.0, 0.0);
        scene.setTransform(point, moved);
        scene.setTransform(line, moved);
        scene.update(1.0 / 30.0);
        RenderSettings settings = litSettings();
        settings.motionBlur.enabled = true;
        Renderer renderer;
        renderer.render(scene, CameraView::fromNode(scene, camera), settings);
        const RgbaImageF velocity = renderer.readVelocity();
        CHECK(glGetError() == GL_NO_ERROR);
        for (const glm::ivec2 pixel :
             {glm::ivec2(28, 30), glm::ivec2(28, 50), glm::ivec2(34, 50)}) {
            CAPTURE(pixel.x);
            CAPTURE(pixel.y);
            CHECK(velocity.at(pixel.x, pixel.y)[0] == 0.125f);
            CHECK(velocity.at(pixel.x, pixel.y)[1] == 0.0f);
        }
        CHECK(velocity.at(20, 30)[0] == 0.0f); // where the point was: background, no motion
    }

    TEST_CASE("points and lines cast no shadow: a lit quad behind them is unchanged") {
        requireGlContext();
        auto build = [](bool withLines) {
            SceneBuilder builder;
            builder.addMesh(makeQuad(1.0f, 0.0f),
                            builder.addMaterial(matteMaterial(glm::vec3(0.8f))), glm::dvec3(0.0));
            if (withLines) {
                // A grid of lines and a row of points half a unit in front of the quad.
                std::vector<glm::ivec2> ends;
                std::vector<uint32_t> indices;
                for (int i = 0; i < 8; ++i) {
                    ends.push_back({4 + 8 * i, 2});
                    ends.push_back({4 + 8 * i, 61});
                    indices.push_back(uint32_t(2 * i));
                    indices.push_back(uint32_t(2 * i + 1));
                }
                builder.addMesh(pixelPrimitive(PrimitiveMode::Lines, ends, {}, indices),
                                builder.addMaterial(pointsMaterial()), glm::dvec3(0.0, 0.0, 0.5));
                builder.addMesh(
                    pixelPrimitive(PrimitiveMode::Points, {{8, 20}, {16, 20}, {24, 20}}, {}, {}),
                    builder.addMaterial(pointsMaterial()), glm::dvec3(0.0, 0.0, 0.5));
            }
            // An oblique directional light and a point light in front, both shadowed: a cast
            // shadow would land beside the lines, on pixels the lines do not cover.
            Light sun;
            sun.type = LightType::Directional;
            sun.intensity = 2.0f;
            builder.addLight(sun, aimAlong(glm::dvec3(0.0), glm::dvec3(0.6, -0.4, -1.0)));
            Light lamp;
            lamp.type = LightType::Point;
            lamp.intensity = 4.0f;
            builder.addLight(lamp, glm::translate(glm::dmat4(1.0), glm::dvec3(-0.5, 0.5, 1.5)));
            const NodeId camera = addFrontCamera(builder);
            return std::make_pair(builder.finish(), camera);
        };
        auto [plain, plainCamera] = build(false);
        auto [lined, linedCamera] = build(true);
        RenderSettings settings = litSettings();
        settings.defaultLight = false;
        const Render without = render(plain, plainCamera, settings);
        const Render with = render(lined, linedCamera, settings);
        CHECK(with.stats.shadowDraws == without.stats.shadowDraws);
        CHECK(with.stats.shadowMaps == 2);
        const glm::vec3 line = glm::vec3(pointsMaterial().baseColorFactor); // no vertex colour
        int covered = 0, compared = 0;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                const float* a = with.hdr.at(x, y);
                const float* b = without.hdr.at(x, y);
                if (a[0] == line.r && a[1] == line.g && a[2] == line.b) {
                    ++covered;
                    continue;
                }
                ++compared;
                CAPTURE(x);
                CAPTURE(y);
                REQUIRE(a[0] == b[0]);
                REQUIRE(a[1] == b[1]);
                REQUIRE(a[2] == b[2]);
            }
        MESSAGE(covered << " pixels covered by lines and points");
        // 8 lines over rows 2..61 (an end pixel is the rasteriser's choice) and 3 points.
        CHECK(covered >= 8 * 58 + 3);
        CHECK(covered <= 8 * 60 + 3);
        CHECK(compared == kSize * kSize - covered);
    }

} // TEST_SUITE
