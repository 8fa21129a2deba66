#pragma once
// Seconds on the steady clock, from an arbitrary origin: the viewer's one time source for
// intervals (frame times, how long a load has run, how long an error stays on screen).

#include <chrono>

namespace penumbra {

inline double nowSeconds() {
    using Clock = std::chrono::steady_clock;
    return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

} // namespace penumbra
