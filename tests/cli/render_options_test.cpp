// hrt render, pose and play given bad options: errors naming the option and the problem, never
// a crash, a fallback or a file written anyway (issues 12 item 6, 13 findings 1, 6, 8, 11).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/cli_run.hpp"
#include "io/io_test_helpers.hpp"
#include "image/png.hpp"
#include "support/mini_export.hpp"

namespace hrt::testing {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = std::string(HRT_SOURCE_DIR) + "/examples/demo";

std::string render(const std::string& args) { return "render " + quoted(kDemo) + " --size 40x40 " + args; }

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(RenderOptions, TheOutputNameIsNeverAFormatString) {
  TempDir dir;
  for (const char* name : {"x_%s.png", "y_%d_%d.png", "z_%n.png", "w_%.png", "v_%999d.png", "u_%x.png"}) {
    SCOPED_TRACE(name);
    const CliRun r = runCli(render("--clip Hop_Idle --frames 1..2 -o " + quoted(dir / name)), true);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "hrt: error: -o '")) << r.out;
  }
  EXPECT_TRUE(filesIn(dir.path()).empty());
  // What is a placeholder works: %d, %Nd and %0Nd, with %% a percent sign.
  const CliRun ok = runCli(render("--clip Hop_Idle --frames 1..2 -o " + quoted(dir / "100%%_%03d.png")), true);
  ASSERT_EQ(ok.status, 0) << ok.out;
  EXPECT_EQ(filesIn(dir.path()), (std::vector<std::string>{"100%_001.png", "100%_002.png"}));
}

TEST(RenderOptions, AnExtensionHrtDoesNotWriteIsAnError) {
  TempDir dir;
  for (const char* name : {"x.jpg", "x", "x.png.txt", "frames_%d.gif"}) {
    SCOPED_TRACE(name);
    const CliRun r = runCli(render("--clip Hop_Idle --frame 3 -o " + quoted(dir / name)), true);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "-o '")) << r.out;
  }
  EXPECT_TRUE(filesIn(dir.path()).empty());
  EXPECT_EQ(runCli(render("--clip Hop_Idle --frame 3 -o " + quoted(dir / "UPPER.PNG"))).status, 0);
}

TEST(RenderOptions, AFrameOutsideTheClipIsAnError) {
  TempDir dir;
  // Hop_Idle has 24 frames: 1 … 24.999 show, 0.5, 25 and NaN are outside.
  for (const char* frame : {"0.5", "25", "-3", "1e9", "nan"}) {
    SCOPED_TRACE(frame);
    const CliRun r = runCli(render(std::string("--clip Hop_Idle --frame ") + frame + " -o " + quoted(dir / "f.png")), true);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "is outside clip 'Hop_Idle', whose frames are 1 … 24") || contains(r.out, "--frame"))
        << r.out;
  }
  const CliRun range = runCli(render("--clip Hop_Idle --frames 20..30 -o " + quoted(dir / "f_%d.png")), true);
  EXPECT_EQ(range.status, 2) << range.out;
  EXPECT_TRUE(filesIn(dir.path()).empty());
  EXPECT_EQ(runCli(render("--clip Hop_Idle --frame 24.5 -o " + quoted(dir / "f.png"))).status, 0);
}

TEST(RenderOptions, AnUnknownResolutionIsAnErrorOnEveryCommandThatTakesOne) {
  TempDir dir;
  const CliRun r = runCli(render("--clip Hop_Idle --frame 3 --resolution nope -o " + quoted(dir / "f.png")), true);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "--resolution: no resolution named 'nope' (the export has ")) << r.out;
  EXPECT_TRUE(filesIn(dir.path()).empty());
  const CliRun pose = runCli("pose " + quoted(kDemo) + " --clip Hop_Idle --frames 1 --resolution nope", true);
  EXPECT_EQ(pose.status, 2) << pose.out;
  EXPECT_TRUE(contains(pose.out, "no resolution named 'nope'")) << pose.out;
  // Not naming one is the reference's default: the first resolution.
  EXPECT_EQ(runCli("pose " + quoted(kDemo) + " --clip Hop_Idle --frames 1").status, 0);
}

