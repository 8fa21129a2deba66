#include "render/core/RenderPresets.h"

namespace penumbra {

const std::map<std::string, Preset>& presetNames() {
    static const std::map<std::string, Preset> names{
        {"fast", Preset::Fast}, {"balanced", Preset::Balanced}, {"accurate", Preset::Accurate}};
    return names;
}

const char* toString(Preset preset) {
    switch (preset) {
    case Preset::Fast:
        return "fast";
    case Preset::Balanced:
        return "balanced";
    case Preset::Accurate:
        return "accurate";
    }
    return "?";
}

namespace {

// What a preset sets.
struct PresetKnobs {
    int mapSize;
    PcfMode pcf;
    int blurSamples;
    bool bilinearTaps;
};

// Measured on the bundled scene at 1280x720 (docs/benchmark.md, "Presets"): against ray-cast
// hard shadows the one-tap lookups are both the cheapest and the least misclassified filters
// (nearest more so, the bilinear hw tap smoother to look at), and nearest-texel blur taps cost
// a quarter of the reads for about 0.3 dB.
PresetKnobs knobsOf(Preset preset) {
    switch (preset) {
    case Preset::Fast:
        return {512, PcfMode::Nearest, 4, false};
    case Preset::Balanced:
        return {1024, PcfMode::Nearest, 8, false};
    case Preset::Accurate:
        return {4096, PcfMode::Hardware2x2, 16, true};
    }
    return knobsOf(Preset::Balanced);
}

} // namespace

RenderSettings withPreset(RenderSettings base, Preset preset) {
    const PresetKnobs knobs = knobsOf(preset);
    base.shadows.mapSize = knobs.mapSize;
    base.shadows.pcf = knobs.pcf;
    base.motionBlur.samples = knobs.blurSamples;
    base.motionBlur.bilinearTaps = knobs.bilinearTaps;
    return base;
}

} // namespace penumbra
