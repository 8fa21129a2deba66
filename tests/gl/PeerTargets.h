#pragma once
// What a model's figures against three.js must meet (docs/threejs-comparison.md, "Target"): the
// product's target, the same for every model, and the list of today's misses (known gaps), each
// with its measured figure and the issue that owns it. A known gap fails when it gets worse and
// when it reaches the target, so that the list is updated and a fix shows.

#include "render/core/PeerComparison.h"

#include <string>
#include <vector>

namespace penumbra::test {

// Luminance and each channel: ours / three.js within 0.8-1.25, i.e. each renderer's mean at least
// 80% of the other's ("within 20%" either way).
constexpr double kPeerRatioLow = 0.8;
constexpr double kPeerRatioHigh = 1.25;
// SSIM of the luma on the model's pixels. Why 0.87: what legitimately differs between the two
// renderers (the classic lobe's highlight shape against GGX's on rough dielectrics, shadow-map
// filtering, blended edges) costs at most 0.106 over the 52 models of the full table
// (AlphaBlendModeTest 0.894, VertexColorTest 0.923 here); a structural bug costs much more: a base
// colour texture dropped, mirrored in v or turned 90 degrees measured 0.30-0.69 on the truck,
// BoxTextured, TextureTransformTest, Avocado, DamagedHelmet and VertexColorTest, 0.84 on
// SpecularTest's faint texture. 0.87 lies halfway between 0.837 and 0.894.
constexpr double kPeerSsimFloor = 0.87;
// How far a known gap may move away from the target before it counts as worse: llvmpipe draws
// these frames bit-identically run to run; 0.01 is for other drivers' rounding of edge and
// shadow pixels and the figures' three decimals.
constexpr double kPeerGapSlack = 0.01;

enum class PeerFigure { Luminance, Red, Green, Blue, Ssim };

struct PeerKnownGap {
    std::string model;
    PeerFigure figure;
    double measured;   // the figure when the gap was listed
    std::string owner; // "issue 22 (smooth metals)"
};

struct PeerCase {
    std::string model; // tests/data/threejs/<model>.png
    std::string file;  // under PENUMBRA_SAMPLE_ASSETS/Models
};

// The models PeerComparisonGLTest renders against their committed three.js pictures.
const std::vector<PeerCase>& peerCases();
// Every figure of those models that misses the target today.
const std::vector<PeerKnownGap>& peerKnownGaps();

const char* peerFigureName(PeerFigure figure); // "luminance ratio", "R ratio", ..., "SSIM"
double peerFigureValue(const PeerFigures& figures, PeerFigure figure);
// How far `value` lies outside the target (0 inside it).
double peerDistanceFromTarget(PeerFigure figure, double value);

// One line per failure of `model`'s figures: a figure outside the target that is not a known gap,
// a known gap that got worse by more than kPeerGapSlack, a known gap that meets the target now.
// Empty when the figures pass.
std::vector<std::string> peerTargetFailures(const std::string& model, const PeerFigures& figures,
                                            const std::vector<PeerKnownGap>& gaps);

// Problems of a gap list itself: a gap for a model that is not a case, a measured figure that
// meets the target (then it is no gap), a figure listed twice.
std::vector<std::string> peerGapListProblems(const std::vector<PeerCase>& cases,
                                             const std::vector<PeerKnownGap>& gaps);

} // namespace penumbra::test
