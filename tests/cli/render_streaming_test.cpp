// hrt render writes GIFs and contact sheets frame by frame: a clip of 5,000 frames renders within
// an address-space limit that all its frames together would exceed many times (issue 13, #4).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "io/io_test_helpers.hpp"
#include "io/restricted_child.hpp"

namespace hrt::testing {
namespace {

namespace fs = std::filesystem;

// The demo with Hop_Idle lengthened to 5,000 frames (its first drawing held that long).
struct LongClipExport {
  TempDir dir;
  std::string path = dir / "demo";
  LongClipExport() {
    copyReadableByAll(fs::path(HRT_SOURCE_DIR) / "examples" / "demo", path);
    const fs::path file = fs::path(path) / "drawingAnimation.xml";
    std::string xml = readFile(file);
    const size_t at = xml.find("repeat=\"24\"");
    EXPECT_NE(at, std::string::npos);
    xml.replace(at, 11, "repeat=\"5000\"");
    writeFile(file, xml);
  }
};

// 5,000 frames of 160×160 RGBA are 512 MB; the limit leaves room for the program and one frame.
constexpr rlim_t kAddressSpace = 400u << 20;

void expectRendersWithinTheLimit(std::vector<std::string> args, const std::string& output, const std::string& expected) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "an address-space limit cannot be combined with a sanitizer's shadow memory";
#endif
  LongClipExport e;
  const std::string out = e.dir / output;
  std::vector<std::string> argv = {HRT_CLI_PATH, "render", e.path, "--clip", "Hop_Idle", "--size", "160x160", "-o", out};
  argv.insert(argv.end(), args.begin(), args.end());
  const ChildOutcome run = runProgramRestricted(Restriction::AddressSpace, argv, kAddressSpace);
  ASSERT_TRUE(run.started) << run.output;
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find(expected), std::string::npos) << run.output;
  EXPECT_GT(readFile(out).size(), 1000u);
}

TEST(RenderStreaming, AGifOfFiveThousandFrames) {
  // 24 fps is 4.17 cs a frame: the GIF says 4 cs (25 fps), and the command says so.
  expectRendersWithinTheLimit({}, "idle.gif", "5000 frames of 4 cs each (25 fps; asked for 24");
}

TEST(RenderStreaming, AContactSheetOfFiveThousandFrames) {
  expectRendersWithinTheLimit({"--contact-sheet", "4x4"}, "sheet.png", "contact sheet of 16 of 5000 frames");
}

}  // namespace
}  // namespace hrt::testing
