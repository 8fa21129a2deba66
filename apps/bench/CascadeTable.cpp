#include "CascadeTable.h"

#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/FrameMeasurement.h"
#include "render/benchmark/ResultTable.h"
#include "render/core/ShadowCascades.h"
#include "render/reference/ErrorMetrics.h"
#include "render/reference/ShadowReference.h"

#include <glm/gtc/quaternion.hpp>

#include <fstream>
#include <iostream>
#include <sstream>

namespace penumbra::bench {

namespace {

const std::vector<std::string> kColumns = {
    "cascades",  "map",     "lambda", "misclassified_pct", "rmse",   "compared_px", "shadow_draws",
    "shadow_ms", "main_ms", "gpu_ms", "wall_ms",           "map_mib"};

// Driving speed of the timed camera: faster than a texel of the coarsest map per frame, so
// no frame reuses the maps of the one before (docs/rendering.md, "Work skipping").
constexpr double kDrivingSpeed = 20.0; // m/s

// The street camera at time 0, driving along its horizontal forward direction.
CameraSource drivingCamera(const CameraView& street) {
    const glm::dvec3 eye = street.position();
    glm::dvec3 forward = -glm::dvec3(street.world[2]);
    forward.y = 0.0;
    forward = glm::normalize(forward);
    const glm::dquat orientation = glm::quat_cast(glm::dmat3(street.world));
    std::vector<CameraKeyframe> keys(2);
    keys[0].time = 0.0;
    keys[0].position = eye;
    keys[1].time = 1.0;
    keys[1].position = eye + forward * kDrivingSpeed;
    for (CameraKeyframe& key : keys) {
        key.orientation = orientation;
        key.yfov = street.camera.yfov;
    }
    CameraPathOptions pathOptions;
    pathOptions.znear = street.camera.znear;
    pathOptions.zfar = street.camera.zfar;
    std::string error;
    std::optional<CameraPath> path = CameraPath::create(keys, pathOptions, error);
    if (!path)
        throw std::runtime_error("CascadeTable: the driving camera path: " + error);
    return CameraSource::fromPath(std::move(*path));
}

// The sun's depth texture: one map, or the atlas of cascadeTile()'s layout (24-bit depth is
// stored in 4 bytes, as TextureBytes.h counts it).
double mapMebibytes(int cascades, int mapSize) {
    const CascadeTile layout = cascadeTile(0, cascades);
    const double texels = double(layout.columns * layout.rows) * double(mapSize) * mapSize;
    return texels * 4.0 / (1024.0 * 1024.0);
}

} // namespace

int runCascadeTable(const BenchOptions& options, Renderer& renderer) {
    CitySceneOptions city;
    city.buildings = options.cityBuildings;
    city.lights = 0; // the sun alone: the main pass's cost is the shadow lookup's
    city.aspect = double(options.width) / double(options.height);
    CitySceneInfo info;
    Scene scene = buildCityScene(city, &info);
    scene.update(0.0);
    const CameraView street = CameraView::fromNode(scene, scene.cameraNodes().front());
    const CameraSource driving = drivingCamera(street);

    auto settingsFor = [&](int cascades, int mapSize, float lambda) {
        RenderSettings s;
        s.width = options.width;
        s.height = options.height;
        s.motionBlur.enabled = false;
        s.shadows.mapSize = mapSize;
        s.shadows.cascades = cascades;
        s.shadows.cascadeSplitLambda = lambda;
        return s;
    };

    // The reference does not depend on the settings: one trace for every row.
    RenderSettings probe = settingsFor(1, 1024, 0.75f);
    probe.shadowFactorOutput = true;
    renderer.forgetScene();
    renderer.render(scene, street, probe);
    if (renderer.frameLights().empty() || renderer.frameLights()[0].type != LightType::Directional)
        throw std::runtime_error("CascadeTable: the city's sun is not the frame's light 0");
    const ShadowReference reference =
        traceShadowReference(scene, street, options.width, options.height, renderer.frameLights());

    struct Row {
        int cascades, mapSize;
        float lambda;
    };
    std::vector<Row> rows;
    for (int mapSize : {1024, 2048, 4096})
        for (int cascades = 1; cascades <= 4; ++cascades)
            rows.push_back({cascades, mapSize, 0.75f});
    for (float lambda : {0.5f, 0.9f})
        rows.push_back({4, 2048, lambda});

    ResultTable table(kColumns);
    for (const Row& row : rows) {
        RenderSettings accuracy = settingsFor(row.cascades, row.mapSize, row.lambda);
        accuracy.shadowFactorOutput = true;
        scene.update(0.0);
        renderer.render(scene, street, accuracy);
        const ShadowAgreement agreement =
            compareShadows(renderer.readShadowFactors(), reference, 0);

        MeasureOptions m;
        m.warmupFrames = options.warmupFrames;
        m.frames = options.frames;
        m.fps = options.fps;
        m.moving = true;
        const Measurement measurement = measureFrames(
            renderer, scene, driving, settingsFor(row.cascades, row.mapSize, row.lambda), m);
        const FrameStats& last = measurement.lastFrame;
        table.addRow(
            {std::to_string(row.cascades), std::to_string(row.mapSize),
             row.cascades > 1 ? formatNumber(row.lambda, 2) : std::string("-"),
             formatNumber(agreement.misclassifiedPercent, 3), formatNumber(agreement.rmse, 4),
             std::to_string(agreement.comparedPixels), std::to_string(last.shadowDraws),
             formatNumber(measurement.passTime("shadow").median, 2),
             formatNumber(measurement.passTime("main").median, 2),
             formatNumber(measurement.gpuTotal.median, 2), formatNumber(measurement.wall.median, 2),
             formatNumber(mapMebibytes(row.cascades, row.mapSize), 0)});
        std::cout << "  cascades " << row.cascades << " map " << row.mapSize << " lambda "
                  << row.lambda << ": " << formatNumber(agreement.misclassifiedPercent, 3)
                  << " % misclassified, shadow "
                  << formatNumber(measurement.passTime("shadow").median, 1) << " ms, main "
                  << formatNumber(measurement.passTime("main").median, 1) << " ms" << std::endl;
    }

    std::ostringstream markdown;
    markdown << "# penumbra-bench cascade table\n\n"
             << "The city (" << info.buildings << " buildings, the sun only) at " << options.width
             << "x" << options.height
             << ". misclassified_pct and rmse: the sun's shadow factor against the Embree "
                "hard-shadow reference at the still street camera ("
             << reference.shadowRays << " shadow rays). Times: medians of " << options.frames
             << " frames (after " << options.warmupFrames
             << " warm-up) of the camera driving down the street at " << kDrivingSpeed
             << " m/s, so every frame renders its maps.\n\n";
    table.writeMarkdown(markdown, kColumns);
    std::cout << "\n" << markdown.str();
    std::ofstream(options.output / "cascades.md") << markdown.str();
    std::ostringstream csv;
    table.writeCsv(csv);
    std::ofstream(options.output / "cascades.csv") << csv.str();
    std::cout << "wrote " << (options.output / "cascades.md").string() << " and "
              << (options.output / "cascades.csv").string() << "\n";
    return 0;
}

} // namespace penumbra::bench
