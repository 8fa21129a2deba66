#pragma once
// The motion blur's knobs crossed (samples x taps per pixel x bilinear or nearest taps, plus the
// tile size and the blur clamp at the defaults; then a few sample counts under the balanced
// preset's shadows and without shadows) and the front they make: PSNR against the
// accumulated reference over the blur's cost, both the measured frame time and the texel reads
// counted from the frame's velocities (render/benchmark/BlurTapCost.h), which unlike times on a
// shared machine are exact. The section `blur` of penumbra-bench (docs/benchmark.md).

#include "BenchConfig.h"

#include "render/benchmark/BlurTapCost.h"
#include "render/image/Image.h"

#include <iosfwd>
#include <vector>

namespace penumbra::bench {

std::vector<BenchConfig> blurKnobGrid(const RenderSettings& base);

struct BlurFrontRow {
    std::string label;
    MotionBlurSettings blur;
    double frameMs = 0.0, displayMs = 0.0, ratio = 0.0, psnrDb = 0.0;
    BlurTapCost cost;
    bool sameShading = true; // the grid's shading (the defaults'): compared on the front
};

// `velocity`: the evaluated frame's velocity image (the same for every row of the grid: no
// blur knob changes where things move).
BlurFrontRow blurFrontRow(const BenchConfig& config, double frameMs, double displayMs, double ratio,
                          double psnrDb, const RgbaImageF& velocity);

// Every row as a Markdown table, fewest texel reads first, marking the rows on the front of
// PSNR against texel reads and of PSNR against the frame-time ratio (among the rows of the
// grid's shading: the others have references of their own); `defaults` (the counts at
// the default blur settings) heads it with how far the frame's pixels move.
void writeBlurFront(std::ostream& out, const std::vector<BlurFrontRow>& rows,
                    const BlurTapCost& defaults);

} // namespace penumbra::bench
