#include "BenchConfig.h"

namespace penumbra::bench {

RenderSettings baselineSettings(const RenderSettings& base) {
    RenderSettings settings = base;
    settings.shadows.enabled = false;
    settings.motionBlur.enabled = false;
    return settings;
}

namespace {

void add(std::vector<BenchConfig>& configs, std::string knob, std::string value,
         const RenderSettings& settings) {
    BenchConfig config{"sweep", std::move(knob), std::move(value), settings};
    config.measurePsnr = !config.knob.starts_with("shadows.") && !config.knob.starts_with("depth.");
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
    for (int samples : {4, 8, 16, 32}) {
        RenderSettings s = base;
        s.motionBlur.samples = samples;
        add(configs, "motionBlur.samples", std::to_string(samples), s);
    }
    for (const auto& [name, source] : velocitySourceNames()) {
        RenderSettings s = base;
        s.motionBlur.source = source;
        add(configs, "motionBlur.source", name, s);
    }
    return configs;
}

std::vector<BenchConfig> presetCandidates(const RenderSettings& base) {
    std::vector<BenchConfig> configs;
    for (int size : {512, 1024, 2048}) {
        for (const char* pcf : {"hw", "grid4", "grid16", "poisson"}) {
            for (int samples : {4, 8, 16}) {
                RenderSettings s = base;
                s.shadows.mapSize = size;
                s.shadows.pcf = pcfModeNames().at(pcf);
                s.motionBlur.samples = samples;
                configs.push_back({"candidate", "map/pcf/blur",
                                   std::to_string(size) + "/" + pcf + "/" + std::to_string(samples),
                                   s});
            }
        }
    }
    return configs;
}

} // namespace penumbra::bench
