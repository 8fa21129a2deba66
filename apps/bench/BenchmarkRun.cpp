#include "BenchmarkRun.h"

#include "BalancedCandidates.h"
#include "BenchConfig.h"
#include "BlurFront.h"
#include "CascadeTable.h"
#include "CityTables.h"
#include "QualityProbe.h"

#include "render/Renderer.h"
#include "render/benchmark/AllocationCounter.h"
#include "render/benchmark/BenchmarkScenes.h"
#include "render/benchmark/FrameMeasurement.h"
#include "render/benchmark/GnuplotChart.h"
#include "render/benchmark/ParetoFront.h"
#include "render/benchmark/ResultTable.h"
#include "render/image/ImageIo.h"
#include "render/platform/EglContext.h"
#include "render/platform/GlLoader.h"
#include "render/sequence/CameraSource.h"

#include "scenegraph/DataFolders.h"
#include "scenegraph/GltfLoader.h"

#include <GL/glew.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace penumbra::bench {

namespace {

// One scene the benchmark measures, with the camera its frames are seen from.
struct BenchScene {
    std::string name;
    std::string description;
    Scene scene;
    CameraSource camera = CameraSource::framing();
};

const std::vector<std::string> kColumns = {"scene",
                                           "group",
                                           "knob",
                                           "value",
                                           "width",
                                           "height",
                                           "frames",
                                           "shadow_ms",
                                           "main_ms",
                                           "blur_ms",
                                           "display_ms",
                                           "gpu_ms",
                                           "gpu_p10_ms",
                                           "gpu_p90_ms",
                                           "wall_ms",
                                           "wall_p10_ms",
                                           "wall_p90_ms",
                                           "ratio",
                                           "misclassified_pct",
                                           "shadow_rmse",
                                           "psnr_db",
                                           "draws",
                                           "shadow_maps",
                                           "triangles",
                                           "lights",
                                           "allocs_per_frame",
                                           "targets_mb",
                                           "shadow_maps_mb",
                                           "shadow_maps_rendered",
                                           "shadow_maps_reused",
                                           "blur_ran",
                                           "frame_over_main"};

CameraSource firstCamera(const Scene& scene) {
    const auto cameras = scene.cameraNodes();
    return cameras.empty() ? CameraSource::framing() : CameraSource::fromNode(cameras.front());
}

std::optional<BenchScene> loadScene(const std::string& name, const BenchOptions& options,
                                    std::string& error) {
    BenchScene bench;
    bench.name = name;
    std::filesystem::path file;
    if (name == "demo") {
        file = bundledScene(PENUMBRA_DEFAULT_SCENE);
        bench.description = "the bundled scene (assets/demo): 2 lights, orbiting camera";
    } else if (name == "lamp") {
        if (options.samples.empty()) {
            error = "the lamp scene needs --samples or PENUMBRA_SAMPLE_ASSETS";
            return std::nullopt;
        }
        file = options.samples / "Models/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf";
        bench.description = "LightsPunctualLamp (Khronos sample): several punctual lights";
    } else if (name == "city") {
        CitySceneOptions city;
        city.buildings = options.cityBuildings;
        city.lights = options.cityLights;
        city.visibleOnly = options.cityVisibleOnly;
        city.aspect = double(options.width) / double(options.height);
        CitySceneInfo info;
        bench.scene = buildCityScene(city, &info);
        bench.camera = firstCamera(bench.scene);
        bench.description = "city: " + std::to_string(info.buildings) + " box buildings (" +
                            std::to_string(info.visibleBuildings) + " in view), " +
                            std::to_string(info.lights) + " street lights of range 10 m" +
                            (city.visibleOnly ? ", visible buildings only" : "");
        return bench;
    } else if (name == "motion") {
        MotionSceneInfo info;
        auto scene = buildMotionScene(options.samples, error, &info);
        if (!scene)
            return std::nullopt;
        bench.scene = std::move(*scene);
        bench.camera = firstCamera(bench.scene);
        bench.description = "motion: camera panning at 1.5 rad/s, " +
                            std::to_string(info.spinners) + " spinning boxes, a dolly" +
                            (info.skinnedModel.empty() ? "" : ", a running " + info.skinnedModel);
        return bench;
    } else if (name == "motion-heldout") {
        MotionSceneInfo info;
        bench.scene = buildHeldOutMotionScene(&info);
        bench.camera = firstCamera(bench.scene);
        bench.description = "held-out motion: camera turning left at 1.3 rad/s while travelling "
                            "sideways, " +
                            std::to_string(info.spinners) +
                            " spinning boxes, a lift and a crossing slab";
        return bench;
    } else {
        if (options.samples.empty()) {
            error = "the stress scene needs --samples or PENUMBRA_SAMPLE_ASSETS";
            return std::nullopt;
        }
        StressSceneInfo info;
        auto scene = buildStressScene(options.samples, options.stressTriangles, error, &info);
        if (!scene)
            return std::nullopt;
        bench.scene = std::move(*scene);
        bench.camera = firstCamera(bench.scene);
        bench.description = "stress grid: " + std::to_string(info.helmets) + " DamagedHelmet, " +
                            std::to_string(info.ducks) + " Duck, " + std::to_string(info.foxes) +
                            " Fox instances spinning, " + std::to_string(info.triangles) +
                            " triangles";
        return bench;
    }
    LoadReport report;
    auto scene = loadGltf(file, report);
    if (!scene) {
        error = report.error;
        return std::nullopt;
    }
    bench.scene = std::move(*scene);
    bench.camera = firstCamera(bench.scene);
    return bench;
}

double shadowMs(const Measurement& m) {
    return m.passTime("shadow").median;
}

class Run {
public:
    Run(const BenchOptions& options, Renderer& renderer)
        : mOptions(options), mRenderer(renderer), mTable(kColumns) {}

