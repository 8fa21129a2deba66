#include "CityTables.h"

#include "render/benchmark/AllocationCounter.h"
#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/FrameMeasurement.h"
#include "render/benchmark/ResultTable.h"

#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

namespace penumbra::bench {

namespace {

const std::vector<std::string> kCityColumns = {
    "table",          "city",           "buildings",       "visible_buildings", "visible_pct",
    "lights",         "culling",        "clustered",       "main_draws",        "shadow_ms",
    "main_ms",        "gpu_ms",         "wall_ms",         "main_ratio",        "wall_ratio",
    "main_ratio_p10", "main_ratio_p90", "allocs_per_frame"};

// The shadowed street lamps table (its own CSV: city-shadows.csv).
const std::vector<std::string> kShadowColumns = {
    "shadowed_lamps", "shadow_maps", "depth_renders", "shadow_draws", "shadow_mib",
    "shadow_ms",      "wall_ms",     "shadow_ratio",  "wall_ratio",   "allocs_per_frame"};

struct CityRow {
    size_t city = 0; // buildings of the full city (the visible-only scene holds fewer)
    CitySceneInfo info;
    Measurement measurement;
    bool culling = true, clustered = false;
    // Timed interleaved with its reference row's scene (CityRun::measureAgainst): the ratios
    // are medians of per-pair ratios.
    bool paired = false;
    Spread mainRatio, wallRatio;
};

class CityRun {
public:
    CityRun(const BenchOptions& options, Renderer& renderer)
        : mOptions(options), mRenderer(renderer), mBaseRenderer(renderer.shaders().folder()),
          mTable(kCityColumns) {}

    // Motion blur off (the city stands still; the blur would be skipped anyway), the shadow map
    // kept from the first frame (nothing moves: docs/rendering.md, "Work skipping").
    RenderSettings settings(bool culling, bool clustered) const {
        RenderSettings s;
        s.width = mOptions.width;
        s.height = mOptions.height;
        s.motionBlur.enabled = false;
        s.frustumCulling = culling;
        // Clustered rows cluster from the first ranged light, so every light count measures the
        // clustered loop; the others loop over every light.
        s.clusteredLightThreshold = clustered ? 1 : 0;
        return s;
    }

    // `redrawShadows`: every frame renders its shadow maps again (as if the casters moved).
    CityRow measure(const CitySceneOptions& city, bool culling, bool clustered,
                    bool redrawShadows = false) {
        CityRow row = startRow(city, culling);
        Scene scene = buildCityScene(sized(city), &row.info);
        mRenderer.forgetScene();
        const CameraSource camera = CameraSource::fromNode(scene.cameraNodes().front());
        row.measurement = measureFrames(mRenderer, scene, camera, settings(culling, clustered),
                                        measureOptions(redrawShadows));
        row.clustered = row.measurement.lastFrame.clusteredLights;
        mRenderer.forgetScene();
        return row;
    }

    // `city` timed frame by frame interleaved with `base` (clustered the same, culling on), so
    // the ratio to it holds while the shared machine's speed drifts between rows.
    CityRow measureAgainst(const CitySceneOptions& base, const CitySceneOptions& city, bool culling,
                           bool clustered) {
        CityRow row = startRow(city, culling);
        Scene& baseScene = referenceScene(base);
        Scene scene = buildCityScene(sized(city), &row.info);
        mRenderer.forgetScene();
        const CameraSource baseCamera = CameraSource::fromNode(baseScene.cameraNodes().front());
        const CameraSource camera = CameraSource::fromNode(scene.cameraNodes().front());
        const RenderSettings baseSettings = settings(true, clustered);
        const RenderSettings rowSettings = settings(culling, clustered);
        const PairedMeasurement pair =
            measurePairedFrames({mBaseRenderer, baseScene, baseCamera, baseSettings},
                                {mRenderer, scene, camera, rowSettings}, measureOptions(false));
        row.measurement = pair.second;
        row.clustered = row.measurement.lastFrame.clusteredLights;
        row.paired = true;
        row.mainRatio = pair.mainRatio;
        row.wallRatio = pair.wallRatio;
        mRenderer.forgetScene();
        return row;
    }

