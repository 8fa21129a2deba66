#pragma once
// Counts heap allocations made through the global operator new. A program that links the
// `allocation_counter` object library gets counting replacements of every form of operator
// new and delete ([new.delete]); penumbra-bench reports allocations per steady-state frame with
// it and tests/robustness asserts there are none.
//
//     AllocationCounter counter;
//     renderer.render(...);
//     size_t allocations = counter.count(); // made since the counter was created, any thread

#include <cstddef>

namespace penumbra {

// Allocations since the program started.
size_t heapAllocationCount();

class AllocationCounter {
public:
    AllocationCounter() : mStart(heapAllocationCount()) {}
    size_t count() const { return heapAllocationCount() - mStart; }

private:
    size_t mStart;
};

} // namespace penumbra
