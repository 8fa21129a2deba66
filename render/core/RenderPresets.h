#pragma once
// Three points on the measured speed/accuracy front, so users pick a trade by name instead of
// tuning knobs: `fast`, `balanced` and `accurate`. Each sets only shadow map size, PCF filter,
// blur samples, the blur's tap filter and its taps per pixel of blur; size, lights, exposure and
// the rest stay as the caller has them.
// docs/benchmark.md has the front they were chosen from, with the numbers.

#include "render/core/RenderSettings.h"

#include <map>
#include <string>

namespace penumbra {

enum class Preset { Fast, Balanced, Accurate };

const std::map<std::string, Preset>& presetNames(); // fast balanced accurate
const char* toString(Preset preset);

// `base` with the preset's knobs set.
RenderSettings withPreset(RenderSettings base, Preset preset);

} // namespace penumbra
