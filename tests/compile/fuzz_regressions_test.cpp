// Every input the fuzzers found that once crashed or broke an invariant (fuzz/regressions/) is
// replayed here through the public loaders, so the normal and sanitizer builds keep them fixed.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "compile/load_source.hpp"
#include "fuzz_support.hpp"
#include "hrt/convert.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/load.hpp"
#include "io/io_test_helpers.hpp"
#include "image/png.hpp"
#include "io/zip_source.hpp"
#include "xml/readers.hpp"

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

// Writes a fuzz_project_xml input (fuzz_support.hpp: five files in one container) as a folder.
void writeContainer(const std::string& input, const fs::path& dir) {
  fuzz::MemorySource source{LoadLimits{}};
  fuzz::splitContainer(input, source);
  for (const auto& [path, bytes] : source.files()) testing::writeFile(dir / path, bytes);
}

TEST(FuzzRegressions, ProjectXmlInputsLoadOrFailCleanly) {
  int replayed = 0;
  for (const auto& e : fs::directory_iterator(kRegressions / "project_xml")) {
    testing::TempDir dir;
    writeContainer(testing::readFile(e.path()), dir.path());
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(dir.str());
    if (loaded) exercise(*loaded->project, dir);
    // The same input as the fuzzer reads it (an in-memory source) must end the same way.
    fuzz::MemorySource memory{LoadLimits{}};
    fuzz::splitContainer(testing::readFile(e.path()), memory);
    Result<LoadedProject> fromMemory = loadProject(memory);
    EXPECT_EQ(fromMemory.ok(), loaded.ok()) << (loaded ? fromMemory.error().toString() : loaded.error().toString());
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

// Inputs of the targets that run one reader (fuzz/README.md): the reader must answer, and an
// error must name the file and a line.
template <class Reader>
void replayReader(const char* target, const char* file, Reader read) {
  const fs::path dir = kRegressions / target;
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().filename().string());
    Diagnostics diagnostics;
    auto result = read(testing::readFile(e.path()), file, LoadLimits{}, diagnostics);
    if (!result) {
      EXPECT_EQ(result.error().where.file, file) << result.error().toString();
    }
  }
}

TEST(FuzzRegressions, ReaderInputsParseOrFailCleanly) {
  replayReader("stage_xml", "stage.xml", xml::readStage);
  replayReader("skeleton_xml", "skeleton.xml", [](auto&&... a) { return xml::readSkeletons(a...); });
  replayReader("animation_xml", "animation.xml", [](auto&&... a) { return xml::readAnimations(a...); });
  replayReader("drawing_animation_xml", "drawingAnimation.xml", [](auto&&... a) { return xml::readDrawingAnimations(a...); });
  replayReader("sprite_sheets_xml", "spriteSheets.xml", [](auto&&... a) { return xml::readSpriteSheets(a...); });
  replayReader("sprite_crop", "a.png.sprite",
               [](std::string_view text, const std::string& file, const LoadLimits& limits, Diagnostics& d) {
                 return xml::readSpriteCrop(text, file, "a.png", limits, d);
               });
}

TEST(FuzzRegressions, ArchiveInputsLoadOrFailCleanly) {
  const fs::path dir = kRegressions / "tbg_zip";
  if (!fs::exists(dir)) return;
  for (const auto& e : fs::directory_iterator(dir)) {
    SCOPED_TRACE(e.path().filename().string());
    Result<LoadedProject> loaded = loadProject(e.path().string());
    testing::TempDir out;
    if (loaded) {
      exercise(*loaded->project, out);
    } else {
      EXPECT_FALSE(loaded.error().where.file.empty()) << loaded.error().toString();
    }
  }
}

// Every folder of fuzz/regressions/ is replayed by one of the tests here: a target whose
// regressions nobody replays would let its bugs come back unseen.
TEST(FuzzRegressions, EveryTargetsFolderIsReplayed) {
  const std::set<std::string> replayed = {"stage_xml", "skeleton_xml", "animation_xml", "drawing_animation_xml",
                                          "sprite_sheets_xml", "sprite_crop", "project_xml", "tbg_zip",
                                          "hrt_file", "png"};
  for (const auto& e : fs::directory_iterator(kRegressions)) {
    EXPECT_TRUE(replayed.count(e.path().filename().string())) << e.path() << " is not replayed by this file";
  }
}

TEST(FuzzRegressions, PngInputsDecodeOrFailCleanly) {
  for (const auto& e : fs::directory_iterator(kRegressions / "png")) {
    SCOPED_TRACE(e.path().filename().string());
    Result<image::Image> image = image::decodePng(testing::readFile(e.path()), e.path().filename().string(), {});
    if (image) {
      EXPECT_EQ(image->rgba.size(), static_cast<size_t>(image->width) * image->height * 4);
    }
  }
}

}  // namespace
}  // namespace hrt
