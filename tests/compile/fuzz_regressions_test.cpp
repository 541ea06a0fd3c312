// Every input the fuzzers found that once crashed or broke an invariant (fuzz/regressions/) is
// replayed here through the public loaders, so the normal and sanitizer builds keep them fixed.
#include <gtest/gtest.h>

#include <filesystem>

#include "hrt/convert.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"
#include "io/png.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
const fs::path kRegressions = fs::path(HRT_SOURCE_DIR) / "fuzz" / "regressions";

// Whatever loads must evaluate, convert, and open again from the compiled file.
void exercise(const Project& p, const testing::TempDir& dir) {
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    for (double f : {0.0, 1.0, 2.5, static_cast<double>(p.clips[c].length)}) pose.evaluate(f);
  }
  const std::string out = dir / "again.hrt";
  Status written = writeCompiledProject(p, out, {});
  ASSERT_TRUE(written) << written.error().toString();
  Result<LoadedProject> reopened = loadProject(out);
  ASSERT_TRUE(reopened) << reopened.error().toString();
}

// The fuzz_project_xml container: sections separated by lines starting with "--8<--", in the order
// stage, skeleton, animation, drawingAnimation, spriteSheets; "--8<-- PATH" names the next file.
void writeContainer(const std::string& input, const fs::path& dir) {
  static const char* kFiles[] = {"stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml",
                                 "spriteSheets.xml"};
  size_t index = 0, pos = 0;
  std::string name = kFiles[0];
  while (pos <= input.size()) {
    size_t sep = input.find("\n--8<--", pos);
    if (sep == std::string::npos) sep = input.size();
    testing::writeFile(dir / name, input.substr(pos, sep - pos));
    if (sep >= input.size()) break;
    const size_t lineEnd = std::min(input.find('\n', sep + 1), input.size());
    std::string label = input.substr(sep + 7, lineEnd - sep - 7);
    label.erase(0, label.find_first_not_of(' '));
    label.erase(label.find_last_not_of(" \r") + 1);
    ++index;
    name = !label.empty() ? label : (index < 5 ? kFiles[index] : "extra.bin");
    pos = lineEnd + 1;
  }
}

TEST(FuzzRegressions, ProjectXmlInputsLoadOrFailCleanly) {
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(kRegressions / "project_xml")) {
    testing::TempDir dir;
    writeContainer(testing::readFile(e.path()), dir.path());
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(dir.str());
    if (loaded) exercise(*loaded->project, dir);
    ++replayed;
  }
  EXPECT_GT(replayed, 0);
}

TEST(FuzzRegressions, CompiledFilesLoadOrFailCleanly) {
  for (const auto& e : fs::directory_iterator(kRegressions / "hrt_file")) {
    testing::TempDir dir;
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(e.path().string());
    if (loaded) {
      exercise(*loaded->project, dir);
    } else {
      EXPECT_GE(loaded.error().where.offset, 0) << loaded.error().toString();
    }
  }
}

TEST(FuzzRegressions, PngInputsDecodeOrFailCleanly) {
  for (const auto& e : fs::directory_iterator(kRegressions / "png")) {
    SCOPED_TRACE(e.path().filename().string());
    Result<io::Image> image = io::decodePng(testing::readFile(e.path()), e.path().filename().string(), {});
    if (image) {
      EXPECT_EQ(image->rgba.size(), static_cast<size_t>(image->width) * image->height * 4);
    }
  }
}

}  // namespace
}  // namespace hrt