    // `reference`: the row the ratios are read against (null: none).
    void record(const std::string& table, const CityRow& row, const CityRow* reference) {
        const Measurement& m = row.measurement;
        const double main = m.passTime("main").median;
        const double mainRatio = row.paired ? row.mainRatio.median
                                 : reference && reference->measurement.passTime("main").median > 0
                                     ? main / reference->measurement.passTime("main").median
                                     : 0.0;
        const double wallRatio = row.paired ? row.wallRatio.median
                                 : reference && reference->measurement.wall.median > 0
                                     ? m.wall.median / reference->measurement.wall.median
                                     : 0.0;
        auto ratioText = [&](double value) {
            return reference || row.paired ? formatNumber(value, 2) : std::string();
        };
        const size_t full = row.info.visibleBuildings;
        mTable.addRow(
            {table, std::to_string(row.city), std::to_string(row.info.buildings),
             std::to_string(full),
             formatNumber(100.0 * double(full) / double(std::max<size_t>(row.info.buildings, 1)),
                          1),
             std::to_string(row.info.lights), row.culling ? "on" : "off",
             row.clustered ? "yes" : "no", std::to_string(m.lastFrame.mainDraws),
             formatNumber(m.passTime("shadow").median, 2), formatNumber(main, 2),
             formatNumber(m.gpuTotal.median, 2), formatNumber(m.wall.median, 2),
             ratioText(mainRatio), ratioText(wallRatio),
             row.paired ? formatNumber(row.mainRatio.p10, 2) : std::string(),
             row.paired ? formatNumber(row.mainRatio.p90, 2) : std::string(),
             formatNumber(m.heapAllocationsPerFrame, 1)});
        std::cout << "  city " << table << ": " << row.info.buildings << " buildings, "
                  << row.info.lights << " lights, culling " << (row.culling ? "on" : "off")
                  << (row.clustered ? ", clustered" : "") << ": main " << formatNumber(main, 1)
                  << " ms, wall " << formatNumber(m.wall.median, 1) << " ms, "
                  << m.lastFrame.mainDraws << " draws" << std::endl;
    }

    void writeLast(std::ostream& out, size_t count, const std::vector<std::string>& columns) {
        ResultTable subset(mTable.columns());
        for (size_t i = mTable.rows().size() - count; i < mTable.rows().size(); ++i)
            subset.addRow(mTable.rows()[i]);
        subset.writeMarkdown(out, columns);
    }

    const ResultTable& table() const { return mTable; }

private:
    CityRow startRow(const CitySceneOptions& city, bool culling) const {
        CityRow row;
        row.city = city.buildings;
        row.culling = culling;
        return row;
    }
    // The reference rows' scene, built and uploaded (to mBaseRenderer) once while consecutive
    // rows read against the same city.
    Scene& referenceScene(const CitySceneOptions& city) {
        const CitySceneOptions& b = mBaseOptions;
        if (!mBaseScene || b.buildings != city.buildings || b.lights != city.lights ||
            b.shadowedLights != city.shadowedLights || b.visibleOnly != city.visibleOnly) {
            mBaseRenderer.forgetScene(); // before the Scene it holds goes
            mBaseScene = buildCityScene(sized(city));
            mBaseOptions = city;
        }
        return *mBaseScene;
    }
    CitySceneOptions sized(const CitySceneOptions& city) const {
        CitySceneOptions options = city;
        options.aspect = double(mOptions.width) / double(mOptions.height);
        return options;
    }
    MeasureOptions measureOptions(bool redrawShadows) const {
        MeasureOptions m;
        m.warmupFrames = mOptions.warmupFrames;
        m.frames = mOptions.frames;
        m.fps = mOptions.fps;
        m.moving = false;
        m.redrawShadows = redrawShadows;
        m.heapAllocations = penumbra::heapAllocationCount;
        return m;
    }

