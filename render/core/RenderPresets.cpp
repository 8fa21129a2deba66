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
    // Measured on the bundled scene at 1280x720 (docs/benchmark.md, "Presets"): the one-tap
    // hardware-filtered lookup is both the cheapest and, against ray-cast hard shadows, the
    // least misclassified filter, so the presets differ in map size and blur taps.
    ShadowSettings& shadows = base.shadows;
    MotionBlurSettings& blur = base.motionBlur;
    shadows.pcf = PcfMode::Hardware2x2;
    switch (preset) {
    case Preset::Fast:
        shadows.mapSize = 512;
        blur.samples = 4;
        break;
    case Preset::Balanced:
        shadows.mapSize = 1024;
        blur.samples = 8;
        break;
    case Preset::Accurate:
        shadows.mapSize = 4096;
        blur.samples = 16;
        break;
    }
    return base;
}

} // namespace penumbra
