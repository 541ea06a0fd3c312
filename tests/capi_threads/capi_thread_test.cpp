// The C API from several threads at once: instances of one shared project, each updated on its own
// thread, give exactly what one thread gives, and each thread reads its own last error. (A C++
// test in hrt_tests, so that the ThreadSanitizer stage of test.sh runs it; tests/capi/ holds the
// C programs.)
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "hrt/hrt.h"
#include "hrt/hrt_import.h"

namespace {

const char* const kClips[] = {"Hop_Walk", "Hop_Idle", "Hop_Wave"};
constexpr int kInstancesPerThread = 3, kThreads = 4, kSteps = 90;

// FNV-1a over bytes: a digest of everything an instance produced.
void mix(uint64_t& h, const void* data, size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
}

// Plays instance `which` for kSteps updates of a step size of its own and digests its events and
// draw data. Returns 0 on any failed call (the test then reports hrt_last_error()).
uint64_t playOne(hrt_project* project, int which, std::string& error) {
  hrt_instance* instance = nullptr;
  uint64_t h = 14695981039346656037ull;
  if (hrt_instance_create(project, &instance) != HRT_OK ||
      hrt_instance_play(instance, kClips[which % 3], nullptr) != HRT_OK) {
    error = hrt_last_error();
    hrt_instance_destroy(instance);
    return 0;
  }
  const double step = 1.0 / (30 + 7 * which);
  for (int s = 0; s < kSteps; ++s) {
    const hrt_event* events = nullptr;
    size_t count = 0;
    hrt_draw_data draw;
    if (hrt_instance_update(instance, step, &events, &count) != HRT_OK ||
        hrt_instance_draw_data(instance, &draw) != HRT_OK) {
      error = hrt_last_error();
      hrt_instance_destroy(instance);
      return 0;
    }
    for (size_t e = 0; e < count; ++e) {
      mix(h, &events[e].type, sizeof events[e].type);
      mix(h, &events[e].frame, sizeof events[e].frame);
    }
    mix(h, draw.positions, draw.vertex_count * sizeof(hrt_vertex_position));
    mix(h, draw.colors, draw.vertex_count * sizeof(hrt_vertex_color));
    mix(h, draw.uvs, draw.vertex_count * sizeof(hrt_vertex_uv));
    mix(h, draw.matte_coords, draw.vertex_count * sizeof(hrt_matte_coord));
    mix(h, draw.indices, draw.index_count * sizeof(uint32_t));
  }
  hrt_instance_destroy(instance);
  return h;
}

TEST(CApiThread, InstancesOnSeveralThreadsAgreeWithOneThreadAndKeepTheirOwnErrors) {
  const std::string demo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
  hrt_project* project = nullptr;
  ASSERT_EQ(hrt_import_open(demo.c_str(), nullptr, &project), HRT_OK) << hrt_last_error();
  constexpr int kAll = kThreads * kInstancesPerThread;

  std::vector<uint64_t> alone(kAll);
  std::string error;
  for (int i = 0; i < kAll; ++i) {
    alone[i] = playOne(project, i, error);
    ASSERT_NE(alone[i], 0u) << error;
  }

  std::vector<uint64_t> together(kAll);
  std::vector<std::string> errors(kThreads), ownError(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      hrt_instance* probe = nullptr;
      const std::string bad = "NoSuchClip_" + std::to_string(t);
      if (hrt_instance_create(project, &probe) == HRT_OK && hrt_instance_play(probe, bad.c_str(), nullptr) != HRT_OK) {
        for (int i = t * kInstancesPerThread; i < (t + 1) * kInstancesPerThread; ++i) {
          together[i] = playOne(project, i, errors[t]);
        }
        ownError[t] = hrt_last_error();   // still this thread's failed play: the updates succeeded
      }
      hrt_instance_destroy(probe);
    });
  }
  for (std::thread& th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_NE(ownError[t].find("NoSuchClip_" + std::to_string(t)), std::string::npos) << ownError[t];
    EXPECT_EQ(errors[t], "");
  }
  for (int i = 0; i < kAll; ++i) EXPECT_EQ(together[i], alone[i]) << "instance " << i;
  EXPECT_EQ(hrt_project_release(project), HRT_OK);
}

}  // namespace
