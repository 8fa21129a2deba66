// The benchmark's GL-free parts: percentiles, Pareto fronts, result tables, gnuplot charts, the
// blur's tap count, the assembled stress and motion scenes, each against values worked out by
// hand.

#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/BlurTapCost.h"
#include "render/benchmark/GnuplotChart.h"
#include "render/benchmark/ParetoFront.h"
#include "render/benchmark/ResultTable.h"
#include "render/benchmark/ShadowTapCost.h"
#include "render/benchmark/Statistics.h"
#include "render/image/ImageIo.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

using namespace penumbra;

TEST_CASE("percentiles interpolate between order statistics") {
    const std::array<double, 5> values{5.0, 1.0, 4.0, 2.0, 3.0};
    const Spread spread = summarize(values);
    CHECK(spread.count == 5);
    CHECK(spread.median == 3.0);
    CHECK(spread.p10 == doctest::Approx(1.4)); // position 0.4 between 1 and 2
    CHECK(spread.p90 == doctest::Approx(4.6));
    const std::array<double, 2> pair{10.0, 20.0};
    CHECK(summarize(pair).median == 15.0);
    CHECK(summarize(std::span<const double>{}).median == 0.0);
}

TEST_CASE("per-pair ratios: a known cost ratio survives a slow stretch, the ratio of medians "
          "would not") {
    // The second setup costs exactly 3x the first; frame pairs 2 and 3 ran on a machine 4x and
    // 10x slower (both frames of the pair). Every pair's ratio is 3.
    const std::array<double, 5> first{2.0, 2.0, 8.0, 20.0, 2.0};
    const std::array<double, 5> second{6.0, 6.0, 24.0, 60.0, 6.0};
    const Spread ratio = pairRatios(first, second);
    CHECK(ratio.count == 5);
    CHECK(ratio.median == doctest::Approx(3.0));
    CHECK(ratio.p10 == doctest::Approx(3.0));
    CHECK(ratio.p90 == doctest::Approx(3.0));
    // Pairs of cost ratio 3, 1 and 4: the median pair says 3, while the sides' medians (2 and 3)
    // would say 1.5.
    const std::array<double, 3> a{1.0, 2.0, 3.0}, b{3.0, 2.0, 12.0};
    const Spread mixed = pairRatios(a, b);
    CHECK(mixed.median == doctest::Approx(3.0));
    CHECK(summarize(b).median / summarize(a).median == doctest::Approx(1.5));
    CHECK(mixed.p10 == doctest::Approx(1.4)); // sorted 1, 3, 4: position 0.2 between 1 and 3
    CHECK(mixed.p90 == doctest::Approx(3.8)); // position 1.8 between 3 and 4
    // A pair whose first time is 0 (the pass did not run) is left out, not divided by.
    const std::array<double, 3> withZero{0.0, 5.0, 10.0}, other{7.0, 10.0, 40.0};
    const Spread skipped = pairRatios(withZero, other);
    CHECK(skipped.count == 2);
    CHECK(skipped.median == doctest::Approx(3.0)); // 2 and 4
}

TEST_CASE("the Pareto front keeps exactly the non-dominated points") {
    // cost, error: (1, 5) (2, 3) (3, 4) dominated by (2, 3), (4, 1), (2, 6) dominated, (5, 1)
    // dominated by (4, 1).
    const std::vector<CostError> points{{1, 5}, {2, 3}, {3, 4}, {4, 1}, {2, 6}, {5, 1}};
    CHECK(paretoFront(points) == std::vector<size_t>{0, 1, 3});
    const std::vector<CostError> twins{{1, 1}, {1, 1}};
    CHECK(paretoFront(twins).size() == 2);
    CHECK(paretoFront(std::span<const CostError>{}).empty());
}

