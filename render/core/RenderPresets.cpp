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

RenderSettings withPreset(RenderSettings base, Preset preset) {
    // Measured on the bundled scene at 1280x720 (docs/benchmark.md, "Presets"): against
    // ray-cast hard shadows the one-tap lookups are both the cheapest and the least
    // misclassified filters (nearest more so, the bilinear hw tap smoother to look at), and
    // nearest-texel blur taps cost a quarter of the reads for about 0.3 dB.
    ShadowSettings& shadows = base.shadows;
    MotionBlurSettings& blur = base.motionBlur;
    switch (preset) {
    case Preset::Fast:
        shadows.mapSize = 512;
        shadows.pcf = PcfMode::Nearest;
        blur.samples = 4;
        blur.bilinearTaps = false;
        break;
    case Preset::Balanced:
        shadows.mapSize = 1024;
        shadows.pcf = PcfMode::Nearest;
        blur.samples = 8;
        blur.bilinearTaps = false;
        break;
    case Preset::Accurate:
        shadows.mapSize = 4096;
        shadows.pcf = PcfMode::Hardware2x2;
        blur.samples = 16;
        blur.bilinearTaps = true;
        break;
    }
    return base;
}

} // namespace penumbra
