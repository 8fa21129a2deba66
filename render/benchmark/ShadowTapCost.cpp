#include "render/benchmark/ShadowTapCost.h"

namespace penumbra {

ShadowTapCost shadowTapCost(PcfMode pcf, bool adaptive) {
    // The early-out reads the footprint's four corners and its centre first.
    constexpr int kFirstTaps = 5;
    auto kernel = [&](int taps, int texels, bool shortened) {
        return ShadowTapCost{taps, adaptive && shortened ? kFirstTaps : taps, texels};
    };
    switch (pcf) {
    case PcfMode::Nearest:
        return kernel(1, 1, false);
    case PcfMode::Hardware2x2:
        return kernel(1, 4, false);
    case PcfMode::Grid4:
        return kernel(4, 1, false);
    case PcfMode::Grid16:
        return kernel(16, 1, true);
    case PcfMode::Grid64:
        return kernel(64, 1, true);
    case PcfMode::Poisson:
        return kernel(16, 4, true);
    }
    return {};
}

} // namespace penumbra
