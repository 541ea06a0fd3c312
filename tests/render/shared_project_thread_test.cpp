// One loaded Project shared by several threads, each with its own ClipPose and DrawDataBuilder
// (DESIGN.md "Data": the project is immutable and safe to read from many threads). Every thread
// evaluates every frame of every clip and must get what a single thread gets, bit for bit. The
// suite name contains "Thread", so test.sh's ThreadSanitizer stage (ctest -R Thread) runs it.
#include <gtest/gtest.h>

#include <cstring>
#include <latch>
#include <thread>
#include <vector>

#include "hrt/load.hpp"
#include "hrt/render.hpp"
#include "support/vertex_view.hpp"

namespace hrt {
namespace {

// FNV-1a over the values themselves (not over structs, whose padding is unspecified).
struct Digest {
  uint64_t h = 1469598103934665603ull;
  template <class T>
  void add(const T& v) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &v, sizeof(T));
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
  void add(const Affine& m) {
    for (double v : {m.a, m.b, m.c, m.d, m.tx, m.ty}) add(v);
  }
};

// Digests of every frame (1, 1.5, … length) of one clip: poses, draw order and draw data.
std::vector<uint64_t> evaluateClip(const Project& project, Index clip) {
  ClipPose pose(project, clip);
  DrawSettings settings;
  settings.gpuSkinning = true;
  DrawDataBuilder builder(pose, settings);
  DrawData data;
  std::vector<uint64_t> digests;
  for (double frame = 1; frame <= project.clips[clip].length; frame += 0.5) {
    pose.evaluate(frame);
    builder.build(pose, data);
    Digest d;
    for (const NodePose& n : pose.nodes()) {
      d.add(n.world);
      d.add(n.z);
      d.add(n.opacity);
      d.add(n.sprite);
    }
    for (const DrawItem& item : pose.draws()) {
      d.add(item.node);
      d.add(item.sprite);
      d.add(item.matrix);
    }
    for (const test::Vertex& v : test::verticesOf(data)) {
      for (float f : {v.x, v.y, v.u, v.v, v.mu, v.mv}) d.add(f);
      for (uint8_t c : {v.r, v.g, v.b, v.a}) d.add(c);
    }
    for (uint32_t i : data.indices) d.add(i);
    for (const Affine& m : data.boneMatrices) d.add(m);
    d.add(data.batches.size());
    digests.push_back(d.h);
  }
  return digests;
}

std::vector<std::vector<uint64_t>> evaluateAll(const Project& project) {
  std::vector<std::vector<uint64_t>> all;
  for (Index c = 0; c < project.clips.size(); ++c) all.push_back(evaluateClip(project, c));
  return all;
}

TEST(SharedProjectThreads, EveryThreadEvaluatesTheDemoAsOneThreadDoes) {
  Result<LoadedProject> loaded = loadProject(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& project = *loaded->project;
  ASSERT_GT(project.clips.size(), 0u);
  const std::vector<std::vector<uint64_t>> expected = evaluateAll(project);

  constexpr int kThreads = 4;
  std::vector<std::vector<std::vector<uint64_t>>> results(kThreads);
  std::latch start(kThreads);   // all threads read the project at the same time
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      start.arrive_and_wait();
      results[t] = evaluateAll(project);
    });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(results[t], expected) << "thread " << t << " evaluated the shared project differently";
  }
}

}  // namespace
}  // namespace hrt
