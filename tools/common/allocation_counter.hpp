// Heap allocations made through operator new by this process, for `hrt bench` and the allocation
// tests: linking allocation_counter.cpp replaces the global operator new. Counting is off under
// AddressSanitizer, which has its own allocator.
#pragma once

namespace hrt::cli {

bool countingAllocations();
long allocationCount();
long releaseCount();   // blocks given back: allocationCount() − releaseCount() are alive

}  // namespace hrt::cli
