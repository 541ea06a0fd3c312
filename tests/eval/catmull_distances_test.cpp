// A catmull path evaluated with its sample sums (appendCatmullDistances, what a clip's plan keeps)
// gives the same bits as the walk along the samples, for every catmull curve of the demo and the
// samples, at frames and arc fractions all along them, on the sample sums themselves and past
// either end, and for hostile fractions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "eval/catmull.hpp"
#include "hrt/load.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every catmull curve of `p`; returns how many were checked.
size_t checkProject(const Project& p, const std::string& name) {
  size_t curves = 0;
  for (Index c = 0; c < p.curves.size(); ++c) {
    if (p.curves[c].kind != CurveKind::Catmull || p.curves[c].points.count == 0) continue;
    ++curves;
    std::vector<double> distances;
    eval::appendCatmullDistances(p, c, distances);
    const uint32_t n = p.curves[c].points.count;
    EXPECT_EQ(distances.size(), size_t{n - 1} * model::kCatmullSamplesPerSegment);
    const CatmullPoint* pts = p.catmullPoints.data() + p.curves[c].points.first;
    const double last = pts[n - 1].lockedInTime, total = pts[n - 1].distance;
    std::vector<double> fractions = {0, 1, 0.5, -0.25, 1.25, std::nan(""), std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity(), 1e308, -1e308, 5e-324};
    for (int k = 0; k <= 400; ++k) fractions.push_back(k / 400.0);
    // Exactly on the sums, and just either side: where the walk stops is decided by >=.
    for (double sum : distances) {
      if (total > 0) {
        for (double f : {sum / total, std::nextafter(sum / total, 0.0), std::nextafter(sum / total, 2.0)}) {
          fractions.push_back(f);
        }
      }
    }
    for (double f : fractions) {
      const Vec3 walked = eval::evaluateCatmull(p, c, last, &f);
      const Vec3 looked = eval::evaluateCatmull(p, c, last, &f, distances.data());
      EXPECT_TRUE(sameBits(walked, looked)) << name << " curve " << c << " fraction " << f;
    }
    for (double frame = pts[0].lockedInTime - 2; frame <= last + 2; frame += 0.25) {
      const Vec3 walked = eval::evaluateCatmull(p, c, frame, nullptr);
      const Vec3 looked = eval::evaluateCatmull(p, c, frame, nullptr, distances.data());
      EXPECT_TRUE(sameBits(walked, looked)) << name << " curve " << c << " frame " << frame;
    }
    if (::testing::Test::HasFailure()) break;
  }
  return curves;
}

std::shared_ptr<const Project> load(const std::string& path) {
  auto loaded = loadProject(path);
  EXPECT_TRUE(loaded) << loaded.error().toString();
  return loaded ? loaded->project : nullptr;
}

TEST(CatmullDistances, TheDemoAndEverySampleGiveTheWalksBits) {
  size_t curves = 0;
  auto demo = load(std::string(HRT_SOURCE_DIR) + "/examples/demo");
  ASSERT_TRUE(demo);
  curves += checkProject(*demo, "demo");
  const fs::path samples = fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples";
  if (fs::exists(samples)) {
    for (const auto& entry : fs::directory_iterator(samples)) {
      if (!entry.is_directory()) continue;
      auto p = load(entry.path().string());
      ASSERT_TRUE(p);
      curves += checkProject(*p, entry.path().filename().string());
    }
  } else {
    std::printf("../shared/samples not found: the demo's catmull curves only\n");
  }
  EXPECT_GT(curves, 0u);
  std::printf("%zu catmull curves checked\n", curves);
}

}  // namespace
}  // namespace hrt
