#pragma once
// What one shadow-map lookup reads, by PCF mode (shaders/common/shadow.glsl): a cost figure for
// choosing shadow knobs that does not depend on this machine's noisy frame times, beside the
// blur's counted texel reads (BlurTapCost.h).

#include "render/core/RenderSettings.h"

namespace penumbra {

struct ShadowTapCost {
    int taps = 0;         // texture() calls of the full kernel
    int minimumTaps = 0;  // with the adaptive early-out where the first taps agree (else taps)
    int texelsPerTap = 0; // depth texels one tap compares (a bilinear comparison: 4)
};

// The lookup's kernel for `pcf`; `adaptive` is ShadowSettings::adaptivePcf (it shortens only
// grid16, grid64 and Poisson, to their first five taps).
ShadowTapCost shadowTapCost(PcfMode pcf, bool adaptive);

} // namespace penumbra
