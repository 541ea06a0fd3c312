// loadProject, and the decoding of every sheet's pixels, with one allocation failing: the k-th
// one, for every k from the first to the last a successful run makes, through every allocator hrt
// can hook — global operator new (which stb_image and stb_image_write allocate through,
// src/io/stb_impl.cpp) and pugixml's allocation functions. Each failing run must return an Error
// (or, where the failure was absorbed, the same result as a run with no failure), never crash;
// under ASan, nothing may leak. libzip allocates with malloc and offers no hook: archive reading
// is covered by the fuzzers and the .tbg error tests instead.
//   oom_test folder|tbg|hrt|capi|pixels|loose DEMO_FOLDER DEMO_TBG DEMO_HRT DEMO_LOOSE_TBG
//     folder, tbg, hrt: loadProject of that form of the demo
//     capi: hrt_import_open of the demo folder (HRT_ERROR_OUT_OF_MEMORY for every failure)
//     pixels, loose: loadSheetPixels of every sheet of the demo folder / of the loose-sprite demo
//                    (PNG decoding; packed sheets assembled from loose PNGs)
#include <pugixml.hpp>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <new>
#include <string>

#include "hrt/convert.hpp"
#include "hrt/hrt_import.h"
#include "hrt/load.hpp"
#include "hrt/textures.hpp"

namespace {

std::atomic<long> gCount{0};
std::atomic<long> gFailAt{0};   // 0: never fail; else the allocation number that fails
std::atomic<bool> gPaused{false};   // the test's own bookkeeping: neither counted nor failed

bool shouldFail() {
  if (gPaused.load(std::memory_order_relaxed)) return false;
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

// Runs `f` with allocations neither counted nor failed: what the test itself records.
template <class F>
void unhooked(F&& f) {
  gPaused = true;
  f();
  gPaused = false;
}

// The first failing run whose error was not ErrorCode::OutOfMemory (empty: none was).
std::string gWrongCode;

// Runs `attempt` once to count its allocations, then once with each of them failing in turn.
// `attempt` returns its error message (empty when it succeeded) and fills `result` with what it
// computed, which an absorbed failure must reproduce.
int failEach(const std::string& what, const std::function<std::string(std::string& result)>& attempt) {
  std::string expected;
  gCount = 0;
  const std::string error = attempt(expected);
  const long total = gCount.load();
  if (!error.empty()) {
    std::fprintf(stderr, "oom_test: %s fails with no allocation failing: %s\n", what.c_str(), error.c_str());
    return 1;
  }
  std::printf("oom_test: %s makes %ld allocations; failing each in turn\n", what.c_str(), total);
  long errors = 0, absorbed = 0;
  for (long k = 1; k <= total; ++k) {
    std::string result;
    gCount = 0;
    gFailAt = k;
    const std::string failure = attempt(result);
    gFailAt = 0;
    if (!failure.empty()) {
      ++errors;
      continue;
    }
    // A failure some code handled on its own (pugixml retrying, a cache): the result must be whole.
    if (result != expected) {
      std::fprintf(stderr, "oom_test: allocation %ld failed, yet %s succeeded with another result\n", k, what.c_str());
      return 1;
    }
    ++absorbed;
  }
  if (!gWrongCode.empty()) {
    std::fprintf(stderr, "oom_test: a failing allocation gave an error of another code than OutOfMemory: %s\n",
                 gWrongCode.c_str());
    return 1;
  }
  std::printf("oom_test: %ld failing runs returned an OutOfMemory error, %ld absorbed the failure, none crashed\n",
              errors, absorbed);
  return 0;
}

// An error's text, never empty for an error (a message-less error is a failure of its own). An
// allocation failing must be reported as OutOfMemory, not as damage to the input.
std::string messageOf(const hrt::Error& error) {
  if (error.code != hrt::ErrorCode::OutOfMemory && gWrongCode.empty()) {
    gWrongCode = std::string(hrt::errorCodeName(error.code)) + ": " + error.toString();
  }
  return error.message.empty() ? "an error without a message" : error.toString();
}

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: oom_test folder|tbg|hrt|capi|pixels|loose DEMO_FOLDER DEMO_TBG DEMO_HRT DEMO_LOOSE_TBG\n");
    return 2;
  }
  const std::string kind = argv[1];
  pugi::set_memory_management_functions(pugiAllocate, pugiDeallocate);

  if (kind == "folder" || kind == "tbg" || kind == "hrt") {
    const std::string path = kind == "folder" ? argv[2] : kind == "tbg" ? argv[3] : argv[4];
    return failEach("loading " + path, [&](std::string& result) {
      hrt::Result<hrt::LoadedProject> loaded = hrt::loadProject(path);
      std::string message;
      unhooked([&] {
        if (!loaded) {
          message = messageOf(loaded.error());
        } else {
          result = std::to_string(loaded->project->nodes.size()) + " nodes, " +
                   std::to_string(loaded->project->curves.size()) + " curves";
        }
      });
      return message;
    });
  }
  if (kind == "capi") {
    // The C API: every failing allocation is HRT_ERROR_OUT_OF_MEMORY.
    const std::string path = argv[2];
    return failEach("hrt_import_open of " + path, [&](std::string& result) {
      hrt_project* project = nullptr;
      const hrt_status status = hrt_import_open(path.c_str(), nullptr, &project);
      std::string message;
      unhooked([&] {
        if (status != HRT_OK) {
          message = std::string(hrt_status_name(status)) + ": " + hrt_last_error();
          if (status != HRT_ERROR_OUT_OF_MEMORY && gWrongCode.empty()) gWrongCode = message;
        } else {
          uint32_t clips = 0;
          hrt_project_clip_count(project, &clips);
          result = std::to_string(clips) + " clips";
        }
        if (project) hrt_project_release(project);
      });
      return message;
    });
  }
  if (kind == "pixels" || kind == "loose") {
    const std::string path = kind == "pixels" ? argv[2] : argv[5];
    hrt::Result<hrt::LoadedProject> loaded = hrt::loadProject(path);
    if (!loaded) {
      std::fprintf(stderr, "oom_test: %s does not load: %s\n", path.c_str(), loaded.error().toString().c_str());
      return 1;
    }
    const hrt::Project& project = *loaded->project;
    return failEach("decoding the sheets of " + path, [&](std::string& result) {
      for (hrt::Index sheet = 0; sheet < project.sheets.size(); ++sheet) {
        hrt::Result<hrt::SheetPixels> pixels = hrt::loadSheetPixels(project, sheet);
        std::string message;
        unhooked([&] {
          if (!pixels) {
            message = messageOf(pixels.error());
          } else {
            result += std::to_string(pixels->width) + "x" + std::to_string(pixels->height) + ":";
            result.append(pixels->rgba.begin(), pixels->rgba.end());
          }
        });
        if (!message.empty()) return message;
      }
      return std::string();
    });
  }
  std::fprintf(stderr, "oom_test: unknown kind '%s'\n", kind.c_str());
  return 2;
}
