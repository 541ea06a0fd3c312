// A crowd updated on several threads gives exactly what one thread gives (the TSan stage of
// test.sh runs every test named *Thread*).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <vector>

#include "hrt/crowd.hpp"
#include "hrt/load.hpp"
#include "hrt/thread_pool.hpp"

namespace hrt {
namespace {

std::string demoExport() { return std::string(HRT_SOURCE_DIR) + "/examples/demo"; }

bool sameBytes(const void* a, const void* b, size_t n) { return n == 0 || std::memcmp(a, b, n) == 0; }

void expectSameCrowd(const Crowd& a, const Crowd& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    const auto na = a.pose(i).nodes(), nb = b.pose(i).nodes();
    ASSERT_EQ(na.size(), nb.size());
    for (size_t k = 0; k < na.size(); ++k) {
      ASSERT_TRUE(sameBytes(&na[k].world, &nb[k].world, sizeof(Affine))) << "instance " << i << " node " << k;
      ASSERT_EQ(na[k].z, nb[k].z);
      ASSERT_EQ(na[k].sprite, nb[k].sprite);
    }
    const DrawData& da = a.drawData(i);
    const DrawData& db = b.drawData(i);
    ASSERT_EQ(da.vertexCount(), db.vertexCount()) << "instance " << i;
    ASSERT_EQ(da.indices, db.indices);
    ASSERT_TRUE(sameBytes(da.positions.data(), db.positions.data(), da.positions.size() * sizeof(VertexPosition)))
        << "instance " << i;
    ASSERT_TRUE(sameBytes(da.uvs.data(), db.uvs.data(), da.uvs.size() * sizeof(VertexUv))) << "instance " << i;
    ASSERT_TRUE(sameBytes(da.colors.data(), db.colors.data(), da.colors.size() * sizeof(VertexColor))) << "instance " << i;
    ASSERT_TRUE(sameBytes(da.matteCoords.data(), db.matteCoords.data(), da.matteCoords.size() * sizeof(MatteCoord)))
        << "instance " << i;
  }
}

TEST(CrowdThread, SeveralThreadsUpdateExactlyAsOneThread) {
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  for (Index clip = 0; clip < p.clips.size(); ++clip) {
    const ClipPose prototype(p, clip);
    constexpr size_t kInstances = 37;   // not a multiple of the thread count: uneven chunks
    const double length = std::max(1.0f, p.clips[clip].length);
    std::vector<double> frames(kInstances);
    Crowd one(prototype, DrawSettings{}, kInstances, 1);
    Crowd many(prototype, DrawSettings{}, kInstances, 3);
    ThreadPool serial(1), parallel(3);
    for (int step = 0; step < 6; ++step) {
      for (size_t i = 0; i < kInstances; ++i) frames[i] = 1 + std::fmod(0.37 * static_cast<double>(i) + 1.25 * step, length);
      one.update(serial, frames);
      many.update(parallel, frames);
      expectSameCrowd(one, many);
    }
    // And each instance is what a lone ClipPose evaluates at its frame.
    ClipPose alone(p, clip);
    alone.evaluate(frames[kInstances - 1]);
    const auto expected = alone.nodes();
    const auto got = many.pose(kInstances - 1).nodes();
    ASSERT_EQ(expected.size(), got.size());
    for (size_t k = 0; k < got.size(); ++k) EXPECT_TRUE(sameBytes(&expected[k].world, &got[k].world, sizeof(Affine)));
  }
}

// A pool larger than the crowd was made for works on maxThreads of its threads (it ran everything
// on the calling thread before), with the same results.
TEST(CrowdThread, APoolLargerThanPromisedStillSplitsTheWork) {
  auto loaded = loadProject(demoExport());
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const ClipPose prototype(*loaded->project, loaded->project->findClip("Hop_Walk"));
  constexpr size_t kInstances = 23;
  std::vector<double> frames(kInstances);
  for (size_t i = 0; i < kInstances; ++i) frames[i] = 1 + 0.7 * static_cast<double>(i);
  Crowd one(prototype, DrawSettings{}, kInstances, 1);
  Crowd two(prototype, DrawSettings{}, kInstances, 2);
  ThreadPool serial(1), large(4);
  one.update(serial, frames);
  two.update(large, frames);
  expectSameCrowd(one, two);
}

TEST(CrowdThread, PoolRunsEveryItemOnceInFixedChunks) {
  ThreadPool pool(4);
  std::vector<int> hits(1001, 0);
  std::vector<unsigned> owner(hits.size(), 99);
  for (int round = 0; round < 50; ++round) {
    pool.parallelFor(hits.size(), [&](size_t begin, size_t end, unsigned thread) {
      for (size_t i = begin; i < end; ++i) {
        ++hits[i];
        owner[i] = thread;
      }
    });
  }
  const size_t n = hits.size();
  for (unsigned t = 0; t < 4; ++t) {
    for (size_t i = n * t / 4; i < n * (t + 1) / 4; ++i) EXPECT_EQ(owner[i], t) << i;
  }
  for (size_t i = 0; i < n; ++i) EXPECT_EQ(hits[i], 50) << i;
  pool.parallelFor(0, [&](size_t, size_t, unsigned) { ADD_FAILURE() << "no work, no call"; });
}

}  // namespace
}  // namespace hrt