    MeasureOptions measureOptions(bool moving) const {
        MeasureOptions m;
        m.warmupFrames = mOptions.warmupFrames;
        m.frames = mOptions.frames;
        m.fps = mOptions.fps;
        // Timed frames end at the evaluated frame's time, so both see the same motion.
        m.startTime = mOptions.time;
        m.moving = moving;
        m.heapAllocations = penumbra::heapAllocationCount;
        return m;
    }

    RenderSettings base() const {
        RenderSettings s;
        s.width = mOptions.width;
        s.height = mOptions.height;
        return s;
    }

    struct Row {
        BenchConfig config;
        Measurement measurement;
        Quality quality;
        double ratio = 0.0;
    };

    Row measure(BenchScene& bench, const BenchConfig& config, QualityProbe* probe,
                double baselineGpu) {
        Row row{config, {}, {}, 0.0};
        row.measurement = measureFrames(mRenderer, bench.scene, bench.camera, config.settings,
                                        measureOptions(config.moving));
        if (probe && config.measureQuality) {
            RgbaImage8 error;
            row.quality = probe->evaluate(config.settings, config.measurePsnr,
                                          mOptions.errorImages ? &error : nullptr);
            if (!error.pixels.empty())
                writeErrorImage(bench, config, error);
        }
        const double gpu = row.measurement.gpuTotal.median;
        row.ratio = baselineGpu > 0.0 ? gpu / baselineGpu : 1.0;
        record(bench, row);
        return row;
    }

    // The file name keeps letters, digits, '.' and '_'; anything else becomes '-'.
    void writeErrorImage(const BenchScene& bench, const BenchConfig& config,
                         const RgbaImage8& error) const {
        std::string name = bench.name + "-" + config.group + "-" + config.label();
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_')
                c = '-';
        const std::filesystem::path file = mOptions.output / "errors" / (name + ".png");
        if (std::string problem = writeImage8(file, error); !problem.empty())
            throw std::runtime_error(problem);
        std::cout << "  wrote " << file.string() << "\n";
    }

