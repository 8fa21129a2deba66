#include "UniqueSerial.h"

#include <atomic>

namespace penumbra {

uint64_t UniqueSerial::next() noexcept {
    // 64 bits at one a nanosecond last five centuries: the counter does not wrap.
    static std::atomic<uint64_t> counter{0};
    return counter.fetch_add(1, std::memory_order_relaxed) + 1;
}

} // namespace penumbra
