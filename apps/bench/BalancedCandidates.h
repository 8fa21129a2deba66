#pragma once
// The balanced preset's candidates (issue 14: balanced at least 38 dB on the motion scene within
// its frame-time target): the preset and settings around it (shadow map size, PCF filter, blur
// taps), each row with its PSNR against its own accumulated reference and its cost as counts
// that do not depend on this machine's frame times: the blur's texel reads per pixel
// (BlurTapCost.h), the shadow lookup's taps (ShadowTapCost.h) and the texels the shadow pass
// renders.

#include "BenchConfig.h"

#include "render/benchmark/BlurTapCost.h"

#include <ostream>
#include <string>
#include <vector>

namespace penumbra::bench {

// The preset itself first, then map size x PCF x blur taps combinations, the old knobs with
// cascades or another normal offset, and the diagnostic rows (shadows off, the exact shutter
// velocity) that show what bounds the PSNR.
std::vector<BenchConfig> balancedCandidates(const RenderSettings& base);

struct BalancedCandidateRow {
    std::string label;
    RenderSettings settings;
    double misclassifiedPercent = 0.0;
    double psnrDb = 0.0;
    BlurTapCost blur; // counted on the evaluated frame's velocities
};

// A Markdown table, one row per candidate in the given order. No times: the section's point is
// the figures that do not depend on the machine (results.csv has the measured frame times).
void writeBalancedCandidates(std::ostream& out, const std::vector<BalancedCandidateRow>& rows);

} // namespace penumbra::bench
