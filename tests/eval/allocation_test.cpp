// Evaluating a frame allocates nothing once a ClipPose exists (DESIGN.md "Data").
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <new>

#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define HRT_COUNT_ALLOCATIONS 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HRT_COUNT_ALLOCATIONS 0
#endif
#endif
#ifndef HRT_COUNT_ALLOCATIONS
#define HRT_COUNT_ALLOCATIONS 1
#endif

#if HRT_COUNT_ALLOCATIONS
namespace {
std::atomic<long> gAllocations{0};
}
void* operator new(std::size_t n) {
  gAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace hrt {
namespace {

std::string demoExport() { return std::string(HRT_SOURCE_DIR) + "/examples/demo"; }
std::string sample(const char* name) { return std::string(HRT_SOURCE_DIR) + "/../shared/samples/" + name; }

void expectNoAllocationPerFrame(const std::string& path) {
#if !HRT_COUNT_ALLOCATIONS
  (void)path;
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#else
  auto loaded = loadProject(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    DeformWeights weights(pose, 20);
    std::vector<Vec2> mesh(4096 * 4);
    pose.evaluate(1);
    const long before = gAllocations.load();
    for (double f = 0; f <= p.clips[c].length + 2; f += 0.5) {
      pose.evaluate(f);
      for (const DrawItem& d : pose.draws()) {
        auto w = weights.weightsFor(pose, d);
        if (w.empty() || w.size() > mesh.size()) continue;
        const Sprite& s = p.sprites[d.sprite];
        skinVertices(pose, d, meshGrid(s.w, s.h, 20), w, std::span(mesh).first(w.size()));
      }
    }
    EXPECT_EQ(gAllocations.load() - before, 0) << "clip " << p.str(p.clips[c].name);
  }
#endif
}

TEST(EvalAllocation, DemoExportEvaluatesWithoutAllocating) { expectNoAllocationPerFrame(demoExport()); }

TEST(EvalAllocation, WishlingEvaluatesWithoutAllocating) {
  if (!std::filesystem::exists(sample("wishling"))) GTEST_SKIP() << "../shared/samples not found";
  expectNoAllocationPerFrame(sample("wishling"));
}

// A game's frame: update (queue, crossfade, props, events) and draw data. Once every clip has
// been played once, nothing allocates.
TEST(EvalAllocation, ClipInstanceUpdatesWithoutAllocating) {
#if !HRT_COUNT_ALLOCATIONS
  GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
#else
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipInstance inst(*loaded->project);
  auto session = [&] {
    PlayOptions once;
    once.mode = PlayMode::Once;
    EXPECT_TRUE(inst.play("Hop_Idle", once));
    EXPECT_TRUE(inst.queue("Hop_Walk", once));
    EXPECT_TRUE(inst.queue("Hop_Wave"));
    size_t events = 0;
    for (int i = 0; i < 240; ++i) {
      events += inst.update(1.0 / 60).size();
      if (i == 100) {
        EXPECT_TRUE(inst.crossfade("Hop_Idle", 0.5));
      }
      inst.drawData();
    }
    return events;
  };
  ASSERT_TRUE(inst.play("Hop_Walk"));
  auto prop = inst.attachProp("Hop_Props", "Hop_Balloon", "Hop_Hand_R");
  ASSERT_TRUE(prop);
  ASSERT_TRUE(inst.playProp(*prop, PlayOptions{}));
  session();   // warm-up: every clip's pose, builder and buffers
  const long before = gAllocations.load();
  const size_t events = session();
  EXPECT_EQ(gAllocations.load() - before, 0);
  EXPECT_GT(events, 5u);
#endif
}

}  // namespace
}  // namespace hrt
