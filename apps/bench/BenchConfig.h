#pragma once
// One measured configuration: which knob it turns, to what, and the full settings that result.

#include "render/core/RenderPresets.h"
#include "render/core/RenderSettings.h"

#include <string>
#include <vector>

namespace penumbra::bench {

struct BenchConfig {
    std::string group; // "baseline", "sweep", "preset", "skipping", "scaling-lights", ...
    std::string knob;  // e.g. "shadows.mapSize"
    std::string value; // e.g. "2048"
    RenderSettings settings;
    bool moving = true; // animation plays during the timed frames
    bool measureQuality = true;
    // The blur's PSNR needs an accumulated reference per shading state (K sub-frames): the
    // shadow knobs are judged by their shadow figures and skip it.
    bool measurePsnr = true;

    std::string label() const { return knob + "=" + value; }
};

// Plain Phong: no shadow pass, no blur (the figure every ratio is read against).
RenderSettings baselineSettings(const RenderSettings& base);

// One knob at a time around `base`: shadow map size, PCF taps, bias modes, blur samples,
// velocity source, depth format, and the optimisations' switches.
std::vector<BenchConfig> knobSweep(const RenderSettings& base);

// Combinations the presets are chosen from (map size x PCF x blur samples).
std::vector<BenchConfig> presetCandidates(const RenderSettings& base);

// Defaults chosen on one scene and their neighbours (`--sections defaults`, to check them on
// another): blur samples 6 and 32 around 12, clamps of 16 and 64 pixels around 32 (chosen on
// the motion scene), taps per pixel off against 1, the PCF early-out off and no bias at all
// (chosen on the bundled scene; these two judged by misclassification only).
std::vector<BenchConfig> defaultNeighbours(const RenderSettings& base);

// fast, balanced and accurate as render/core/RenderPresets.cpp defines them.
std::vector<BenchConfig> namedPresets(const RenderSettings& base);

} // namespace penumbra::bench
