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
    ShadowSettings& shadows = base.shadows;
    MotionBlurSettings& blur = base.motionBlur;
    switch (preset) {
    case Preset::Fast:
        shadows.mapSize = 512;
        shadows.pcf = PcfMode::Hardware2x2;
        blur.samples = 4;
        break;
    case Preset::Balanced:
        shadows.mapSize = 1024;
        shadows.pcf = PcfMode::Grid4;
        blur.samples = 8;
        break;
    case Preset::Accurate:
        shadows.mapSize = 4096;
        shadows.pcf = PcfMode::Grid64;
        blur.samples = 32;
        break;
    }
    return base;
}

} // namespace penumbra
