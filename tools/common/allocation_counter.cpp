#include "allocation_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define HRT_CLI_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HRT_CLI_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef HRT_CLI_COUNT_ALLOCATIONS
#define HRT_CLI_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> gAllocations{0};
std::atomic<long> gReleases{0};   // deletes of a block (not of null)
}

#if HRT_CLI_COUNT_ALLOCATIONS
namespace {
void release(void* p) noexcept {
  if (p) gReleases.fetch_add(1, std::memory_order_relaxed);
  std::free(p);
}
}  // namespace

void* operator new(std::size_t n) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
#endif

namespace hrt::cli {

bool countingAllocations() { return HRT_CLI_COUNT_ALLOCATIONS != 0; }
long allocationCount() { return gAllocations.load(std::memory_order_relaxed); }
long releaseCount() { return gReleases.load(std::memory_order_relaxed); }

}  // namespace hrt::cli