TEST_CASE("result tables write CSV with RFC 4180 quoting and Markdown with escaped bars") {
    ResultTable table({"knob", "value", "ms"});
    table.addRow({"pcf", "grid16", formatNumber(12.345, 2)});
    table.addRow({"note, quoted", "say \"hi\"", formatNumber(std::nan(""), 2)});
    CHECK_THROWS_WITH_AS(table.addRow({"one"}), "ResultTable::addRow: 1 cells for 3 columns",
                         std::invalid_argument);
    std::ostringstream csv;
    table.writeCsv(csv);
    CHECK(csv.str() == "knob,value,ms\npcf,grid16,12.35\n\"note, quoted\",\"say \"\"hi\"\"\",\n");
    std::ostringstream md;
    ResultTable bars({"a|b"});
    bars.addRow({"x|y"});
    bars.writeMarkdown(md);
    CHECK(md.str() == "| a\\|b |\n|---|\n| x\\|y |\n");
    std::ostringstream some;
    table.writeMarkdown(some, {"ms", "knob"});
    CHECK(some.str() == "| ms | knob |\n|---|---|\n| 12.35 | pcf |\n|  | note, quoted |\n");
    CHECK_THROWS_AS(table.columnIndex("nope"), std::out_of_range);
}

TEST_CASE("gnuplot draws the chart into a PNG of the requested size") {
    Chart chart;
    chart.title = "time vs error";
    chart.xLabel = "ratio";
    chart.yLabel = "misclassified %";
    chart.series.push_back({"configurations", {{1.0, 2.0, "a b"}, {1.5, 0.5, "c"}}, false, true});
    chart.series.push_back({"front", {{1.0, 2.0, ""}, {1.5, 0.5, ""}}, true, false});
    CHECK(gnuplotData(chart) == "# configurations\n1 2 a_b\n1.5 0.5 c\n\n\n# front\n1 2 -\n1.5 "
                                "0.5 -\n");

    const std::filesystem::path png =
        std::filesystem::path(PENUMBRA_TEST_OUTPUT_DIR) / "benchmark-chart.png";
    std::filesystem::remove(png);
    REQUIRE(plotPng(chart, png, 320, 200) == "");
    // Decoded by the project's one image reader: a real PNG of the requested size.
    std::string error;
    const std::optional<RgbaImage8> image = readImage8(png, error);
    REQUIRE_MESSAGE(image, error);
    CHECK(image->width == 320);
    CHECK(image->height == 200);
}

TEST_CASE("a missing gnuplot is reported, not fatal") {
    // PATH without gnuplot: the error names the package and where the script was left.
    const char* saved = std::getenv("PATH");
    const std::string path = saved ? saved : "";
    setenv("PATH", "/nonexistent", 1);
    Chart chart;
    chart.series.push_back({"s", {{1, 1, ""}}, false, false});
    const std::filesystem::path png =
        std::filesystem::path(PENUMBRA_TEST_OUTPUT_DIR) / "benchmark-nognuplot.png";
    const std::string message = plotPng(chart, png);
    setenv("PATH", path.c_str(), 1);
    CHECK(message.find("cannot run gnuplot") == 0);
    CHECK(message.find("gnuplot-nox") != std::string::npos);
    CHECK(message.find("benchmark-nognuplot.gp") != std::string::npos);
}

TEST_CASE("a light ring adds unshadowed point lights around the scene") {
    Scene scene;
    Primitive quad;
    quad.positions = {{-2, 0, -2}, {2, 0, -2}, {2, 0, 2}};
    quad.bounds.min = glm::dvec3(-2, 0, -2);
    quad.bounds.max = glm::dvec3(2, 0, 2);
    Mesh mesh;
    mesh.primitives.push_back(quad);
    mesh.bounds = quad.bounds;
    scene.meshes.push_back(mesh);
    Node node;
    node.mesh = MeshId{0u};
    scene.addNode(node);
    REQUIRE(scene.finalize() == "");
    addLightRing(scene, 8);
    scene.update(0.0);
    REQUIRE(scene.lightNodes().size() == 8);
    const double radius = 0.5 * std::sqrt(32.0); // half the bounds' diagonal
    for (NodeId id : scene.lightNodes()) {
        const glm::dvec3 p(scene.worldMatrix(id)[3]);
        CHECK(std::hypot(p.x, p.z) == doctest::Approx(radius));
        CHECK(p.y == doctest::Approx(0.6 * radius));
        CHECK_FALSE(scene.lights[scene.node(id).light.index()].castsShadows);
    }
}

