// Golden images of the project's own demo export, drawn by `hrt render`: plain drawings, a bone
// chain (the antenna), a cutter (the mouth) and an inverse cutter (the belly pattern).
// HRT_UPDATE_GOLDEN=1 rewrites the committed images (look at them before committing).
//
// The same export in the loose-sprite layout (examples/demo_loose.tbg: one PNG per drawing, larger
// than its crop rect, with non-zero pivots; scripts/make_demo_export.py) must draw the same images:
// its pivots were chosen from the sheet offsets by the placement rule of reference-behaviour §8.1,
// so a loose sprite placed by any other rule lands elsewhere and fails here.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <filesystem>
#include <sys/wait.h>

#include "io/io_test_helpers.hpp"
#include "image/png.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

constexpr int kTolerance = 2;   // per channel, out of 255: room for floating-point contraction

struct Golden {
  const char* exportPath;   // relative to the source folder
  const char* clip;
  const char* frame;
  const char* file;
};

class RenderGolden : public ::testing::TestWithParam<Golden> {};

TEST_P(RenderGolden, MatchesTheCommittedImage) {
  const Golden g = GetParam();
  testing::TempDir dir;
  const std::string out = dir / "frame.png";
  const std::string cmd = std::string(HRT_CLI_PATH) + " render '" + HRT_SOURCE_DIR + "/" + g.exportPath + "' --clip " +
                          g.clip + " --frame " + g.frame +
                          " --size 256x320 --view=-200,-230,200,270 --background '#f4f1ea' -o '" + out + "' > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const fs::path golden = fs::path(HRT_SOURCE_DIR) / "tests" / "golden" / g.file;
  const bool sheetDemo = std::string_view(g.exportPath) == "examples/demo";
  if (std::getenv("HRT_UPDATE_GOLDEN") && sheetDemo) {
    fs::copy_file(out, golden, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "golden image rewritten: " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing (HRT_UPDATE_GOLDEN=1 creates it)";
  auto mine = image::decodePng(testing::readFile(out), out, {});
  auto want = image::decodePng(testing::readFile(golden), golden.string(), {});
  ASSERT_TRUE(mine && want);
  ASSERT_EQ(mine->width, want->width);
  ASSERT_EQ(mine->height, want->height);
  int worst = 0;
  size_t differing = 0;
  for (size_t i = 0; i < mine->rgba.size(); ++i) {
    const int d = std::abs(mine->rgba[i] - want->rgba[i]);
    worst = std::max(worst, d);
    differing += d > 0;
  }
  std::printf("[golden] %s from %s: largest channel difference %d, %zu channels differ\n", g.file, g.exportPath,
              worst, differing);
  EXPECT_LE(worst, kTolerance) << "see " << out;
}

constexpr const char* kSheetDemo = "examples/demo";
constexpr const char* kLooseDemo = "examples/demo_loose.tbg";

INSTANTIATE_TEST_SUITE_P(
    Demo, RenderGolden,
    ::testing::Values(Golden{kSheetDemo, "Hop_Idle", "1", "demo_idle_1.png"},     // plain, bones, cutter, inverse cutter
                      Golden{kSheetDemo, "Hop_Walk", "5", "demo_walk_5.png"},     // stretched bones, skew, catmull path
                      Golden{kSheetDemo, "Hop_Wave", "5.5", "demo_wave_5.5.png"}, // moved cutter matte, drawing swap
                      Golden{kSheetDemo, "Hop_Props", "12", "demo_props_12.png"}),
    [](const auto& param) { return std::string(param.param.clip) + "_" + std::to_string(param.index); });

INSTANTIATE_TEST_SUITE_P(
    LooseDemo, RenderGolden,
    ::testing::Values(Golden{kLooseDemo, "Hop_Idle", "1", "demo_idle_1.png"},
                      Golden{kLooseDemo, "Hop_Walk", "5", "demo_walk_5.png"},
                      Golden{kLooseDemo, "Hop_Wave", "5.5", "demo_wave_5.5.png"},
                      Golden{kLooseDemo, "Hop_Props", "12", "demo_props_12.png"}),
    [](const auto& param) { return std::string(param.param.clip) + "_" + std::to_string(param.index); });

}  // namespace
}  // namespace hrt
