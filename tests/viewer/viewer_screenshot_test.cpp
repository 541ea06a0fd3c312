// The viewer's GL screenshots (Mesa software GL under Xvfb) against `hrt render`'s software
// rasteriser for the same frame, view and background: plain drawings, bones and cutters on the
// demo, and samples from ../shared when present. The two differ only in rounding (GL filters with
// 8-bit texel weights and snaps vertices differently), so a small tolerance is allowed; the
// maximum and mean channel difference and the share of differing pixels of every frame are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <sstream>

#include "hrt/limits.hpp"
#include "image/png.hpp"
#include "viewer/viewer_process.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxChannelDifference = 8;   // out of 255; measured: at most 3 (docs/rendering.md)
constexpr double kMeanChannelDifference = 0.1;   // measured: at most 0.05

struct Case {
  std::string exportPath, clip, frame, size, view, background;
  bool gpuSkinning = false;
  std::string from = "";   // draw the frames from here first (--from), checking what each uploads
  bool recolored = false;  // and expect frames whose colours alone change
};

// The viewer's "upload frame F: B bytes (positions P, masked matte M, colours C, static
// kept|changed)" lines: a frame whose static streams were kept uploads its positions, masked matte
// coordinates and, when they changed, its colours, nothing more. Returns how many frames changed
// their colours alone.
size_t expectUploads(const std::string& output) {
  std::istringstream lines(output);
  size_t kept = 0, changed = 0, recolored = 0;
  for (std::string line; std::getline(lines, line);) {
    double frame = 0;
    size_t bytes = 0, positions = 0, masked = 0, colors = 0;
    char state[16] = {};
    if (std::sscanf(line.c_str(), "upload frame %lf: %zu bytes (positions %zu, masked matte %zu, colours %zu, static %15[a-z])",
                    &frame, &bytes, &positions, &masked, &colors, state) != 6) {
      continue;
    }
    if (std::string(state) == "kept") {
      EXPECT_EQ(bytes, positions + masked + colors) << line;
      ++kept;
      recolored += colors > 0 ? 1 : 0;
    } else {
      EXPECT_GT(bytes, positions + masked + colors) << line;
      ++changed;
    }
  }
  EXPECT_GE(changed, 1u) << output;   // the first frame uploads everything
  EXPECT_GE(kept, 1u) << output;
  return recolored;
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Difference {
  int max = 0;
  double mean = 0;
  double mismatched = 0;   // fraction of pixels with any channel different
};

Difference compare(const image::Image& a, const image::Image& b) {
  Difference d;
  double sum = 0;
  size_t mismatched = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4) {
    bool differs = false;
    for (size_t k = i; k < i + 4; ++k) {
      const int delta = std::abs(int{a.rgba[k]} - int{b.rgba[k]});
      d.max = std::max(d.max, delta);
      sum += delta;
      differs = differs || delta != 0;
    }
    mismatched += differs ? 1 : 0;
  }
  d.mean = a.rgba.empty() ? 0 : sum / static_cast<double>(a.rgba.size());
  d.mismatched = a.rgba.empty() ? 0 : static_cast<double>(mismatched) / static_cast<double>(a.rgba.size() / 4);
  return d;
}

void expectSameImage(const Case& c, const std::string& name) {
  const std::optional<std::string> prefix = test::displayPrefix();
  if (!prefix) GTEST_SKIP() << "no X display and no xvfb-run/Xvfb (scripts/install-deps.sh installs xvfb), or no viewer built";
#ifdef HRT_VIEWER_PATH
  const fs::path dir = fs::temp_directory_path() / ("hrt_viewer_shot_" + std::to_string(getpid()) + "_" + name);
  fs::create_directories(dir);
  std::string common = " " + test::quoted(c.exportPath) + " --clip " + test::quoted(c.clip) + " --frame " + c.frame +
                       " --background " + test::quoted(c.background);
  if (!c.size.empty()) common += " --size " + c.size;
  if (!c.view.empty()) common += " --view " + c.view;
  const fs::path software = dir / "software.png", gl = dir / "gl.png";
  const test::ViewerRun render = test::runCommand(std::string(HRT_CLI_PATH) + " render" + common + " -o " + test::quoted(software));
  ASSERT_EQ(render.status, 0) << render.output;
  const test::ViewerRun shot = test::runCommand(*prefix + HRT_VIEWER_PATH + common + (c.gpuSkinning ? " --gpu-skinning" : "") +
                                                (c.from.empty() ? "" : " --from " + c.from) + " --screenshot " +
                                                test::quoted(gl) + " --exit");
  ASSERT_EQ(shot.status, 0) << shot.output;
  if (!c.from.empty()) {
    const size_t recolored = expectUploads(shot.output);
    if (c.recolored) {
      EXPECT_GT(recolored, 0u) << shot.output;
    }
  }

  Result<image::Image> a = image::decodePng(readFile(software), software.string(), LoadLimits{});
  Result<image::Image> b = image::decodePng(readFile(gl), gl.string(), LoadLimits{});
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a->width, b->width);
  ASSERT_EQ(a->height, b->height);
  const Difference d = compare(*a, *b);
  std::printf("[ viewer   ] %s %s frame %s%s: %dx%d, max channel difference %d, mean %.4f, pixels differing %.4f%%\n",
              name.c_str(), c.clip.c_str(), c.frame.c_str(), c.gpuSkinning ? " (GPU skinning)" : "", a->width, a->height, d.max,
              d.mean, 100 * d.mismatched);
  EXPECT_LE(d.max, kMaxChannelDifference);
  EXPECT_LE(d.mean, kMeanChannelDifference);
  fs::remove_all(dir);
