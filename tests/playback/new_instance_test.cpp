// A new instance of a clip already in use builds nothing shared: the clip's ClipData (plan, bone
// weights, skin plans, sound cues) exists, so creating the instance and its first frame allocate only
// the instance's own state, and that state is all it keeps (issue 14).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include <atomic>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"
#include "hrt/load.hpp"
#include "hrt/playback.hpp"
#include "model/clip_data_cache.hpp"

namespace hrt {
namespace {

struct Counts {
  long made = 0;       // allocations while creating the instance and playing its first frame
  long held = 0;       // blocks still alive after that first frame
  long retained = 0;   // blocks still alive once the instance is destroyed again
};

Counts newInstance(const std::shared_ptr<const Project>& project, const std::string& clip, size_t* bytes) {
  Counts c;
  const long made0 = cli::allocationCount(), alive0 = made0 - cli::releaseCount();
  {
    std::optional<ClipInstance> instance;
    instance.emplace(project);
    EXPECT_TRUE(instance->play(clip));
    instance->update(1.0 / 24);
    instance->drawData();
    c.made = cli::allocationCount() - made0;
    c.held = cli::allocationCount() - cli::releaseCount() - alive0;
    if (bytes) *bytes = instance->memoryBytes();
  }
  c.retained = cli::allocationCount() - cli::releaseCount() - alive0;
  return c;
}

void expectOwnStateOnly(const std::string& path, const std::string& clip) {
  if (!cli::countingAllocations()) GTEST_SKIP() << "allocation counting is disabled under AddressSanitizer";
  auto loaded = loadProject(path);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const std::shared_ptr<const Project> project = loaded->project;
  size_t bytes = 0;
  const Counts first = newInstance(project, clip, nullptr);    // builds the clip's ClipData
  const Counts second = newInstance(project, clip, &bytes);    // shares it
  const Counts third = newInstance(project, clip, nullptr);
  std::printf("[ NewInstance ] %s: first instance %ld allocations (%ld kept by the shared ClipData), "
              "second %ld (%ld blocks it holds after its first frame, %ld freed on the way), %zu bytes\n",
              clip.c_str(), first.made, first.retained, second.made, second.held, second.made - second.held, bytes);
  EXPECT_GT(first.retained, 0) << "the first instance leaves the clip's ClipData in the project";
  // Nothing shared is built again, nothing outlives the instance: every block it allocated was its own.
  EXPECT_EQ(second.retained, 0);
  EXPECT_EQ(third.retained, 0);
  EXPECT_EQ(second.made, third.made);
  EXPECT_LT(second.made, first.made);
  // And it holds every block it allocated: its buffers are sized once (the draw data to the clip's
  // largest frame), nothing is made and dropped on the way.
  EXPECT_EQ(second.made, second.held);
}

TEST(NewInstance, DemoAllocatesOnlyItsOwnState) {
  expectOwnStateOnly(std::string(HRT_SOURCE_DIR) + "/examples/demo", "Hop_Walk");
}

TEST(NewInstance, WishlingAllocatesOnlyItsOwnState) {
  const std::string path = std::string(HRT_SOURCE_DIR) + "/../shared/samples/wishling";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "../shared/samples is absent: needs wishling";
  expectOwnStateOnly(path, "Wishling_Idle");
}

// A null project is an empty one: every call naming a clip is an error, nothing crashes.
TEST(NewInstance, NullProjectIsEmpty) {
  ClipInstance instance(nullptr);
  EXPECT_FALSE(instance.play("Hop_Walk"));
  EXPECT_FALSE(instance.prepare("Hop_Walk"));
  EXPECT_FALSE(instance.setSkin("g", "s"));
  EXPECT_TRUE(instance.setResolution(""));
  EXPECT_TRUE(instance.update(1).empty());
  EXPECT_TRUE(instance.drawData().positions.empty());
  EXPECT_EQ(instance.clipName(0), "");
  instance.addMarker(0, 1, 1);
}

// prepare builds the instance's state for a clip ahead of time: playing it then allocates only
// the first frame's buffers; unknown and props clips are errors.
TEST(NewInstance, PrepareAheadOfPlay) {
  auto loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipInstance instance(loaded->project);
  EXPECT_FALSE(instance.prepare("Nope"));
  EXPECT_FALSE(instance.prepare("Hop_Props"));
  ASSERT_TRUE(instance.prepare("Hop_Walk"));
  const size_t prepared = instance.memoryBytes();
  EXPECT_GT(prepared, sizeof(ClipInstance));
  ASSERT_TRUE(instance.play("Hop_Walk"));
  EXPECT_EQ(instance.clipName(instance.clip()), "Hop_Walk");
  EXPECT_EQ(instance.memoryBytes(), prepared) << "play reused the prepared slot";
}

// Instances of a clip nobody has played, created on four threads at once: the clip's ClipData is
// built once (as many cache entries as one thread makes) and every instance draws the same frame.
TEST(NewInstanceThread, FirstUseFromManyThreadsAtOnce) {
  auto loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(loaded) << loaded.error().toString();
  auto drawn = [](const std::shared_ptr<const Project>& p) {
    ClipInstance instance(p);
    EXPECT_TRUE(instance.play("Hop_Walk"));
    instance.update(0.3);
    const DrawData& d = instance.drawData();
    return std::vector<float>{d.positions.empty() ? 0.0f : d.positions.back().x, static_cast<float>(d.positions.size()),
                              static_cast<float>(d.indices.size())};
  };
  const auto alone = std::make_shared<const Project>(*loaded->project);   // a copy: an empty cache
  const std::vector<float> expected = drawn(alone);
  const size_t entries = alone->clipData.get().size();
  const auto shared = std::make_shared<const Project>(*loaded->project);
  constexpr int kThreads = 4;
  std::atomic<int> ready{0};
  std::vector<std::vector<float>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      ready.fetch_add(1);
      while (ready.load() < kThreads) std::this_thread::yield();
      results[static_cast<size_t>(t)] = drawn(shared);
    });
  }
  for (auto& th : threads) th.join();
  for (const auto& r : results) EXPECT_EQ(r, expected);
  EXPECT_EQ(shared->clipData.get().size(), entries);
}

// Names by index, and sound paths from a table built once: the second call allocates nothing.
TEST(NewInstance, NamesAndSoundPaths) {
  auto loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  EXPECT_EQ(p.clipName(p.findClip("Hop_Wave")), "Hop_Wave");
  EXPECT_EQ(p.clipName(kNoIndex), "");
  ASSERT_FALSE(p.sheets.empty());
  for (Index s = 0; s < p.sheets.size(); ++s) EXPECT_FALSE(p.sheetName(s).empty()) << "sheet " << s;
  EXPECT_EQ(p.sheetName(p.sheetGroups[0].sheets.first), p.str(p.sheetGroups[0].name));
  EXPECT_EQ(p.sheetName(kNoIndex), "");
  ASSERT_FALSE(p.sounds.empty());
  const std::string_view first = soundFilePath(p, 0);
  EXPECT_FALSE(first.empty());
  const long before = cli::allocationCount();
  const std::string_view again = soundFilePath(p, 0);
  if (cli::countingAllocations()) {
    EXPECT_EQ(cli::allocationCount(), before);
  }
  EXPECT_EQ(again.data(), first.data());
  EXPECT_EQ(soundFilePath(p, kNoIndex), "");
}

}  // namespace
}  // namespace hrt