TEST(RenderOptions, AContactSheetSaysWhichFramesItPickedAndLabelsItsCells) {
  TempDir dir;
  const std::string out = dir / "sheet.png";
  const CliRun r = runCli(render("--clip Hop_Idle --frames 1..6 --contact-sheet 2x2 -o " + quoted(out)), true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "contact sheet of 4 of 6 frames, evenly picked")) << r.out;
  EXPECT_TRUE(contains(r.out, ": 1, 2, 4, 6")) << r.out;
  Result<image::Image> sheet = image::decodePng(readFile(out), out, LoadLimits{});
  ASSERT_TRUE(sheet) << sheet.error().toString();
  // Two rows of a 40-pixel cell over a 27-pixel label (three lines: export, clip, frame).
  EXPECT_EQ(sheet->width, 80);
  ASSERT_EQ(sheet->height, 2 * (40 + 27));
  size_t labelPixels = 0, textPixels = 0;
  for (int32_t y = 40; y < 67; ++y) {
    for (int32_t x = 0; x < 40; ++x) {
      const uint8_t* p = &sheet->rgba[(static_cast<size_t>(y) * 80 + static_cast<size_t>(x)) * 4];
      labelPixels += p[3] == 255;
      textPixels += p[0] == 255 && p[1] == 255 && p[2] == 255;
    }
  }
  EXPECT_EQ(labelPixels, 27u * 40u) << "the label strip is opaque";
  EXPECT_GT(textPixels, 40u) << "the label has text";
}

TEST(RenderOptions, GifFrameDelaysNeverRoundToZero) {
  TempDir dir;
  const std::string out = dir / "fast.gif";
  const CliRun r = runCli(render("--clip Hop_Idle --frames 1..3 --fps 240 -o " + quoted(out)), true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "3 frames of 1 cs each (100 fps; asked for 240")) << r.out;
  const std::string gif = readFile(out);
  size_t controls = 0;
  for (size_t at = gif.find("\x21\xF9\x04"); at != std::string::npos; at = gif.find("\x21\xF9\x04", at + 1)) {
    ASSERT_LT(at + 6, gif.size());
    EXPECT_EQ(static_cast<uint8_t>(gif[at + 4]) | static_cast<uint8_t>(gif[at + 5]) << 8, 1) << "delay of frame " << controls;
    ++controls;
  }
  EXPECT_EQ(controls, 3u);
}

// A clip whose drawings have no exposures (Harmony 22+ archives have them).
struct EmptyClipExport {
  TempDir dir;
  EmptyClipExport() {
    MiniExport e;
    e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="a"/></nodes><links><link in="S" out="1"/></links></skeleton></skeletons>)";
    e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"/></drawingAnimations>)";
    e.spriteSheets = simpleSheet();
    Result<LoadedProject> loaded = e.load(dir);
    EXPECT_TRUE(loaded) << loaded.error().toString();
  }
};

TEST(RenderOptions, AnEmptyClipIsNotRenderedAsABlankImage) {
  EmptyClipExport e;
  const std::string out = e.dir / "blank.png";
  const CliRun r = runCli("render " + quoted(e.dir.str()) + " --clip clip -o " + quoted(out), true);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_TRUE(contains(r.out, "clip 'clip' is empty (its drawings have no exposures)")) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderOptions, AnEmptyClipPlaysWithoutLooping) {
  EmptyClipExport e;
  const CliRun loop = runCli("play " + quoted(e.dir.str()) + " --clip clip --seconds 3", true);
  ASSERT_EQ(loop.status, 0) << loop.out;
  EXPECT_FALSE(contains(loop.out, "looped")) << loop.out;
  EXPECT_TRUE(contains(loop.out, "started")) << loop.out;
  const CliRun once = runCli("play " + quoted(e.dir.str()) + " --clip clip --mode once --seconds 1", true);
  ASSERT_EQ(once.status, 0) << once.out;
  EXPECT_TRUE(contains(once.out, "ended")) << once.out;
  EXPECT_FALSE(contains(once.out, "looped")) << once.out;
}

// playback.md: playback never reaches lastFrame + 1; what hrt play prints must not say it does.
TEST(RenderOptions, PlayNeverPrintsTheFrameAfterTheLast) {
  const CliRun r = runCli("play " + quoted(kDemo) + " --clip Hop_Idle --mode once --seconds 2", true);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(contains(r.out, "ended")) << r.out;
  EXPECT_FALSE(contains(r.out, "25.000")) << r.out;
  EXPECT_TRUE(contains(r.out, "at frame 24.999")) << r.out;
}

}  // namespace
}  // namespace hrt::testing
