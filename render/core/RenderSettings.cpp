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
        outside(e, "shadows.mapSize", shadows.mapSize, 128, 8192) ||
        outside(e, "shadows.constantBias", shadows.constantBias, 0.0f, 0.1f) ||
        outside(e, "shadows.slopeBias", shadows.slopeBias, 0.0f, 16.0f) ||
        outside(e, "shadows.slopeBiasUnits", shadows.slopeBiasUnits, 0.0f, 1024.0f) ||
        outside(e, "shadows.normalOffset", shadows.normalOffset, 0.0f, 8.0f) ||
        outside(e, "shadows.poissonRadius", shadows.poissonRadius, 0.5f, 16.0f) ||
        outside(e, "motionBlur.samples", motionBlur.samples, 1, 64) ||
        outside(e, "motionBlur.shutter", motionBlur.shutter, 0.0f, 1.0f) ||
        outside(e, "motionBlur.maxBlurPixels", motionBlur.maxBlurPixels, 0.0f, 512.0f))
        return e;
    for (int size : shadows.mapSizePerLight) {
        if (size != 0 && outside(e, "shadows.mapSizePerLight[i]", size, 128, 8192))
            return e;
    }
    if (ambient.r < 0 || ambient.g < 0 || ambient.b < 0)
        return "ambient must not be negative";
    return {};
}

const char* toString(PcfMode mode) {
    switch (mode) {
    case PcfMode::Hardware2x2:
        return "hw";
    case PcfMode::Grid4:
        return "grid4";
    case PcfMode::Grid16:
        return "grid16";
    case PcfMode::Grid64:
        return "grid64";
    case PcfMode::Poisson:
        return "poisson";
    }
    return "?";
}

const char* toString(VelocitySource source) {
    return source == VelocitySource::Object ? "object" : "camera";
}

const char* toString(ToneMapping mapping) {
    switch (mapping) {
    case ToneMapping::Clamp:
        return "clamp";
    case ToneMapping::Reinhard:
        return "reinhard";
    case ToneMapping::Aces:
        return "aces";
    }
    return "?";
}

} // namespace penumbra
