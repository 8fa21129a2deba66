// The verdicts of tests/gl/PeerTargets.h on figures made by hand (no GL context): inside the
// target passes, outside fails unless listed, a listed gap fails when it gets worse by more than
// the slack and when it reaches the target; and the committed gap list is well formed.

#include "PeerTargets.h"

#include <doctest/doctest.h>

using namespace penumbra;
using namespace penumbra::test;

namespace {

PeerFigures figures(double luminance, double r, double g, double b, double ssim) {
    PeerFigures f;
    f.luminanceRatio = luminance;
    f.channelRatio[0] = r;
    f.channelRatio[1] = g;
    f.channelRatio[2] = b;
    f.ssim = ssim;
    return f;
}

} // namespace

TEST_SUITE("render_core") {

    TEST_CASE("peer targets: inside the target passes, at its edges too") {
        CHECK(peerTargetFailures("M", figures(1.0, 1.0, 1.0, 1.0, 0.99), {}).empty());
        CHECK(peerTargetFailures("M", figures(0.8, 1.25, 0.8, 1.25, 0.87), {}).empty());
    }

    TEST_CASE("peer targets: a figure outside the target fails unless it is a known gap") {
        const auto low = peerTargetFailures("M", figures(0.79, 1.0, 1.0, 1.0, 0.99), {});
        REQUIRE(low.size() == 1);
        CHECK(low[0] ==
              "M: luminance ratio 0.790 is outside the target 0.80-1.25 (fix it, or list it as a "
              "known gap with its figure and owner issue in tests/gl/PeerTargets.cpp)");
        const auto high = peerTargetFailures("M", figures(1.0, 1.0, 1.0, 1.26, 0.99), {});
        REQUIRE(high.size() == 1);
        CHECK(high[0].rfind("M: B ratio 1.260 is outside the target 0.80-1.25", 0) == 0);
        const auto ssim = peerTargetFailures("M", figures(1.0, 1.0, 1.0, 1.0, 0.869), {});
        REQUIRE(ssim.size() == 1);
        CHECK(ssim[0].rfind("M: SSIM 0.869 is outside the target >= 0.87", 0) == 0);
        // Another model's gap does not cover this one.
        const std::vector<PeerKnownGap> other = {{"N", PeerFigure::Luminance, 0.5, "issue 1"}};
        CHECK(peerTargetFailures("M", figures(0.79, 1.0, 1.0, 1.0, 0.99), other).size() == 1);
    }

    TEST_CASE("peer targets: a known gap passes at its figure and within the slack") {
        const std::vector<PeerKnownGap> gaps = {{"M", PeerFigure::Luminance, 0.292, "issue 22"},
                                                {"M", PeerFigure::Ssim, 0.302, "issue 22"},
                                                {"M", PeerFigure::Red, 1.40, "issue 22"}};
        CHECK(peerTargetFailures("M", figures(0.292, 1.40, 1.0, 1.0, 0.302), gaps).empty());
        // Worse by less than the slack (0.01), or better but still outside: still the gap.
        CHECK(peerTargetFailures("M", figures(0.283, 1.409, 1.0, 1.0, 0.293), gaps).empty());
        CHECK(peerTargetFailures("M", figures(0.6, 1.3, 1.0, 1.0, 0.6), gaps).empty());
    }

    TEST_CASE("peer targets: a known gap fails when it gets worse") {
        const std::vector<PeerKnownGap> gaps = {{"M", PeerFigure::Luminance, 0.292, "issue 22"},
                                                {"M", PeerFigure::Red, 1.40, "issue 22"}};
        const auto darker = peerTargetFailures("M", figures(0.280, 1.40, 1.0, 1.0, 0.9), gaps);
        REQUIRE(darker.size() == 1);
        CHECK(darker[0] == "M: known gap got worse: luminance ratio 0.280 against its figure 0.292 "
                           "(slack 0.01, target 0.80-1.25, issue 22)");
        // Above the target, worse is higher.
        const auto redder = peerTargetFailures("M", figures(0.292, 1.42, 1.0, 1.0, 0.9), gaps);
        REQUIRE(redder.size() == 1);
        CHECK(redder[0].rfind("M: known gap got worse: R ratio 1.420 against its figure 1.400",
                              0) == 0);
        // A gap below the target that jumps past the far side is worse by its distance there.
        CHECK(peerTargetFailures("M", figures(1.80, 1.40, 1.0, 1.0, 0.9), gaps).size() == 1);
    }

    TEST_CASE("peer targets: a known gap that reaches the target fails until it is dropped") {
        const std::vector<PeerKnownGap> gaps = {{"M", PeerFigure::Ssim, 0.302, "issue 22"}};
        const auto fixed = peerTargetFailures("M", figures(1.0, 1.0, 1.0, 1.0, 0.95), gaps);
        REQUIRE(fixed.size() == 1);
        CHECK(fixed[0] == "M: SSIM 0.950 meets the target >= 0.87 now (known gap at 0.302, issue "
                          "22): drop it from the known gaps in tests/gl/PeerTargets.cpp");
    }

    TEST_CASE("peer targets: the committed known gaps are gaps, of listed models, with owners") {
        for (const std::string& problem : peerGapListProblems(peerCases(), peerKnownGaps()))
            FAIL_CHECK(problem);
        CHECK(peerKnownGaps().size() == 6);
        const std::vector<PeerKnownGap> bad = {{"Nope", PeerFigure::Green, 0.5, "issue 22"},
                                               {"Avocado", PeerFigure::Ssim, 0.95, "issue 22"},
                                               {"Avocado", PeerFigure::Ssim, 0.95, ""}};
        const auto problems = peerGapListProblems(peerCases(), bad);
        CHECK(problems == std::vector<std::string>{
                              "Nope G ratio: no such peer case",
                              "Avocado SSIM: its figure meets the target, so it is no gap",
                              "Avocado SSIM: its figure meets the target, so it is no gap",
                              "Avocado SSIM: no owner issue", "Avocado SSIM: listed twice"});
    }
}
