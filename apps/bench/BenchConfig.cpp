#include "BenchConfig.h"

namespace penumbra::bench {

RenderSettings baselineSettings(const RenderSettings& base) {
    RenderSettings settings = base;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    return settings;
}

namespace {

std::string formatTaps(float taps) {
    std::string text = std::to_string(taps);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.')
        text.pop_back();
    return text;
}

void add(std::vector<BenchConfig>& configs, std::string knob, std::string value,
         const RenderSettings& settings) {
    BenchConfig config{"sweep", std::move(knob), std::move(value), settings};
    // Depth knobs keep PSNR: their reference is rendered with the default depth (QualityProbe),
    // so z-fighting of a coarse depth buffer shows as error.
    config.measurePsnr = !config.knob.starts_with("shadows.");
    configs.push_back(std::move(config));
}

} // namespace

std::vector<BenchConfig> knobSweep(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    add(configs, "defaults", "-", base);
    for (int size : {256, 512, 1024, 2048, 4096, 8192}) {
        RenderSettings s = base;
        s.shadows.mapSize = size;
        add(configs, "shadows.mapSize", std::to_string(size), s);
    }
    for (const auto& [name, mode] : pcfModeNames()) {
        RenderSettings s = base;
        s.shadows.pcf = mode;
        add(configs, "shadows.pcf", name, s);
    }
    {
        RenderSettings none = base;
        none.shadows.constantBias = 0.0f;
        none.shadows.slopeBias = 0.0f;
        none.shadows.slopeBiasUnits = 0.0f;
        none.shadows.normalOffset = 0.0f;
        add(configs, "shadows.bias", "none", none);
        RenderSettings source = none;
        source.shadows.constantBias = 0.005f; // the thesis' constant offset alone
        add(configs, "shadows.bias", "source-constant", source);
        RenderSettings slope = none;
        slope.shadows.slopeBias = base.shadows.slopeBias;
        slope.shadows.slopeBiasUnits = base.shadows.slopeBiasUnits;
        add(configs, "shadows.bias", "slope-only", slope);
        RenderSettings normal = none;
        normal.shadows.normalOffset = base.shadows.normalOffset;
        add(configs, "shadows.bias", "normal-only", normal);
    }
    {
        RenderSettings s = base;
        s.shadows.adaptivePcf = !base.shadows.adaptivePcf;
        add(configs, "shadows.adaptivePcf", s.shadows.adaptivePcf ? "on" : "off", s);
        RenderSettings g64 = base;
        g64.shadows.pcf = PcfMode::Grid64;
        g64.shadows.adaptivePcf = !base.shadows.adaptivePcf;
        add(configs, "shadows.pcf+adaptivePcf",
            std::string("grid64 adaptive ") + (g64.shadows.adaptivePcf ? "on" : "off"), g64);
    }
    for (int samples : {4, 8, 16, 32}) {
        RenderSettings s = base;
        s.motionBlur.samples = samples;
        add(configs, "motionBlur.samples", std::to_string(samples), s);
    }
    for (float taps : {0.0f, 0.5f, 2.0f}) { // the default is 1 tap per pixel of blur
        RenderSettings s = base;
        s.motionBlur.tapsPerPixel = taps;
        add(configs, "motionBlur.tapsPerPixel", taps == 0.0f ? "off" : formatTaps(taps), s);
    }
    for (int tile : {0, 32}) { // the default is 16
        RenderSettings s = base;
        s.motionBlur.tileSize = tile;
        add(configs, "motionBlur.tileSize", tile == 0 ? "off" : std::to_string(tile), s);
    }
    {
        RenderSettings s = base;
        s.motionBlur.fuseWithDisplay = !base.motionBlur.fuseWithDisplay;
        add(configs, "motionBlur.fuseWithDisplay", s.motionBlur.fuseWithDisplay ? "on" : "off", s);
        s = base;
        s.motionBlur.bilinearTaps = !base.motionBlur.bilinearTaps;
        add(configs, "motionBlur.bilinearTaps", s.motionBlur.bilinearTaps ? "on" : "off", s);
    }
    for (const auto& [name, source] : velocitySourceNames()) {
        RenderSettings s = base;
        s.motionBlur.source = source;
        add(configs, "motionBlur.source", name, s);
    }
    for (const auto& [name, format] : depthFormatNames()) {
        RenderSettings s = base;
        s.depth.format = format;
        add(configs, "depth.format", name + " reversed", s);
    }
    {
        RenderSettings s = base;
        s.depth.reversedZ = false;
        add(configs, "depth.reversedZ", "off (32f)", s);
        s.depth.format = DepthFormat::Fixed24;
        add(configs, "depth.reversedZ", "off (24)", s);
    }
    return configs;
}

std::vector<BenchConfig> presetCandidates(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    for (int size : {512, 1024, 2048}) {
        for (const char* pcf : {"nearest", "hw", "grid4"}) {
            // Blur samples, with bilinear taps or ("n") nearest-texel ones.
            for (const char* blur : {"4", "8", "4n", "8n"}) {
                RenderSettings s = base;
                s.shadows.mapSize = size;
                s.shadows.pcf = pcfModeNames().at(pcf);
                s.motionBlur.samples = blur[0] - '0';
                s.motionBlur.bilinearTaps = blur[1] != 'n';
                configs.push_back({"candidate", "map/pcf/blur",
                                   std::to_string(size) + "/" + pcf + "/" + blur, s});
            }
        }
    }
    return configs;
}

std::vector<BenchConfig> defaultNeighbours(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    configs.push_back({"defaults", "defaults", "-", base});
    for (int samples : {6, 32}) {
        RenderSettings s = base;
        s.motionBlur.samples = samples;
        configs.push_back({"defaults", "motionBlur.samples", std::to_string(samples), s});
    }
    for (float clamp : {16.0f, 64.0f}) {
        RenderSettings s = base;
        s.motionBlur.maxBlurPixels = clamp;
        configs.push_back({"defaults", "motionBlur.maxBlurPixels", std::to_string(int(clamp)), s});
    }
    {
        RenderSettings s = base;
        s.motionBlur.tapsPerPixel = 0.0f; // every moving pixel takes all its samples
        configs.push_back({"defaults", "motionBlur.tapsPerPixel", "off", s});
    }
    // Shadow knobs: judged by their misclassification (no accumulated reference needed).
    {
        RenderSettings s = base;
        s.shadows.adaptivePcf = false;
        BenchConfig config{"defaults", "shadows.adaptivePcf", "off", s};
        config.measurePsnr = false;
        configs.push_back(config);
        s = base;
        s.shadows.constantBias = s.shadows.slopeBias = s.shadows.slopeBiasUnits = 0.0f;
        s.shadows.normalOffset = 0.0f;
        BenchConfig none{"defaults", "shadows.bias", "none", s};
        none.measurePsnr = false;
        configs.push_back(none);
    }
    return configs;
}

std::vector<BenchConfig> namedPresets(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    for (Preset preset : {Preset::Fast, Preset::Balanced, Preset::Accurate})
        configs.push_back({"preset", "preset", toString(preset), withPreset(base, preset)});
    return configs;
}

} // namespace penumbra::bench
