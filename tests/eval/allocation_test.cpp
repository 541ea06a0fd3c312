// Evaluating a frame allocates nothing once a ClipPose exists (DESIGN.md "Data").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "hrt/crowd.hpp"
#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "hrt/render.hpp"
#include "hrt/thread_pool.hpp"

#include "allocation_counter.hpp"

namespace hrt {
namespace {

std::string demoExport() { return std::string(HRT_SOURCE_DIR) + "/examples/demo"; }
std::string sample(const char* name) { return std::string(HRT_SOURCE_DIR) + "/../shared/samples/" + name; }

void expectNoAllocationPerFrame(const std::string& path) {
  if (!cli::countingAllocations()) GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
  auto loaded = loadProject(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    DeformWeights weights(pose, 20);
    std::vector<Vec2> mesh(4096 * 4);
    pose.evaluate(1);
    const long before = cli::allocationCount();
    for (double f = 0; f <= p.clips[c].length + 2; f += 0.5) {
      pose.evaluate(f);
      for (const DrawItem& d : pose.draws()) {
        auto w = weights.weightsFor(pose, d);
        if (w.empty() || w.size() > mesh.size()) continue;
        const Sprite& s = p.sprites[d.sprite];
        skinVertices(pose, d, meshGrid(s.w, s.h, 20), w, std::span(mesh).first(w.size()));
      }
    }
    EXPECT_EQ(cli::allocationCount() - before, 0) << "clip " << p.str(p.clips[c].name);
  }
}

// A draw-data builder whose pose changed looks (the sd resolution where it planned hd) weighs and
// plans the deformed drawings at every frame: in its scratch space, with nothing allocated after
// the first pass.
TEST(EvalAllocation, DrawsWeighedAtTheirFrameAllocateNothingAfterWarmUp) {
  if (!cli::countingAllocations()) GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    // Both builders plan the hd look; the pose then shows sd, whose antenna is planned on the spot.
    DrawDataBuilder builder(pose, DrawSettings{4, Color{}, true});
    DrawDataBuilder fresh(builder);
    ASSERT_TRUE(pose.setResolution("sd"));
    DrawData out;
    auto everyFrame = [&](DrawDataBuilder& b) {
      for (double f = 0; f <= p.clips[c].length + 2; f += 0.5) {
        pose.evaluate(f);
        b.build(pose, out);
      }
    };
    const size_t planned = builder.scratchBytes();
    everyFrame(builder);   // `out` grows to the clip's largest frame
    EXPECT_EQ(builder.scratchBytes(), planned) << "scratch is sized for the largest draw when the builder is made";
    long before = cli::allocationCount();
    everyFrame(builder);
    EXPECT_EQ(cli::allocationCount() - before, 0) << "clip " << p.str(p.clips[c].name);
    // A copy that has built nothing yet (a crowd's other thread) meets every frame without growing.
    before = cli::allocationCount();
    everyFrame(fresh);
    EXPECT_EQ(cli::allocationCount() - before, 0) << "a new builder, clip " << p.str(p.clips[c].name);
  }
}

TEST(EvalAllocation, DemoExportEvaluatesWithoutAllocating) { expectNoAllocationPerFrame(demoExport()); }

TEST(EvalAllocation, WishlingEvaluatesWithoutAllocating) {
  if (!std::filesystem::exists(sample("wishling"))) GTEST_SKIP() << "../shared/samples not found";
  expectNoAllocationPerFrame(sample("wishling"));
}

// A game's frame: update (queue, crossfade, props, events) and draw data. Once every clip has
// been played once, nothing allocates.
TEST(EvalAllocation, ClipInstanceUpdatesWithoutAllocating) {
  if (!cli::countingAllocations()) GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipInstance inst(loaded->project);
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
  const long before = cli::allocationCount();
  const size_t events = session();
  EXPECT_EQ(cli::allocationCount() - before, 0);
  EXPECT_GT(events, 5u);
}

// A whole frame of a crowd (evaluation and draw data of every instance, on two threads) allocates
// nothing once every instance has been updated once.
TEST(EvalAllocation, CrowdFramesAllocateNothingAfterWarmUp) {
  if (!cli::countingAllocations()) GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    const double length = std::max(1.0f, p.clips[c].length);
    Crowd crowd(ClipPose(p, c), DrawSettings{}, 9, 2);
    ThreadPool pool(2);
    std::vector<double> frames(crowd.size());
    // Warm-up over the whole clip: every instance meets its largest frame.
    for (double f = 1; f <= length; f += 0.5) {
      for (size_t i = 0; i < frames.size(); ++i) frames[i] = std::fmod(f + static_cast<double>(i), length) + 1;
      crowd.update(pool, frames);
    }
    const long before = cli::allocationCount();
    for (double f = 1; f <= length; f += 0.5) {
      for (size_t i = 0; i < frames.size(); ++i) frames[i] = std::fmod(f + static_cast<double>(i), length) + 1;
      crowd.update(pool, frames);
    }
    EXPECT_EQ(cli::allocationCount() - before, 0) << "clip " << p.str(p.clips[c].name);
  }
}

}  // namespace
}  // namespace hrt
