// loadProject with one allocation failing: the k-th one, for every k from the first to the last
// a successful load makes, through every allocator hrt can hook — global operator new and
// pugixml's allocation functions. Each failing load must return an Error (or, where the failure
// was absorbed, the same project as a load with no failure), never crash; under ASan, nothing may
// leak. stb_image's STBI_MALLOC (src/io/stb_impl.cpp) and libzip allocate with malloc, which this
// program does not hook: the demo's loads decode no PNG, and archive reading is covered by the
// fuzzers and the .tbg error tests instead.
//   oom_test folder|tbg|hrt DEMO_FOLDER DEMO_TBG DEMO_HRT
#include <pugixml.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string>

#include "hrt/load.hpp"

namespace {

std::atomic<long> gCount{0};
std::atomic<long> gFailAt{0};   // 0: never fail; else the allocation number that fails

bool shouldFail() {
  const long n = gCount.fetch_add(1, std::memory_order_relaxed) + 1;
  return n == gFailAt.load(std::memory_order_relaxed);
}

void* pugiAllocate(size_t size) { return shouldFail() ? nullptr : std::malloc(size); }
void pugiDeallocate(void* p) { std::free(p); }

}  // namespace

void* operator new(std::size_t n) {
  if (shouldFail()) throw std::bad_alloc();
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (shouldFail()) return nullptr;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: oom_test folder|tbg|hrt DEMO_FOLDER DEMO_TBG DEMO_HRT\n");
    return 2;
  }
  const std::string kind = argv[1];
  const std::string path = kind == "folder" ? argv[2] : kind == "tbg" ? argv[3] : argv[4];
  pugi::set_memory_management_functions(pugiAllocate, pugiDeallocate);

  // How many allocations a whole load makes.
  gCount = 0;
  hrt::Result<hrt::LoadedProject> reference = hrt::loadProject(path);
  const long total = gCount.load();
  if (!reference) {
    std::fprintf(stderr, "oom_test: %s does not load: %s\n", path.c_str(), reference.error().toString().c_str());
    return 1;
  }
  const size_t nodes = reference->project->nodes.size(), curves = reference->project->curves.size();
  std::printf("oom_test: loading %s makes %ld allocations; failing each in turn\n", path.c_str(), total);

  long errors = 0, absorbed = 0;
  for (long k = 1; k <= total; ++k) {
    gCount = 0;
    gFailAt = k;
    hrt::Result<hrt::LoadedProject> loaded = hrt::loadProject(path);
    gFailAt = 0;
    if (!loaded) {
      ++errors;
      if (loaded.error().message.empty()) {
        std::fprintf(stderr, "oom_test: allocation %ld: an error without a message\n", k);
        return 1;
      }
      continue;
    }
    // A failure some code handled on its own (pugixml retrying, a cache): the project must be whole.
    if (loaded->project->nodes.size() != nodes || loaded->project->curves.size() != curves) {
      std::fprintf(stderr, "oom_test: allocation %ld failed, yet the load succeeded with another project\n", k);
      return 1;
    }
    ++absorbed;
  }
  std::printf("oom_test: %ld failing loads returned an error, %ld absorbed the failure, none crashed\n", errors, absorbed);
  return 0;
}