    void record(const BenchScene& bench, const Row& row) {
        const Measurement& m = row.measurement;
        const RenderSettings& s = row.config.settings;
        auto ms = [&](const char* pass) { return formatNumber(m.passTime(pass).median, 2); };
        auto psnr = [&](double db) {
            return std::isinf(db) ? std::string("inf") : formatNumber(db, 2);
        };
        mTable.addRow({bench.name,
                       row.config.group,
                       row.config.knob,
                       row.config.value,
                       std::to_string(s.width),
                       std::to_string(s.height),
                       std::to_string(m.gpuTotal.count),
                       ms("shadow"),
                       ms("main"),
                       ms("motion-blur"),
                       ms("display"),
                       formatNumber(m.gpuTotal.median, 2),
                       formatNumber(m.gpuTotal.p10, 2),
                       formatNumber(m.gpuTotal.p90, 2),
                       formatNumber(m.wall.median, 2),
                       formatNumber(m.wall.p10, 2),
                       formatNumber(m.wall.p90, 2),
                       formatNumber(row.ratio, 3),
                       formatNumber(row.quality.misclassifiedPercent, 3),
                       formatNumber(row.quality.shadowRmse, 4),
                       psnr(row.quality.psnrDb),
                       std::to_string(m.lastFrame.drawCount),
                       std::to_string(m.lastFrame.shadowMaps),
                       std::to_string(bench.scene.triangleCount()),
                       std::to_string(m.lastFrame.lightCount),
                       formatNumber(m.heapAllocationsPerFrame, 1),
                       formatNumber(double(m.lastFrame.targetBytes) / 1048576.0, 1),
                       formatNumber(double(m.lastFrame.shadowMapBytes) / 1048576.0, 1),
                       std::to_string(m.lastFrame.shadowMapsRendered),
                       std::to_string(m.lastFrame.shadowMapsReused),
                       m.lastFrame.blurRan ? "yes" : "no",
                       formatNumber(m.passTime("main").median > 0.0
                                        ? m.gpuTotal.median / m.passTime("main").median
                                        : std::nan(""),
                                    3)});
        std::cout << "  " << bench.name << " " << row.config.group << " " << row.config.label()
                  << ": gpu " << formatNumber(m.gpuTotal.median, 1) << " ms (shadow "
                  << formatNumber(shadowMs(m), 1) << ", main " << ms("main") << ", blur "
                  << ms("motion-blur") << ", display " << ms("display") << ") x"
                  << formatNumber(row.ratio, 2);
        if (!std::isnan(row.quality.misclassifiedPercent))
            std::cout << ", misclassified " << formatNumber(row.quality.misclassifiedPercent, 3)
                      << "%";
        if (!std::isnan(row.quality.psnrDb))
            std::cout << ", PSNR " << psnr(row.quality.psnrDb) << " dB";
        std::cout << std::endl;
    }

    ResultTable& table() { return mTable; }

    // The last `count` rows recorded, as a Markdown table of `columns`.
    void writeLastRows(std::ostream& out, size_t count,
                       const std::vector<std::string>& columns) const {
        ResultTable subset(mTable.columns());
        for (size_t i = mTable.rows().size() - count; i < mTable.rows().size(); ++i)
            subset.addRow(mTable.rows()[i]);
        subset.writeMarkdown(out, columns);
    }

private:
    const BenchOptions& mOptions;
    Renderer& mRenderer;
    ResultTable mTable;
};

} // namespace

namespace {

bool wants(const std::vector<std::string>& list, const std::string& item) {
    return std::find(list.begin(), list.end(), item) != list.end();
}

// Time against error for the rows whose knob starts with one of `prefixes` (plus the defaults),
// the front drawn as a line and labelled.
Chart paretoChart(const std::string& title, const std::string& yLabel,
                  const std::vector<Run::Row>& rows, double (*error)(const Quality&),
                  bool higherIsBetter, const std::vector<std::string>& prefixes) {
    std::vector<CostError> points;
    std::vector<const Run::Row*> measured;
    for (const Run::Row& row : rows) {
        const double e = error(row.quality);
        const bool relevant =
            prefixes.empty() || row.config.knob == "defaults" ||
            std::any_of(prefixes.begin(), prefixes.end(),
                        [&](const std::string& p) { return row.config.knob.starts_with(p); });
        if (!relevant || std::isnan(e) || std::isinf(e))
            continue;
        points.push_back({row.ratio, higherIsBetter ? -e : e});
        measured.push_back(&row);
    }
    Chart chart;
    chart.title = title;
    chart.xLabel = "frame GPU time / plain Phong frame (log)";
    chart.yLabel = yLabel;
    chart.logX = true;
    ChartSeries all{"configurations", {}, false, false};
    for (const Run::Row* row : measured)
        all.points.push_back({row->ratio, error(row->quality), row->config.label()});
    ChartSeries front{"Pareto front", {}, true, true};
    for (size_t index : paretoFront(points))
        front.points.push_back({measured[index]->ratio, error(measured[index]->quality),
                                measured[index]->config.label()});
    chart.series = {all, front};
    return chart;
}

double misclassified(const Quality& q) {
    return q.misclassifiedPercent;
}
double psnr(const Quality& q) {
    return q.psnrDb;
}

void plot(const Chart& chart, const std::filesystem::path& png) {
    const bool empty = std::all_of(chart.series.begin(), chart.series.end(),
                                   [](const ChartSeries& series) { return series.points.empty(); });
    if (empty) {
        // e.g. a still scene's blur chart: every PSNR is infinite (the blur never runs).
        std::cout << "no finite points for " << png.filename().string() << ": not drawn\n";
        return;
    }
    if (std::string problem = plotPng(chart, png); !problem.empty())
        std::cerr << "penumbra-bench: " << problem << "\n";
    else
        std::cout << "wrote " << png.string() << "\n";
}

} // namespace

