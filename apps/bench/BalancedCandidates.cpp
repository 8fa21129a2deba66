#include "BalancedCandidates.h"

#include "render/benchmark/ResultTable.h"
#include "render/benchmark/ShadowTapCost.h"

namespace penumbra::bench {

namespace {

// The knobs a candidate sets on top of the preset.
struct Candidate {
    int mapSize;
    PcfMode pcf;
    int blurSamples;
    float tapsPerPixel = 0.5f;
};

std::string describe(const Candidate& c) {
    std::string pcf;
    for (const auto& [name, mode] : pcfModeNames())
        if (mode == c.pcf)
            pcf = name;
    return std::to_string(c.mapSize) + " " + pcf + ", " + std::to_string(c.blurSamples) +
           " bilinear, " + formatNumber(c.tapsPerPixel, 2) + "/px";
}

} // namespace

std::vector<BenchConfig> balancedCandidates(const RenderSettings& base) {
    const RenderSettings balanced = withPreset(base, Preset::Balanced);
    std::vector<BenchConfig> configs;
    auto add = [&](std::string knob, std::string value, const RenderSettings& s) {
        configs.push_back({"balanced", std::move(knob), std::move(value), s});
    };
    add("preset",
        describe({balanced.shadows.mapSize, balanced.shadows.pcf, balanced.motionBlur.samples,
                  balanced.motionBlur.tapsPerPixel}),
        balanced);
    // The knobs before issue 14's fix (1024 nearest, 6 taps) first; then the shadow filter, the
    // map size and the blur taps around them, and the soft-but-cheap corner (small maps, one
    // bilinear tap).
    const Candidate candidates[] = {
        {1024, PcfMode::Nearest, 6},
        {1024, PcfMode::Hardware2x2, 6},
        {1024, PcfMode::Grid4, 6},
        {1024, PcfMode::Grid16, 6},
        {2048, PcfMode::Nearest, 6},
        {2048, PcfMode::Hardware2x2, 6},
        {1024, PcfMode::Nearest, 8},
        {1024, PcfMode::Nearest, 12},
        {1024, PcfMode::Hardware2x2, 8},
        {1024, PcfMode::Hardware2x2, 12},
        {1024, PcfMode::Hardware2x2, 16},
        {1024, PcfMode::Grid4, 8},
        {1024, PcfMode::Grid4, 12},
        {768, PcfMode::Hardware2x2, 6},
        {768, PcfMode::Hardware2x2, 8},
        {512, PcfMode::Nearest, 6},
        {512, PcfMode::Nearest, 8},
        {512, PcfMode::Hardware2x2, 6},
        {512, PcfMode::Hardware2x2, 6, 1.0f},
        {512, PcfMode::Hardware2x2, 7},
        {512, PcfMode::Hardware2x2, 8},
        {512, PcfMode::Hardware2x2, 8, 0.25f},
        {512, PcfMode::Grid4, 6},
        {512, PcfMode::Grid4, 8},
        {256, PcfMode::Hardware2x2, 6},
        {256, PcfMode::Grid4, 6},
    };
    for (const Candidate& c : candidates) {
        RenderSettings s = balanced;
        s.shadows.mapSize = c.mapSize;
        s.shadows.pcf = c.pcf;
        s.motionBlur.samples = c.blurSamples;
        s.motionBlur.tapsPerPixel = c.tapsPerPixel;
        add("candidate", describe(c), s);
    }
    // The old knobs with one shadow setting changed that the figures above do not cover.
    const Candidate old{1024, PcfMode::Nearest, 6};
    RenderSettings oldKnobs = balanced;
    oldKnobs.shadows.mapSize = old.mapSize;
    oldKnobs.shadows.pcf = old.pcf;
    oldKnobs.motionBlur.samples = old.blurSamples;
    oldKnobs.motionBlur.tapsPerPixel = old.tapsPerPixel;
    {
        RenderSettings s = oldKnobs;
        s.shadows.cascades = 2;
        add("candidate", describe(old) + ", 2 cascades", s);
    }
    for (float offset : {0.5f, 2.0f}) {
        RenderSettings s = oldKnobs;
        s.shadows.normalOffset = offset;
        add("candidate", describe(old) + ", normal offset " + formatNumber(offset, 1), s);
    }
    // Diagnostics, not candidates: the PSNR without any shadow edge, and with the velocity of
    // the shutter's ends instead of the previous frame's (no error from curved motion).
    {
        RenderSettings s = oldKnobs;
        s.shadows.enabled = false;
        add("diagnostic", describe(old) + ", shadows off", s);
        s = oldKnobs;
        s.motionBlur.source = VelocitySource::Shutter;
        add("diagnostic", describe(old) + ", shutter velocity", s);
    }
    return configs;
}

void writeBalancedCandidates(std::ostream& out, const std::vector<BalancedCandidateRow>& rows) {
    ResultTable table({"configuration", "texel reads/px (blur)", "shadow taps/lookup", "texels/tap",
                       "map texels (M)", "misclassified %", "PSNR dB", ">= 38 dB"});
    for (const BalancedCandidateRow& r : rows) {
        const ShadowSettings& sh = r.settings.shadows;
        const ShadowTapCost taps = shadowTapCost(sh.pcf, sh.adaptivePcf);
        std::string tapsText = "-", texels = "-", mapTexels = "-";
        if (sh.enabled) {
            tapsText = taps.minimumTaps == taps.taps
                           ? std::to_string(taps.taps)
                           : std::to_string(taps.minimumTaps) + "-" + std::to_string(taps.taps);
            texels = std::to_string(taps.texelsPerTap);
            mapTexels = formatNumber(double(sh.mapSize) * sh.mapSize * sh.cascades / 1048576.0, 2);
        }
        table.addRow({r.label, formatNumber(r.blur.texelReadsPerPixel, 2), tapsText, texels,
                      mapTexels, formatNumber(r.misclassifiedPercent, 3), formatNumber(r.psnrDb, 2),
                      r.psnrDb >= 38.0 ? "yes" : "no"});
    }
    table.writeMarkdown(out);
}

} // namespace penumbra::bench
