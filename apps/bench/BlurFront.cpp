#include "BlurFront.h"

#include "render/benchmark/ParetoFront.h"
#include "render/benchmark/ResultTable.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ostream>

namespace penumbra::bench {

namespace {

// The knob of the rows with other shading than the grid's: not on its front.
constexpr const char* kOtherShading = "shading+samples";

} // namespace

std::vector<BenchConfig> blurKnobGrid(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    auto add = [&](const RenderSettings& s, const char* knob = "samples/taps") {
        const MotionBlurSettings& b = s.motionBlur;
        std::string value = std::to_string(b.samples) + (b.bilinearTaps ? " bilinear" : " nearest");
        value += b.tapsPerPixel > 0.0f ? ", " + formatNumber(b.tapsPerPixel, 2) + " taps/px"
                                       : ", all taps";
        if (b.tileSize != base.motionBlur.tileSize)
            value += ", tiles " + (b.tileSize ? std::to_string(b.tileSize) : std::string("off"));
        if (b.maxBlurPixels != base.motionBlur.maxBlurPixels)
            value += ", clamp " + formatNumber(b.maxBlurPixels, 0) + " px";
        configs.push_back({"blur", knob, value, s});
    };
    for (bool bilinear : {false, true})
        for (int samples : {4, 6, 8, 12, 16, 24, 32})
            for (float tapsPerPixel : {0.25f, 0.5f, 1.0f}) {
                RenderSettings s = base;
                s.motionBlur.samples = samples;
                s.motionBlur.bilinearTaps = bilinear;
                s.motionBlur.tapsPerPixel = tapsPerPixel;
                add(s);
            }
    for (int samples : {8, 16}) { // every pixel its full count
        RenderSettings s = base;
        s.motionBlur.samples = samples;
        s.motionBlur.tapsPerPixel = 0.0f;
        add(s);
    }
    for (int tile : {0, 32}) { // the default is 16
        RenderSettings s = base;
        s.motionBlur.tileSize = tile;
        add(s);
    }
    for (float clamp : {16.0f, 64.0f}) { // the default is 32
        RenderSettings s = base;
        s.motionBlur.maxBlurPixels = clamp;
        s.motionBlur.samples = 32;
        add(s);
    }
    // The same blur under other shading: the reference then has other shadows, and shadow
    // edges that move with their casters (not with the surface they fall on) are an error the
    // gather cannot remove. Hard 1024 maps (the balanced preset's) and no shadows at all.
    for (bool shadows : {true, false})
        for (int samples : {6, 16, 32}) {
            RenderSettings s = withPreset(base, Preset::Balanced);
            s.shadows.enabled = shadows;
            s.motionBlur.samples = samples;
            s.motionBlur.tapsPerPixel = base.motionBlur.tapsPerPixel;
            add(s, kOtherShading);
            configs.back().value +=
                shadows ? ", balanced's shadows (1024 nearest)" : ", shadows off";
        }
    return configs;
}

BlurFrontRow blurFrontRow(const BenchConfig& config, double frameMs, double displayMs, double ratio,
                          double psnrDb, const RgbaImageF& velocity) {
    BlurFrontRow row;
    row.label = config.value;
    row.sameShading = config.knob != kOtherShading;
    row.blur = config.settings.motionBlur;
    row.frameMs = frameMs;
    row.displayMs = displayMs;
    row.ratio = ratio;
    row.psnrDb = psnrDb;
    row.cost = countBlurTaps(velocity, row.blur);
    return row;
}

namespace {

std::vector<bool> onFront(const std::vector<BlurFrontRow>& rows,
                          double (*cost)(const BlurFrontRow&)) {
    std::vector<CostError> points;
    std::vector<size_t> rowOf;
    for (size_t i = 0; i < rows.size(); ++i) {
        if (!rows[i].sameShading)
            continue;
        points.push_back({cost(rows[i]), std::isfinite(rows[i].psnrDb) ? -rows[i].psnrDb : 0.0});
        rowOf.push_back(i);
    }
    std::vector<bool> marks(rows.size(), false);
    for (size_t index : paretoFront(points))
        marks[rowOf[index]] = true;
    return marks;
}

} // namespace

void writeBlurFront(std::ostream& out, const std::vector<BlurFrontRow>& unsorted,
                    const BlurTapCost& defaults) {
    std::vector<BlurFrontRow> rows = unsorted;
    std::stable_sort(rows.begin(), rows.end(), [](const BlurFrontRow& a, const BlurFrontRow& b) {
        return a.cost.texelReadsPerPixel < b.cost.texelReadsPerPixel;
    });
    const std::vector<bool> readsFront =
        onFront(rows, [](const BlurFrontRow& r) { return r.cost.texelReadsPerPixel; });
    const std::vector<bool> timeFront =
        onFront(rows, [](const BlurFrontRow& r) { return r.ratio; });
    ResultTable table({"configuration", "texel reads/px", "taps/px", "frame ms", "display ms",
                       "/ plain Phong", "PSNR dB", "front (reads)", "front (time)"});
    for (size_t i = 0; i < rows.size(); ++i) {
        const BlurFrontRow& r = rows[i];
        table.addRow({r.label, formatNumber(r.cost.texelReadsPerPixel, 2),
                      formatNumber(r.cost.tapsPerPixel, 2), formatNumber(r.frameMs, 1),
                      formatNumber(r.displayMs, 1), formatNumber(r.ratio, 2),
                      formatNumber(r.psnrDb, 2), readsFront[i] ? "yes" : "",
                      timeFront[i] ? "yes" : ""});
    }
    {
        const BlurTapCost& c = defaults;
        out << "Velocities of the evaluated frame: " << formatNumber(c.blurredPercent, 1)
            << "% of pixels blur by half a pixel or more, by " << formatNumber(c.meanBlurPixels, 1)
            << " px on average (after the default clamp), " << formatNumber(c.maxBlurPixels, 1)
            << " px at most.\n\n";
    }
    table.writeMarkdown(out);
}

} // namespace penumbra::bench