#endif
}

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
const fs::path kSamples = fs::path(HRT_SOURCE_DIR) / ".." / "shared" / "samples";

// Hop_Idle frame 1: quads, the antenna's bones, the mouth's cutter and the belly's inverse cutter.
TEST(ViewerScreenshot, DemoIdleMatchesSoftware) {
  expectSameImage({kDemo, "Hop_Idle", "1", "256x256", "", "#336699"}, "idle1");
}

// The automatic view and size of `hrt render` (no --view, no --size), mid-walk on a catmull path.
TEST(ViewerScreenshot, DemoWalkAutomaticFramingMatchesSoftware) {
  expectSameImage({kDemo, "Hop_Walk", "9", "", "", "#ffffff"}, "walk9");
}

// A fractional frame, a view zoomed on the face (mouth cutter, magnified texels) and transparency.
TEST(ViewerScreenshot, DemoWaveZoomedTransparentMatchesSoftware) {
  expectSameImage({kDemo, "Hop_Wave", "6.5", "320x200", "-80,40,80,140", "transparent"}, "wave6");
}

// Skinned in the vertex shader from the bone matrices instead of the CPU-skinned vertices.
TEST(ViewerScreenshot, DemoIdleGpuSkinningMatchesSoftware) {
  expectSameImage({kDemo, "Hop_Idle", "13", "256x256", "-60,100,60,240", "#202020", true}, "idle13gpu");
}

// Frames 1 to 12 drawn one after another, as a game draws them: frames that keep the static streams
// upload only positions and masked matte coordinates, and the last still matches the software
// rasteriser (cutters included).
TEST(ViewerScreenshot, DemoIdleDrawnFrameAfterFrameUploadsPositionsOnly) {
  Case c{kDemo, "Hop_Idle", "12", "256x256", "", "#336699"};
  c.from = "1";
  expectSameImage(c, "idle1to12");
}

// Hop_Walk fades its shadow: frames keep their static streams and upload new colours as well.
TEST(ViewerScreenshot, DemoWalkDrawnFrameAfterFrameUploadsColoursWhenTheyChange) {
  Case c{kDemo, "Hop_Walk", "8", "256x256", "", "#ffffff"};
  c.from = "1";
  c.recolored = true;
  expectSameImage(c, "walk1to8");
}

void sampleCase(const std::string& sample, const std::string& clip, const std::string& frame, bool gpu,
                const std::string& name) {
  if (!fs::exists(kSamples / sample)) GTEST_SKIP() << "sample export " << sample << " not found under " << kSamples;
  expectSameImage({(kSamples / sample).string(), clip, frame, "384x384", "", "#808080", gpu}, name);
}

// wishling: many bone deformations, cutters and inverse cutters in one character.
TEST(ViewerScreenshot, SampleWishlingIdleMatchesSoftware) { sampleCase("wishling", "Wishling_Idle", "10", false, "wishling"); }
TEST(ViewerScreenshot, SampleWishlingRunGpuSkinningMatchesSoftware) {
  sampleCase("wishling", "Wishling_Run", "5", true, "wishlinggpu");
}
// spaceduck: the oldest generation, plain quads only.
TEST(ViewerScreenshot, SampleSpaceduckMatchesSoftware) { sampleCase("spaceduck", "SD_run_SD_run", "12", false, "spaceduck"); }
// A .tbg archive with loose sprites packed into a sheet at load.
TEST(ViewerScreenshot, SampleTbgSlyMatchesSoftware) {
  sampleCase("tbg_sly_character", "Sly_Fox-P_sly_idle", "30", false, "sly");
}

}  // namespace
}  // namespace hrt