    const BenchOptions& mOptions;
    Renderer& mRenderer;
    // Declared before the renderer that holds its upload, so the renderer goes first.
    std::optional<Scene> mBaseScene;
    CitySceneOptions mBaseOptions;
    Renderer mBaseRenderer; // the reference row's scene in measureAgainst()
    ResultTable mTable;
};

} // namespace

int runCityTables(const BenchOptions& options, Renderer& renderer) {
    CityRun run(options, renderer);
    std::ostringstream markdown;
    markdown << "# penumbra-bench city tables\n\n"
             << options.width << "x" << options.height << ", " << options.warmupFrames
             << " warm-up + " << options.frames
             << " timed still frames per row, medians; motion blur off, the sun's shadow map "
                "rendered on the first frame and reused (nothing moves).\n";

    // Lights: the ratios are to the same city without street lights.
    if (!options.cityShadowsOnly) {
        markdown << "\n## Street lights (" << options.cityBuildings
                 << " buildings; main_ratio and wall_ratio: to the city without lights, each row "
                    "timed frame by frame interleaved with it, medians of the per-pair ratios "
                    "(p10..p90 beside))\n\n";
        size_t rows = 0;
        CitySceneOptions city;
        city.buildings = options.cityBuildings;
        city.lights = 0;
        const CitySceneOptions none = city;
        const CityRow noneRow = run.measure(none, true, true);
        run.record("lights", noneRow, &noneRow);
        ++rows;
        for (size_t lights : {1, 4, 16, 64, 256, 1024}) {
            city.lights = lights;
            run.record("lights", run.measureAgainst(none, city, true, true), nullptr);
            ++rows;
            if (lights <= options.cityFullLoopMax) {
                run.record("lights", run.measureAgainst(none, city, true, false), nullptr);
                ++rows;
            }
        }
        run.writeLast(markdown, rows,
                      {"lights", "clustered", "main_ms", "gpu_ms", "wall_ms", "main_ratio",
                       "main_ratio_p10", "main_ratio_p90", "wall_ratio", "allocs_per_frame"});
    }

    // Buildings: culling on and off, and the scene of only the visible buildings; ratios to
    // that visible-only scene.
    if (!options.cityShadowsOnly) {
        markdown << "\n## Buildings and the visible fraction (" << options.cityLights
                 << " street lights; main_ratio and wall_ratio: to the scene holding only the "
                    "visible buildings, each row timed frame by frame interleaved with it)\n\n";
        size_t rows = 0;
        for (size_t buildings : {1'000, 3'000, 10'000, 30'000, 100'000}) {
            if (buildings > options.cityMaxBuildings)
                continue;
            CitySceneOptions city;
            city.buildings = buildings;
            city.lights = options.cityLights;
            city.visibleOnly = true;
            const CityRow visible = run.measure(city, true, true);
            run.record("visible-only", visible, &visible);
            CitySceneOptions visibleCity = city;
            city.visibleOnly = false;
            run.record("buildings", run.measureAgainst(visibleCity, city, true, true), nullptr);
            run.record("buildings", run.measureAgainst(visibleCity, city, false, true), nullptr);
            rows += 3;
        }
        run.writeLast(markdown, rows,
                      {"table", "city", "buildings", "visible_buildings", "visible_pct", "culling",
                       "main_draws", "shadow_ms", "main_ms", "wall_ms", "main_ratio", "wall_ratio",
                       "allocs_per_frame"});
    }

    // Shadowed street lamps: past four they share one cube-map array. Every frame renders every
    // map again, so shadow_ms is the pass's cost when things move; ratios to the row without.
    ResultTable shadows(kShadowColumns);
    {
        markdown << "\n## Shadowed street lamps (" << options.cityBuildings << " buildings, "
                 << options.cityLights
                 << " street lights, every shadow map rendered every frame; shadow_ratio and "
                    "wall_ratio: to the row with only the sun's map)\n\n";
        CitySceneOptions city;
        city.buildings = options.cityBuildings;
        city.lights = options.cityLights;
        CityRow none;
        for (size_t shadowed : {0, 1, 4, 8, 16}) {
            city.shadowedLights = shadowed;
            const CityRow row = run.measure(city, true, true, true);
            if (shadowed == 0)
                none = row;
            const Measurement& m = row.measurement;
            const double shadowMs = m.passTime("shadow").median;
            const double baseShadow = none.measurement.passTime("shadow").median;
            const double baseWall = none.measurement.wall.median;
            shadows.addRow({std::to_string(shadowed), std::to_string(m.lastFrame.shadowMaps),
                            std::to_string(m.lastFrame.passes.shadow),
                            std::to_string(m.lastFrame.shadowDraws),
                            formatNumber(double(m.lastFrame.shadowMapBytes) / (1024.0 * 1024.0), 1),
                            formatNumber(shadowMs, 2), formatNumber(m.wall.median, 2),
                            baseShadow > 0.0 ? formatNumber(shadowMs / baseShadow, 2) : "",
                            baseWall > 0.0 ? formatNumber(m.wall.median / baseWall, 2) : "",
                            formatNumber(m.heapAllocationsPerFrame, 1)});
            std::cout << "  city shadows: " << shadowed << " shadowed lamps: shadow "
                      << formatNumber(shadowMs, 1) << " ms, wall " << formatNumber(m.wall.median, 1)
                      << " ms, " << m.lastFrame.passes.shadow << " depth renders" << std::endl;
        }
        shadows.writeMarkdown(markdown, kShadowColumns);
    }

    std::cout << "\n" << markdown.str();
    std::ofstream(options.output / "city.md") << markdown.str();
    std::ostringstream csv;
    run.table().writeCsv(csv);
    std::ofstream(options.output / "city.csv") << csv.str();
    std::ostringstream shadowCsv;
    shadows.writeCsv(shadowCsv);
    std::ofstream(options.output / "city-shadows.csv") << shadowCsv.str();
    std::cout << "wrote " << (options.output / "city.md").string() << ", "
              << (options.output / "city.csv").string() << " and "
              << (options.output / "city-shadows.csv").string() << "\n";
    return 0;
}

} // namespace penumbra::bench
