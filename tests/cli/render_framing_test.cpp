// The automatic view of `hrt render` (no --view): it frames the pixels the clip draws, not the
// transparent padding of its sprites, and never cuts a drawn pixel off.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io/io_test_helpers.hpp"
#include "image/png.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;

constexpr uint8_t kDrawn = 16;          // alpha that counts as drawn, as the framing counts it
constexpr double kLeastShare = 0.85;    // of each side: the 5 % margins leave about 91 %

struct Extent {
  double shareX = 0, shareY = 0;   // drawn box over the image's width and height
  bool touchesBorder = false;
};

// Renders `clip` at `frame` with the automatic view and size on a transparent background.
Extent automaticFrame(const std::string& exportPath, const std::string& clip, const char* frame) {
  testing::TempDir dir;
  const std::string out = dir / "frame.png";
  const std::string cmd = std::string(HRT_CLI_PATH) + " render '" + exportPath + "' --clip '" + clip +
                          "' --frame " + frame + " --background transparent -o '" + out + "' > /dev/null";
  Extent e;
  if (std::system(cmd.c_str()) != 0) {
    ADD_FAILURE() << cmd;
    return e;
  }
  Result<image::Image> image = image::decodePng(testing::readFile(out), out, {});
  if (!image) {
    ADD_FAILURE() << image.error().toString();
    return e;
  }
  int32_t x0 = image->width, y0 = image->height, x1 = -1, y1 = -1;
  for (int32_t y = 0; y < image->height; ++y) {
    for (int32_t x = 0; x < image->width; ++x) {
      if (image->rgba[(static_cast<size_t>(y) * image->width + x) * 4 + 3] < kDrawn) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 < 0) {
    ADD_FAILURE() << "nothing drawn";
    return e;
  }
  e.shareX = (x1 - x0 + 1.0) / image->width;
  e.shareY = (y1 - y0 + 1.0) / image->height;
  e.touchesBorder = x0 == 0 || y0 == 0 || x1 == image->width - 1 || y1 == image->height - 1;
  std::printf("[framing] %s %s frame %s: drawn box %.0f%% x %.0f%% of the image\n",
              fs::path(exportPath).filename().c_str(), clip.c_str(), frame, 100 * e.shareX, 100 * e.shareY);
  return e;
}

// A clip that stands still: the view is its drawn pixels plus the margins.
void expectFramed(const std::string& exportPath, const std::string& clip, const char* frame) {
  const Extent e = automaticFrame(exportPath, clip, frame);
  EXPECT_FALSE(e.touchesBorder) << clip;
  EXPECT_GE(std::max(e.shareX, e.shareY), kLeastShare) << clip;
}

TEST(RenderFraming, TheDemoFillsItsAutomaticView) {
  const std::string demo = std::string(HRT_SOURCE_DIR) + "/examples/demo";
  expectFramed(demo, "Hop_Idle", "1");
  expectFramed(std::string(HRT_SOURCE_DIR) + "/examples/demo_loose.tbg", "Hop_Idle", "1");
  // A walk moves: no frame may be cut off by the view of all of them.
  for (const char* frame : {"1", "5", "9", "13"}) EXPECT_FALSE(automaticFrame(demo, "Hop_Walk", frame).touchesBorder);
}

TEST(RenderFraming, SheetPaddingDoesNotSetTheView) {
  const fs::path barbmale = fs::path(testing::samplesDir()) / "barbmale";
  if (!fs::exists(barbmale)) GTEST_SKIP() << barbmale << " not found";
  // Its sprites sit in wide transparent rects with faint noise: the quads' box was 60 % empty.
  expectFramed(barbmale.string(), "Idle1_Idle1", "10");
}

}  // namespace
}  // namespace hrt