#ifdef PENUMBRA_SAMPLE_ASSETS
TEST_CASE("the stress scene reaches its triangle budget from sample models") {
    std::string error;
    StressSceneInfo info;
    auto scene = buildStressScene(PENUMBRA_SAMPLE_ASSETS, 1'000'000, error, &info);
    REQUIRE_MESSAGE(scene, error);
    // DamagedHelmet 15452, Duck 4212, Fox 576 triangles (penumbra-info); the ground 2.
    CHECK(info.triangles == info.helmets * 15452 + info.ducks * 4212 + info.foxes * 576 + 2);
    CHECK(info.triangles <= 1'000'002);
    CHECK(info.triangles > 1'000'000 - 576);
    CHECK(info.helmets == 64); // 988928, then 2 ducks (8424) and 4 foxes (2304): 999656
    CHECK(info.ducks == 2);
    CHECK(info.foxes == 4);
    CHECK(scene->meshes.size() == 4); // ground + one mesh per model: instances share them
    // Cell 0 spins from phase 0: at t = 1 s (a quarter turn) its x axis points along -z.
    scene->update(1.0);
    const Node* cell = nullptr;
    NodeId cellId;
    for (size_t i = 0; i < scene->nodeCount(); ++i) {
        if (scene->nodes()[i].name.ends_with("Cell0")) {
            cell = &scene->nodes()[i];
            cellId = NodeId{i};
        }
    }
    REQUIRE(cell);
    const glm::dvec3 xAxis(scene->worldMatrix(cellId)[0]);
    CHECK(xAxis.x == doctest::Approx(0.0).epsilon(1e-6));
    CHECK(xAxis.z == doctest::Approx(-1.0).epsilon(1e-6));

    auto tiny = buildStressScene(PENUMBRA_SAMPLE_ASSETS, 10'000, error, &info);
    REQUIRE(tiny);
    CHECK(info.helmets == 0);
    CHECK(info.ducks == 2);
    CHECK(info.foxes == 2); // 8424 + 1152 = 9576; a third fox would pass 10k
    CHECK(tiny->triangleCount() == 9576 + 2);

    CHECK_FALSE(buildStressScene("/nonexistent", 1000, error));
    CHECK(error.find("/nonexistent/Models/DamagedHelmet/glTF-Binary/DamagedHelmet.glb") == 0);
}
#endif

TEST_CASE("the city scene: buildings, street lights, a street camera that sees a few percent") {
    CitySceneOptions options;
    options.buildings = 10'000;
    options.lights = 256;
    CitySceneInfo info;
    Scene city = buildCityScene(options, &info);
    CHECK(info.buildings == 10'000);
    CHECK(info.lights == 256);
    CHECK(info.extent == doctest::Approx(1200.0)); // 100 cells of 12 m
    // 10 000 buildings, the ground, the sun, 256 lamps, the camera.
    CHECK(city.nodeCount() == 10'000 + 1 + 1 + 256 + 1);
    CHECK(city.meshNodes().size() == 10'001);
    CHECK(city.cameraNodes().size() == 1);
    REQUIRE(city.lights.size() == 257);
    CHECK(city.lights[0].type == LightType::Directional);
    CHECK(city.lights[0].castsShadows);
    for (size_t i = 1; i < city.lights.size(); ++i) {
        CHECK(city.lights[i].type == LightType::Point);
        CHECK(city.lights[i].range == 10.0f);
        CHECK_FALSE(city.lights[i].castsShadows);
    }
    // A few percent in view: the "street-level camera that sees a few hundred".
    CHECK(info.visibleBuildings > 200);
    CHECK(info.visibleBuildings < 800);
    city.update(0.0);
    const Aabb bounds = city.worldBounds();
    CHECK(bounds.min.y == doctest::Approx(0.0));
    CHECK(bounds.max.y <= 40.0 + 1e-9);
    CHECK(bounds.max.y > 35.0);
    // The same scene on every build: heights and materials from a fixed hash.
    Scene again = buildCityScene(options);
    again.update(0.0);
    bool same = true;
    for (size_t i = 0; i < city.nodeCount(); ++i)
        same = same && city.worldMatrix(NodeId{i}) == again.worldMatrix(NodeId{i}) &&
               city.node(NodeId{i}).mesh == again.node(NodeId{i}).mesh;
    CHECK(same);

    // Visible only: exactly the buildings in view, the rest of the scene unchanged.
    options.visibleOnly = true;
    CitySceneInfo visibleInfo;
    Scene visible = buildCityScene(options, &visibleInfo);
    CHECK(visibleInfo.buildings == info.visibleBuildings);
    CHECK(visibleInfo.visibleBuildings == info.visibleBuildings);
    CHECK(visible.meshNodes().size() == info.visibleBuildings + 1);
    CHECK(visible.lights.size() == 257);
}

TEST_CASE("blur taps are counted with the shader's rule from the velocities") {
    // 4 x 1 pixels, velocities in texture units per frame: a shutter of 0.5 halves them.
    RgbaImageF velocity;
    velocity.width = 4;
    velocity.height = 1;
    velocity.pixels = {0.0f,  0.0f, 0, 0,  // still: its own texel
                       0.2f,  0.0f, 0, 0,  // 0.2 * 0.5 * 4 = 0.4 px: under half a pixel
                       1.0f,  0.0f, 0, 0,  // 2 px
                       30.0f, 0.0f, 0, 0}; // 60 px, clamped to 32
    MotionBlurSettings blur;
    blur.shutter = 0.5f;
    blur.samples = 12;
    blur.tapsPerPixel = 1.0f;
    blur.maxBlurPixels = 32.0f;
    blur.bilinearTaps = true;
    BlurTapCost cost = countBlurTaps(velocity, blur);
    // Taps: 1, 1, 1 + clamp(ceil(2) + 1, 2, 12) = 4, 1 + 12 = 13.
    CHECK(cost.tapsPerPixel == doctest::Approx((1 + 1 + 4 + 13) / 4.0));
    // Reads: the centre once, each bilinear tap 4: 1, 1, 1 + 12, 1 + 48.
    CHECK(cost.texelReadsPerPixel == doctest::Approx((1 + 1 + 13 + 49) / 4.0));
    CHECK(cost.blurredPercent == doctest::Approx(50.0));
    CHECK(cost.meanBlurPixels == doctest::Approx((2.0 + 32.0) / 2.0));
    CHECK(cost.maxBlurPixels == doctest::Approx(32.0));

    blur.bilinearTaps = false;
    blur.tapsPerPixel = 0.0f; // every blurred pixel its 12
    cost = countBlurTaps(velocity, blur);
    CHECK(cost.tapsPerPixel == doctest::Approx((1 + 1 + 13 + 13) / 4.0));
    CHECK(cost.texelReadsPerPixel == doctest::Approx((1 + 1 + 13 + 13) / 4.0));
    blur.samples = 1; // one sample: no blur at all
    CHECK(countBlurTaps(velocity, blur).blurredPercent == 0.0);
    CHECK(countBlurTaps(RgbaImageF{}, blur).tapsPerPixel == 0.0);
}

TEST_CASE("the motion scene: a panning camera, spinning boxes, a dolly, without sample models") {
    std::string error;
    MotionSceneInfo info;
    auto scene = buildMotionScene({}, error, &info);
    REQUIRE_MESSAGE(scene, error);
    CHECK(info.spinners == 8);
    CHECK(info.skinnedModel.empty());
    // The room (floor and 4 walls, 2 triangles each) and 9 boxes of 12.
    CHECK(info.triangles == 10 + 9 * 12);
    REQUIRE(scene->cameraNodes().size() == 1);
    const NodeId camera = scene->cameraNodes().front();
    // Turning right at 1.5 rad/s: at 1.3 s the camera looks along (sin 1.95, 0, -cos 1.95)...
    scene->update(1.3);
    const glm::dvec3 forward = -glm::dvec3(scene->worldMatrix(camera)[2]);
    CHECK(forward.x == doctest::Approx(std::sin(1.95)).epsilon(1e-5));
    CHECK(forward.z == doctest::Approx(-std::cos(1.95)).epsilon(1e-5));
    // ... and the dolly box comes at it at 5 m/s: 11 m away at 0 s, 6.5 m at 0.9 s.
    NodeId dolly;
    for (size_t i = 0; i < scene->nodeCount(); ++i)
        if (scene->nodes()[i].name == "Dolly")
            dolly = NodeId{i};
    REQUIRE(dolly.valid());
    auto distance = [&](double t) {
        scene->update(t);
        const glm::dvec3 eye(scene->worldMatrix(camera)[3]);
        const glm::dvec3 box(scene->worldMatrix(dolly)[3]);
        return glm::dot(box - eye, forward);
    };
    CHECK(distance(0.0) == doctest::Approx(11.0));
    CHECK(distance(0.95) == doctest::Approx(6.25));
    CHECK(distance(3.0) == doctest::Approx(1.5));
    // Every box is textured (a checker), so blur error is visible on every surface.
    for (const Mesh& mesh : scene->meshes)
        for (const Primitive& p : mesh.primitives) {
            CHECK(p.texcoords[0].size() == p.positions.size());
            CHECK(scene->materials[p.material.index()].baseColorTexture.valid());
        }
}

#ifdef PENUMBRA_SAMPLE_ASSETS
TEST_CASE("the motion scene's Fox runs its Run cycle, repeated up to 4 s") {
    std::string error;
    MotionSceneInfo info;
    auto scene = buildMotionScene(PENUMBRA_SAMPLE_ASSETS, error, &info);
    REQUIRE_MESSAGE(scene, error);
    CHECK(info.skinnedModel == "Fox (Run)");
    CHECK(info.triangles == 10 + 9 * 12 + 576); // the Fox: 576 triangles
    CHECK(scene->skins.size() == 1);
    // The Run cycle only (Survey and Walk dropped), its keys repeated: a joint's pose recurs one
    // cycle later, and past the file's last key the joints still move.
    const auto run = std::find_if(scene->animations.begin(), scene->animations.end(),
                                  [](const Animation& a) { return a.name == "Run"; });
    REQUIRE(run != scene->animations.end());
    CHECK(std::count_if(scene->animations.begin(), scene->animations.end(), [](const Animation& a) {
              return a.name == "Survey" || a.name == "Walk";
          }) == 0);
    const double period = 1.1583333; // the file's Run: 25 keys over 0 .. 1.1583 s
    CHECK(run->endTime() == doctest::Approx(4 * period).epsilon(1e-6));
    const auto rotation = std::find_if(run->samplers.begin(), run->samplers.end(),
                                       [](const AnimationSampler& s) { return s.components == 4; });
    REQUIRE(rotation != run->samplers.end());
    const AnimationSampler& sampler = *rotation;
    for (int component = 0; component < 4; ++component)
        CHECK(sampler.sampleRotation(0.3)[component] ==
              doctest::Approx(sampler.sampleRotation(0.3 + 2 * period)[component]).epsilon(1e-5));
    CHECK(sampler.sampleRotation(3.0) != sampler.sampleRotation(3.1));

    CHECK_FALSE(buildMotionScene("/nonexistent", error));
    CHECK(error.find("/nonexistent/Models/Fox/glTF-Binary/Fox.glb: ") == 0);
}
#endif

TEST_CASE("a shadow lookup's taps and texels follow the PCF mode's kernel") {
    // One nearest comparison reads one texel; the hw tap compares the 2x2 texels around it.
    CHECK(shadowTapCost(PcfMode::Nearest, true).taps == 1);
    CHECK(shadowTapCost(PcfMode::Nearest, true).texelsPerTap == 1);
    CHECK(shadowTapCost(PcfMode::Hardware2x2, true).taps == 1);
    CHECK(shadowTapCost(PcfMode::Hardware2x2, true).texelsPerTap == 4);
    CHECK(shadowTapCost(PcfMode::Grid4, true).taps == 4);
    CHECK(shadowTapCost(PcfMode::Grid4, true).minimumTaps == 4); // nothing to skip
    // The early-out's five first taps (corners and centre) shorten only the larger kernels.
    CHECK(shadowTapCost(PcfMode::Grid16, true).taps == 16);
    CHECK(shadowTapCost(PcfMode::Grid16, true).minimumTaps == 5);
    CHECK(shadowTapCost(PcfMode::Grid16, false).minimumTaps == 16);
    CHECK(shadowTapCost(PcfMode::Grid64, true).taps == 64);
    CHECK(shadowTapCost(PcfMode::Grid64, true).minimumTaps == 5);
    // Poisson's 16 taps are bilinear comparisons.
    CHECK(shadowTapCost(PcfMode::Poisson, true).taps == 16);
    CHECK(shadowTapCost(PcfMode::Poisson, true).texelsPerTap == 4);
    CHECK(shadowTapCost(PcfMode::Poisson, true).minimumTaps == 5);
}