namespace {

const std::vector<std::string> kSummaryColumns = {
    "knob",       "value",      "shadow_ms", "main_ms", "blur_ms",           "gpu_ms",
    "gpu_p10_ms", "gpu_p90_ms", "wall_ms",   "ratio",   "misclassified_pct", "shadow_rmse",
    "psnr_db"};
const std::vector<std::string> kScalingColumns = {
    "scene",   "value",   "lights",     "triangles", "width",      "height",     "shadow_ms",
    "main_ms", "blur_ms", "display_ms", "gpu_ms",    "gpu_p10_ms", "gpu_p90_ms", "wall_ms"};

// What every section adds to: the result table (through Run) and the Markdown report.
struct Session {
    const BenchOptions& options;
    Renderer& renderer;
    Run run;
    std::ostringstream markdown;

    Session(const BenchOptions& o, Renderer& r) : options(o), renderer(r), run(o, r) {}

    // A Markdown heading and the section's rows (the last rows.size() measured).
    void writeSection(const std::string& heading, const std::vector<Run::Row>& rows,
                      const std::vector<std::string>& columns) {
        markdown << "\n### " << heading << "\n\n";
        run.writeLastRows(markdown, rows.size(), columns);
    }
};

// Prints what is wrong and returns false when the output folder cannot be made or the sample
// folder does not exist.
bool checkFolders(const BenchOptions& options) {
    std::error_code ec;
    std::filesystem::create_directories(options.output, ec);
    if (ec) {
        std::cerr << "penumbra-bench: cannot create " << options.output.string() << ": "
                  << ec.message() << "\n";
        return false;
    }
    if (!options.samples.empty() && !std::filesystem::is_directory(options.samples)) {
        std::cerr << "penumbra-bench: the sample folder " << options.samples.string()
                  << " does not exist\n";
        return false;
    }
    return true;
}

void writeReportHeader(std::ostream& markdown, const BenchOptions& options,
                       const std::string& rendererName, const std::string& glVersion) {
    markdown << "# penumbra-bench results\n\nRenderer: `" << rendererName << "`, OpenGL `"
             << glVersion << "`. " << options.width << "x" << options.height << ", "
             << options.warmupFrames << " warm-up + " << options.frames
             << " timed frames per configuration, evaluated frame t = " << options.time << " s at "
             << options.fps << " fps, motion-blur reference K = " << options.accumulationFrames
             << ". Times are medians (GPU: timestamp queries per "
             << "pass; ratio: frame GPU time over the plain Phong frame of the same scene).\n";
}

// One knob at a time around the defaults, with the shadow and blur Pareto charts.
void sweepKnobs(Session& session, BenchScene& bench, QualityProbe& probe, double baselineGpu) {
    const BenchOptions& options = session.options;
    std::vector<Run::Row> rows;
    for (const BenchConfig& config : knobSweep(session.run.base())) {
        if (options.smoke && config.knob != "defaults" && config.value != "shutter")
            continue;
        rows.push_back(session.run.measure(bench, config, &probe, baselineGpu));
    }
    session.writeSection("Knob sweep (one knob at a time around the defaults)", rows,
                         kSummaryColumns);
    plot(paretoChart("Shadows: " + bench.name, "misclassified pixels (%)", rows, misclassified,
                     false, {"shadows", "depth"}),
         options.output / ("pareto-shadows-" + bench.name + ".png"));
    plot(paretoChart("Motion blur: " + bench.name, "PSNR vs accumulated reference (dB)", rows, psnr,
                     true, {"motionBlur"}),
         options.output / ("pareto-blur-" + bench.name + ".png"));
}

// The blur knobs' grid: each configuration's PSNR against its cost, the front as a table and a
// chart.
void measureBlurKnobs(Session& session, BenchScene& bench, QualityProbe& probe,
                      double baselineGpu) {
    const RenderSettings base = session.run.base();
    std::vector<Run::Row> rows;
    const RgbaImageF velocity = probe.velocity(base);
    std::vector<BlurFrontRow> front;
    for (const BenchConfig& config : blurKnobGrid(base)) {
        rows.push_back(session.run.measure(bench, config, &probe, baselineGpu));
        const Measurement& m = rows.back().measurement;
        front.push_back(blurFrontRow(config, m.gpuTotal.median, m.passTime("display").median,
                                     rows.back().ratio, rows.back().quality.psnrDb, velocity));
    }
    session.markdown << "\n### Motion blur knobs: PSNR against cost\n\n";
    writeBlurFront(session.markdown, front, countBlurTaps(velocity, base.motionBlur));
    plot(paretoChart("Motion blur knobs: " + bench.name, "PSNR vs accumulated reference (dB)", rows,
                     psnr, true, {"samples/taps"}),
         session.options.output / ("pareto-blur-knobs-" + bench.name + ".png"));
}

// The balanced preset and its candidates (BalancedCandidates.h): PSNR against counted costs.
void measureBalancedCandidates(Session& session, BenchScene& bench, QualityProbe& probe,
                               double baselineGpu) {
    std::vector<BalancedCandidateRow> rows;
    for (const BenchConfig& config : balancedCandidates(session.run.base())) {
        const Run::Row row = session.run.measure(bench, config, &probe, baselineGpu);
        const std::string label =
            config.knob == "preset" ? "**the preset**: " + config.value : config.value;
        rows.push_back(
            {label, config.settings, row.quality.misclassifiedPercent, row.quality.psnrDb,
             countBlurTaps(probe.velocity(config.settings), config.settings.motionBlur)});
    }
    session.markdown << "\n### The balanced preset's candidates\n\n";
    writeBalancedCandidates(session.markdown, rows);
}

// The bundled scene only: the candidates the presets were chosen from, with their charts.
void measurePresetCandidates(Session& session, BenchScene& bench, QualityProbe& probe,
                             double baselineGpu) {
    std::vector<Run::Row> rows;
    for (const BenchConfig& config : presetCandidates(session.run.base()))
        rows.push_back(session.run.measure(bench, config, &probe, baselineGpu));
    session.writeSection("Preset candidates (map size / PCF / blur samples)", rows,
                         kSummaryColumns);
    plot(paretoChart("Preset candidates (bundled scene): shadows", "misclassified pixels (%)", rows,
                     misclassified, false, {}),
         session.options.output / "pareto-candidates-shadows.png");
    plot(paretoChart("Preset candidates (bundled scene): blur", "PSNR (dB)", rows, psnr, true, {}),
         session.options.output / "pareto-candidates-blur.png");
}

// The targets for the balanced preset, in the report and on stdout: frame time, shadows
// and blur on the bundled scene; frame time and blur on the motion scene (made for the blur).
void reportBalancedTarget(Session& session, const Run::Row& balanced, bool shadowsCount) {
    const bool met = balanced.ratio <= 1.5 &&
                     (!shadowsCount || balanced.quality.misclassifiedPercent <= 0.5) &&
                     balanced.quality.psnrDb >= 38.0;
    session.markdown << "\nBalanced-preset target (frame <= 1.5x plain Phong, "
                     << (shadowsCount ? "<= 0.5% misclassified, " : "") << ">= 38 dB): **"
                     << (met ? "met" : "not met") << "** (x" << formatNumber(balanced.ratio, 2)
                     << ", " << formatNumber(balanced.quality.misclassifiedPercent, 3) << "%, "
                     << formatNumber(balanced.quality.psnrDb, 1) << " dB).\n";
    std::cout << "balanced target " << (met ? "met" : "not met") << "\n";
}

void measurePresets(Session& session, BenchScene& bench, QualityProbe& probe, double baselineGpu) {
    if (bench.name == "demo")
        measurePresetCandidates(session, bench, probe, baselineGpu);
    // llvmpipe's speed drifts by 10-20% over a long run: the presets are read against a
    // baseline measured again right before them.
    const RenderSettings base = session.run.base();
    std::vector<Run::Row> rows;
    rows.push_back(session.run.measure(
        bench, {"preset", "effects", "off (plain Phong, again)", baselineSettings(base)}, &probe,
        0.0));
    const double presetBaseline = rows.front().measurement.gpuTotal.median;
    for (const BenchConfig& config : namedPresets(base))
        if (wants(session.options.presets, config.value))
            rows.push_back(session.run.measure(bench, config, &probe, presetBaseline));
    session.writeSection("Presets (ratio: to the plain Phong frame measured just before)", rows,
                         kSummaryColumns);
    const auto balanced = std::find_if(rows.begin(), rows.end(), [](const Run::Row& row) {
        return row.config.value == toString(Preset::Balanced);
    });
    if (balanced != rows.end() && (bench.name == "demo" || bench.name == "motion"))
        reportBalancedTarget(session, *balanced, bench.name == "demo");
}

// The defaults chosen on one scene (BenchConfig.h, defaultNeighbours()) against their
// neighbours, all at the defaults' shading but for the shadow rows (one shared reference).
void measureDefaultNeighbours(Session& session, BenchScene& bench, QualityProbe& probe,
                              double baselineGpu) {
    std::vector<Run::Row> rows;
    for (const BenchConfig& config : defaultNeighbours(session.run.base()))
        rows.push_back(session.run.measure(bench, config, &probe, baselineGpu));
    session.writeSection("The defaults and their neighbours", rows, kSummaryColumns);
}

// Still frames with and without skipping unneeded work, with and without a casting light.
// Ratios here are to the bare main pass on a still frame (the first row).
void measureWorkSkipping(Session& session, BenchScene& bench) {
    const RenderSettings base = session.run.base();
    std::vector<Run::Row> rows;
    auto still = [&](std::string knob, std::string value, RenderSettings settings,
                     double reference) {
        BenchConfig config{"skipping", std::move(knob), std::move(value), settings};
        config.moving = false;
        config.measureQuality = false;
        rows.push_back(session.run.measure(bench, config, nullptr, reference));
        return rows.back().measurement.gpuTotal.median;
    };
    RenderSettings noSkipping = base;
    noSkipping.skipUnneededWork = false;
    const double bare = still("main pass alone", "still frame", baselineSettings(base), 0);
    still("all effects, skipping on", "still frame", base, bare);
    still("all effects, skipping off", "still frame", noSkipping, bare);
    std::vector<bool> casts;
    for (Light& light : bench.scene.lights) {
        casts.push_back(light.castsShadows);
        light.castsShadows = false;
    }
    RenderSettings noDefaultLight = base;
    noDefaultLight.defaultLight = false; // a scene without lights stays without
    session.renderer.forgetScene();
    // The no-caster frame runs exactly the bare frame's passes, so its ratio is all
    // drift unless the bare frame is measured again right before it (llvmpipe's speed
    // drifts by 10-20% over a run).
    const double bareAgain =
        still("main pass alone, again", "still frame", baselineSettings(base), 0);
    still("all effects, skipping on", "no casting light, still", noDefaultLight, bareAgain);
    RenderSettings noDefaultLightNoSkipping = noDefaultLight;
    noDefaultLightNoSkipping.skipUnneededWork = false;
    still("all effects, skipping off", "no casting light, still", noDefaultLightNoSkipping,
          bareAgain);
    for (size_t i = 0; i < casts.size(); ++i)
        bench.scene.lights[i].castsShadows = casts[i];
    session.renderer.forgetScene();
    session.writeSection("Work skipping (ratio: to the bare main pass on the same still frame, "
                         "measured again before the no-caster rows)",
                         rows,
                         {"knob", "value", "shadow_ms", "main_ms", "blur_ms", "display_ms",
                          "gpu_ms", "wall_ms", "ratio", "frame_over_main", "shadow_maps_rendered",
                          "blur_ran", "allocs_per_frame"});
}

// Every per-scene section the options ask for, after the scene's plain Phong baseline. Prints
// what failed and returns false when the scene does not load.
bool benchmarkScene(Session& session, const std::string& name) {
    const BenchOptions& options = session.options;
    std::string error;
    auto bench = loadScene(name, options, error);
    if (!bench) {
        std::cerr << "penumbra-bench: scene " << name << ": " << error << "\n";
        return false;
    }
    std::cout << "scene " << name << ": " << bench->description << "\n";
    session.markdown << "\n## Scene `" << name << "`: " << bench->description << "\n";
    session.renderer.forgetScene();
    QualityProbe probe(session.renderer, bench->scene, bench->camera,
                       {options.time, options.fps, options.accumulationFrames});
    const Run::Row baseline = session.run.measure(
        *bench, {"baseline", "effects", "off (plain Phong)", baselineSettings(session.run.base())},
        &probe, 0.0);
    const double baselineGpu = baseline.measurement.gpuTotal.median;
    if (wants(options.sections, "sweep"))
        sweepKnobs(session, *bench, probe, baselineGpu);
    if (wants(options.sections, "blur"))
        measureBlurKnobs(session, *bench, probe, baselineGpu);
    if (wants(options.sections, "presets"))
        measurePresets(session, *bench, probe, baselineGpu);
    if (wants(options.sections, "balanced"))
        measureBalancedCandidates(session, *bench, probe, baselineGpu);
    if (wants(options.sections, "defaults"))
        measureDefaultNeighbours(session, *bench, probe, baselineGpu);
    if (wants(options.sections, "skipping"))
        measureWorkSkipping(session, *bench);
    return true;
}

// GPU time per pass and per frame against `xLabel`, both axes logarithmic.
Chart scalingChart(const std::string& title, const std::string& xLabel,
                   const std::vector<std::pair<double, Measurement>>& points) {
    Chart chart;
    chart.title = title;
    chart.xLabel = xLabel;
    chart.yLabel = "GPU ms per frame (median)";
    chart.logX = chart.logY = true;
    // The blur is gathered inside the display pass (MotionBlurSettings::fuseWithDisplay).
    for (const char* pass : {"shadow", "main", "display"}) {
        ChartSeries series{
            std::string(pass) == "display" ? "display + blur" : pass, {}, true, false};
        for (const auto& [x, m] : points) {
            if (m.passTime(pass).median > 0.0)
                series.points.push_back({x, m.passTime(pass).median, ""});
        }
        chart.series.push_back(series);
    }
    ChartSeries total{"frame", {}, true, false};
    for (const auto& [x, m] : points)
        total.points.push_back({x, m.gpuTotal.median, ""});
    chart.series.push_back(total);
    return chart;
}

// The rows and chart of one scaling table.
void writeScaling(Session& session, const std::string& heading, const std::vector<Run::Row>& rows,
                  const Chart& chart, const std::string& png) {
    session.markdown << "\n### " << heading << "\n\n";
    session.run.writeLastRows(session.markdown, rows.size(), kScalingColumns);
    plot(chart, session.options.output / png);
}

bool measureLightScaling(Session& session) {
    std::vector<std::pair<double, Measurement>> points;
    std::vector<Run::Row> rows;
    for (size_t lights : {1, 2, 4, 8, 16, 32, 64}) {
        std::string error;
        auto bench = loadScene("demo", session.options, error);
        if (!bench) {
            std::cerr << "penumbra-bench: " << error << "\n";
            return false;
        }
        addLightRing(bench->scene, lights);
        session.renderer.forgetScene();
        BenchConfig config{"scaling-lights", "ring lights", std::to_string(lights),
                           session.run.base()};
        config.measureQuality = false;
        rows.push_back(session.run.measure(*bench, config, nullptr, 0.0));
        points.emplace_back(double(rows.back().measurement.lastFrame.lightCount),
                            rows.back().measurement);
    }
    writeScaling(session,
                 "Lights (the bundled scene's 2 shadowed lights plus a ring of unshadowed point "
                 "lights)",
                 rows, scalingChart("Cost against lights (bundled scene)", "lights", points),
                 "scaling-lights.png");
    return true;
}

bool measureTriangleScaling(Session& session) {
    std::vector<std::pair<double, Measurement>> points;
    std::vector<Run::Row> rows;
    for (size_t budget : {10'000, 30'000, 100'000, 300'000, 1'000'000}) {
        BenchOptions sized = session.options;
        sized.stressTriangles = budget;
        std::string error;
        auto bench = loadScene("stress", sized, error);
        if (!bench) {
            std::cerr << "penumbra-bench: " << error << "\n";
            return false;
        }
        session.renderer.forgetScene();
        BenchConfig config{"scaling-triangles", "triangle budget", std::to_string(budget),
                           session.run.base()};
        config.measureQuality = false;
        rows.push_back(session.run.measure(*bench, config, nullptr, 0.0));
        points.emplace_back(double(bench->scene.triangleCount()), rows.back().measurement);
    }
    writeScaling(session, "Triangles (the stress grid at several budgets)", rows,
                 scalingChart("Cost against triangles (stress grid)", "triangles", points),
                 "scaling-triangles.png");
    return true;
}

bool measureResolutionScaling(Session& session) {
    std::vector<std::pair<double, Measurement>> points;
    std::vector<Run::Row> rows;
    std::string error;
    auto bench = loadScene("demo", session.options, error);
    if (!bench) {
        std::cerr << "penumbra-bench: " << error << "\n";
        return false;
    }
    session.renderer.forgetScene();
    for (const auto& [w, h] :
         std::vector<std::pair<int, int>>{{640, 360}, {1280, 720}, {1920, 1080}, {3840, 2160}}) {
        BenchConfig config{"scaling-resolution", "resolution",
                           std::to_string(w) + "x" + std::to_string(h), session.run.base()};
        config.settings.width = w;
        config.settings.height = h;
        config.measureQuality = false;
        rows.push_back(session.run.measure(*bench, config, nullptr, 0.0));
        points.emplace_back(double(w) * double(h), rows.back().measurement);
    }
    writeScaling(session, "Resolution (the bundled scene)", rows,
                 scalingChart("Cost against resolution (bundled scene)", "pixels", points),
                 "scaling-resolution.png");
    return true;
}

// Defaults on moving frames against lights, triangles (with the samples only) and resolution.
bool measureScaling(Session& session) {
    session.markdown << "\n## Scaling (defaults, moving frames)\n";
    if (!measureLightScaling(session))
        return false;
    if (!session.options.samples.empty() && !measureTriangleScaling(session))
        return false;
    return measureResolutionScaling(session);
}

void writeResults(Session& session) {
    const std::filesystem::path csv = session.options.output / "results.csv";
    std::ofstream(csv) << [&] {
        std::ostringstream out;
        session.run.table().writeCsv(out);
        return out.str();
    }();
    const std::filesystem::path md = session.options.output / "results.md";
    std::ofstream(md) << session.markdown.str();
    std::cout << "wrote " << csv.string() << " and " << md.string() << "\n";
}

} // namespace

int runBenchmark(const BenchOptions& options) {
    std::string error;
    auto context = EglContext::tryCreate({.deviceIndex = options.device}, error);
    if (!context || !(error = loadGlFunctions()).empty()) {
        std::cerr << "penumbra-bench: " << error << "\n";
        return 1;
    }
    if (!checkFolders(options))
        return 1;
    const std::string rendererName = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const std::string glVersion = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    std::cout << "renderer: " << rendererName << " (" << glVersion << ")\n";

    Renderer renderer;
    if (options.cityTables)
        return runCityTables(options, renderer);
    if (options.cascadeTable)
        return runCascadeTable(options, renderer);
    Session session(options, renderer);
    writeReportHeader(session.markdown, options, rendererName, glVersion);
    for (const std::string& name : options.scenes)
        if (!benchmarkScene(session, name))
            return 1;
    if (wants(options.sections, "scaling") && !measureScaling(session))
        return 1;
    writeResults(session);
    return 0;
}

} // namespace penumbra::bench
