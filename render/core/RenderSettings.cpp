#include "render/core/RenderSettings.h"

#include <sstream>

namespace penumbra {

namespace {

template <typename T>
bool outside(std::string& error, const char* name, T value, T low, T high) {
    if (value >= low && value <= high)
        return false;
    std::ostringstream out;
    out << name << " = " << value << " is outside " << low << ".." << high;
    error = out.str();
    return true;
}

} // namespace

std::string RenderSettings::validate() const {
    std::string e;
    if (outside(e, "width", width, 1, 16384) || outside(e, "height", height, 1, 16384) ||
        outside(e, "exposure", exposure, 0.0f, 1e6f) ||
        outside(e, "shadows.mapSize", shadows.mapSize, 1, 8192) ||
        outside(e, "shadows.constantBias", shadows.constantBias, 0.0f, 0.1f) ||
        outside(e, "shadows.slopeBias", shadows.slopeBias, 0.0f, 16.0f) ||
        outside(e, "shadows.slopeBiasUnits", shadows.slopeBiasUnits, 0.0f, 1024.0f) ||
        outside(e, "shadows.normalOffset", shadows.normalOffset, 0.0f, 8.0f) ||
        outside(e, "shadows.poissonRadius", shadows.poissonRadius, 0.5f, 16.0f) ||
        outside(e, "motionBlur.samples", motionBlur.samples, 1, 64) ||
        outside(e, "motionBlur.shutter", motionBlur.shutter, 0.0f, 1.0f) ||
        outside(e, "motionBlur.maxBlurPixels", motionBlur.maxBlurPixels, 0.0f, 512.0f) ||
        (motionBlur.tapsPerPixel != 0.0f &&
         outside(e, "motionBlur.tapsPerPixel", motionBlur.tapsPerPixel, 0.25f, 16.0f)) ||
        (motionBlur.tileSize != 0 &&
         outside(e, "motionBlur.tileSize", motionBlur.tileSize, 4, 256)) ||
        outside(e, "clusteredLightThreshold", clusteredLightThreshold, 0, 65536))
        return e;
    for (int size : shadows.mapSizePerLight) {
        if (size != 0 && outside(e, "shadows.mapSizePerLight[i]", size, 1, 8192))
            return e;
    }
    if (ambient.r < 0 || ambient.g < 0 || ambient.b < 0)
        return "ambient must not be negative";
    return {};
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

} // namespace penumbra
