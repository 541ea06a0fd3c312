// The frame at which a node first shows each sprite (its bone weights are computed there,
// reference §10), worked out in O(n log n) of a drawing's exposures: the same as a direct scan on
// random drawings, and a drawing of 100 000 exposures loads in well under a second of work
// (it took minutes when the scan was quadratic; issue 13, #3).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "support/mini_export.hpp"

namespace hrt::testing {
namespace {

struct Drw {
  double frame, repeat;
  int sprite;
};

MiniExport exportOf(const std::vector<Drw>& drws) {
  MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="a"/></nodes><links><link in="S" out="1"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"><drawing node="a">)";
  for (const Drw& d : drws) {
    char line[128];
    std::snprintf(line, sizeof line, "<drw name=\"s%d\" frame=\"%g\" repeat=\"%g\"/>\n", d.sprite, d.frame, d.repeat);
    e.drawingAnimation += line;
  }
  e.drawingAnimation += "</drawing></drawingAnimation></drawingAnimations>";
  e.spriteSheets = simpleSheet();
  return e;
}

// The rule written as directly as possible: exposure i first shows at the first whole frame of
// [frame, frame + repeat) no earlier exposure covers, else at its frame; a sprite's weight frame
// is the earliest over its exposures.
std::vector<float> directScan(const std::vector<Drw>& d) {
  std::vector<float> first(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    first[i] = static_cast<float>(d[i].frame);
    for (double f = std::ceil(d[i].frame); f < d[i].frame + d[i].repeat; f += 1) {
      bool covered = false;
      for (size_t j = 0; j < i; ++j) covered = covered || (f >= d[j].frame && f < d[j].frame + d[j].repeat);
      if (!covered) {
        first[i] = static_cast<float>(f);
        break;
      }
    }
  }
  std::vector<float> out(d.size());
  for (size_t i = 0; i < d.size(); ++i) {
    out[i] = first[i];
    for (size_t j = 0; j < d.size(); ++j) {
      if (d[j].sprite == d[i].sprite) out[i] = std::min(out[i], first[j]);
    }
  }
  return out;
}

TEST(WeightFrames, AgreeWithADirectScanOnRandomDrawings) {
  std::mt19937 random(13);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Drw> drws;
    const int n = 1 + static_cast<int>(random() % 12);
    for (int k = 0; k < n; ++k) {
      const double frame = 1 + static_cast<double>(random() % 40) / (random() % 3 == 0 ? 2.0 : 1.0);
      const double repeat = static_cast<double>(1 + random() % 10) / (random() % 4 == 0 ? 4.0 : 1.0);
      drws.push_back({frame, repeat, 1 + static_cast<int>(random() % 4)});
    }
    TempDir dir;
    Result<LoadedProject> loaded = exportOf(drws).load(dir);
    ASSERT_TRUE(loaded) << loaded.error().toString();
    const Project& p = *loaded->project;
    ASSERT_EQ(p.exposures.size(), drws.size());
    const std::vector<float> expected = directScan(drws);
    for (size_t i = 0; i < drws.size(); ++i) {
      EXPECT_EQ(p.exposures[i].weightFrame, expected[i]) << "trial " << trial << ", exposure " << i;
    }
  }
}

TEST(WeightFrames, AHundredThousandExposuresLoadQuickly) {
  std::vector<Drw> drws;
  // Each exposure overlaps the one before, and four sprites take turns: the quadratic scan
  // looked through every earlier exposure for each (10^10 steps).
  for (int k = 0; k < 100000; ++k) drws.push_back({1.0 + k, 2, 1 + k % 4});
  TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  Result<LoadedProject> loaded = exportOf(drws).load(dir);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  EXPECT_EQ(loaded->project->exposures.size(), drws.size());
  // About 0.2 s in Release and a few seconds under the sanitizers; the quadratic scan took tens
  // of seconds in Release.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  EXPECT_LT(seconds, 60.0);
#else
  EXPECT_LT(seconds, 4.0);
#endif
}

}  // namespace
}  // namespace hrt::testing
