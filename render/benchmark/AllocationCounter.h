#pragma once
// Counts heap allocations made through global operator new in this program (penumbra-bench
// replaces it), so the benchmark can report allocations per steady-state frame.

#include <cstddef>

namespace penumbra::bench {

size_t heapAllocationCount();

} // namespace penumbra::bench
