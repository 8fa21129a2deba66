#include "render/core/RenderSettings.h"

#include "render/core/SettingsSchema.h"

namespace penumbra {

// The ranges live in the schema, with the CLI flags, suite keys and help of each setting.
std::string RenderSettings::validate() const {
    return validateSettings(*this);
}

const std::map<std::string, PcfMode>& pcfModeNames() {
    static const std::map<std::string, PcfMode> names = {
        {"nearest", PcfMode::Nearest}, {"hw", PcfMode::Hardware2x2}, {"grid4", PcfMode::Grid4},
        {"grid16", PcfMode::Grid16},   {"grid64", PcfMode::Grid64},  {"poisson", PcfMode::Poisson}};
    return names;
}

const std::map<std::string, VelocitySource>& velocitySourceNames() {
    static const std::map<std::string, VelocitySource> names = {
        {"object", VelocitySource::Object},
        {"camera", VelocitySource::Camera},
        {"shutter", VelocitySource::Shutter}};
    return names;
}

const std::map<std::string, ToneMapping>& toneMappingNames() {
    static const std::map<std::string, ToneMapping> names = {{"clamp", ToneMapping::Clamp},
                                                             {"reinhard", ToneMapping::Reinhard},
                                                             {"aces", ToneMapping::Aces}};
    return names;
}

const std::map<std::string, DepthFormat>& depthFormatNames() {
    static const std::map<std::string, DepthFormat> names = {
        {"16", DepthFormat::Fixed16}, {"24", DepthFormat::Fixed24}, {"32f", DepthFormat::Float32}};
    return names;
}

const std::map<std::string, SpotFalloff>& spotFalloffNames() {
    static const std::map<std::string, SpotFalloff> names = {{"smooth", SpotFalloff::Smooth},
                                                             {"linear", SpotFalloff::Linear}};
    return names;
}

namespace {
template <typename Enum>
const char* nameOf(const std::map<std::string, Enum>& names, Enum value) {
    for (const auto& [name, v] : names)
        if (v == value)
            return name.c_str();
    return "?";
}
} // namespace

const char* toString(PcfMode mode) {
    return nameOf(pcfModeNames(), mode);
}
const char* toString(VelocitySource source) {
    return nameOf(velocitySourceNames(), source);
}
const char* toString(ToneMapping mapping) {
    return nameOf(toneMappingNames(), mapping);
}
const char* toString(DepthFormat format) {
    return nameOf(depthFormatNames(), format);
}
const char* toString(SpotFalloff falloff) {
    return nameOf(spotFalloffNames(), falloff);
}

} // namespace penumbra
