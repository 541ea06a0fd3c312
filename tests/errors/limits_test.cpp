// Every cap of hrt::LoadLimits (include/hrt/limits.hpp, docs/limits.md), lowered by the caller
// as an embedding game would, turns the demo export into a clear error naming the file, the line
// or offset, and the limit. The defaults load the demo (the first test), so each failure below is
// the lowered cap's doing.
#include <gtest/gtest.h>

#include <sstream>

#include "errors/damaged_export.hpp"
#include "hrt/convert.hpp"
#include "hrt/textures.hpp"

namespace hrt::testing {
namespace {

// Text of line `line` (1-based) of `text`.
std::string lineText(const std::string& text, uint32_t line) {
  std::istringstream in(text);
  std::string s;
  for (uint32_t i = 0; i < line && std::getline(in, s); ++i) {
  }
  return s;
}

LoadOptions with(void (*set)(LoadLimits&)) {
  LoadOptions o;
  set(o.limits);
  return o;
}

// The load fails in `file` at a line whose text contains `onLine`, saying `problem`.
void expectLimitError(const LoadOptions& options, const std::string& file, const std::string& onLine,
                      const std::string& problem) {
  DamagedExport e;
  Result<LoadedProject> loaded = e.load(options);
  ASSERT_FALSE(loaded) << "the lowered limit did not stop the load";
  const Error& err = loaded.error();
  EXPECT_EQ(err.code, ErrorCode::Limit) << errorCodeName(err.code) << ": " << err.toString();
  EXPECT_EQ(err.where.file, file) << err.toString();
  ASSERT_GT(err.where.line, 0u) << err.toString();
  EXPECT_TRUE(contains(lineText(e.read(file), err.where.line), onLine))
      << err.toString() << "\nline " << err.where.line << ": " << lineText(e.read(file), err.where.line);
  EXPECT_TRUE(contains(err.toString(), problem)) << err.toString();
}

TEST(Limits, TheDefaultsLoadTheDemo) {
  DamagedExport e;
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
}

TEST(Limits, NodesPerSkeleton) {
  // Hop has 41 nodes: the 41st declaration (id 40) is one too many.
  expectLimitError(with([](LoadLimits& l) { l.maxNodesPerSkeleton = 40; }), "skeleton.xml", R"(<read id="40")",
                   "skeleton 'Hop' has more than 40 nodes");
}

TEST(Limits, TreeDepth) {
  expectLimitError(with([](LoadLimits& l) { l.maxTreeDepth = 3; }), "skeleton.xml", "<", "is deeper than 3 levels");
}

TEST(Limits, PointsPerCurve) {
  expectLimitError(with([](LoadLimits& l) { l.maxPointsPerCurve = 1; }), "animation.xml", "<pt ",
                   "has more than 1 points");
}

TEST(Limits, Curves) {
  expectLimitError(with([](LoadLimits& l) { l.maxCurves = 10; }), "animation.xml", " name=\"",
                   "more than 10 timed values in this file");
}

TEST(Limits, ExposuresPerDrawing) {
  // Hop_Antenna's drawing in Idle_Hop is the first with a second <drw>.
  expectLimitError(with([](LoadLimits& l) { l.maxExposuresPerDrawing = 1; }), "drawingAnimation.xml",
                   R"(<drw frame="7" repeat="6" name="3-Hop_Antenna-2.png"/>)",
                   "drawing for node 'Hop_Antenna' has more than 1 exposures");
}

TEST(Limits, StringLength) {
  // Attribute names are at most 16 bytes in the demo; the longest values are node names.
  expectLimitError(with([](LoadLimits& l) { l.maxStringLength = 20; }), "skeleton.xml",
                   R"(name="Hop_Antenna_Deformation")", "attribute 'name' of <deform> is longer than 20 bytes");
}

TEST(Limits, FrameNumbers) {
  expectLimitError(with([](LoadLimits& l) { l.maxFrame = 10; }), "animation.xml", R"(x="25")",
                   "attribute 'x' of <pt> is '25', beyond the frame limit 10");
}

TEST(Limits, ImageSideOfAStatedSheetSize) {
  expectLimitError(with([](LoadLimits& l) { l.maxImageSide = 1000; }), "spriteSheets.xml", "demo-hd.png",
                   "sheet 'demo' (hd) is 1024x512, beyond the limit of 1000 pixels a side");
}

TEST(Limits, ImageSideOfADecodedPng) {
  DamagedExport e;
  Result<LoadedProject> loaded = e.load();
  ASSERT_TRUE(loaded) << loaded.error().toString();
  LoadLimits limits;
  limits.maxImageSide = 1000;
  for (Index s = 0; s < loaded->project->sheets.size(); ++s) {
    const std::string file(loaded->project->str(loaded->project->sheets[s].filename));
    if (file != "spriteSheets/demo-hd.png") continue;
    Result<SheetPixels> pixels = loadSheetPixels(*loaded->project, s, limits);
    ASSERT_FALSE(pixels);
    EXPECT_EQ(pixels.error().code, ErrorCode::Limit) << pixels.error().toString();
    expectAtByte(pixels.error(), file, 16, "image is 1024x512 pixels, more than the limit of 1000 per side");
    return;
  }
  FAIL() << "no hd sheet";
}

TEST(Limits, FileSize) {
  DamagedExport e;
  const size_t size = e.read("animation.xml").size();
  LoadOptions o;
  o.limits.maxFileBytes = 100000;
  Result<LoadedProject> loaded = e.load(o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().toString(),
            e.root() + "/animation.xml: file is " + std::to_string(size) + " bytes, more than the limit of 100000");
}

TEST(Limits, TotalBytesOfAnExport) {
  DamagedExport e;
  LoadOptions o;
  o.limits.maxTotalBytes = e.read("stage.xml").size() + e.read("skeleton.xml").size() + e.read("animation.xml").size() + 10;
  Result<LoadedProject> loaded = e.load(o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().toString(), e.root() + "/drawingAnimation.xml: reading it would pass the limit of " +
                                           std::to_string(o.limits.maxTotalBytes) + " bytes read from one export");
}

TEST(Limits, ArchiveEntryCountEntrySizeAndDecompressedTotal) {
  DamagedExport e;
  const std::string path = e.dir() / "demo.tbg";
  zipFolder(e.root(), path, "", true);   // 10 files: 5 XML, 2 PNG, the README, hop.wav, ...
  LoadOptions o;
  o.limits.maxArchiveEntries = 5;
  Result<LoadedProject> loaded = loadProject(path, o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().where.file, path);
  EXPECT_TRUE(contains(loaded.error().message, "entries, more than the limit of 5")) << loaded.error().toString();

  // An entry inflating past the per-file cap (the deflated animation.xml is far smaller).
  o = {};
  o.limits.maxFileBytes = 100000;
  loaded = loadProject(path, o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().where.file, "animation.xml");
  EXPECT_TRUE(contains(loaded.error().message, "archive entry is " + std::to_string(e.read("animation.xml").size()) +
                                                   " bytes, more than the limit of 100000"))
      << loaded.error().toString();

  // Decompressed bytes over the whole archive.
  o = {};
  o.limits.maxTotalBytes = 100000;
  loaded = loadProject(path, o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().where.file, "animation.xml");
  EXPECT_TRUE(contains(loaded.error().message, "would pass the limit of 100000 bytes read from one export"))
      << loaded.error().toString();
}

TEST(Limits, CompiledFileSize) {
  TempDir dir;
  Result<LoadedProject> demo = loadProject(demoExport().string());
  ASSERT_TRUE(demo) << demo.error().toString();
  const std::string path = dir / "demo.hrt";
  ASSERT_TRUE(writeCompiledProject(*demo->project, path, {}));
  LoadOptions o;
  o.limits.maxTotalBytes = 1000;
  Result<LoadedProject> loaded = loadProject(path, o);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().code, ErrorCode::Limit) << loaded.error().toString();
  EXPECT_EQ(loaded.error().where.file, path);
  EXPECT_TRUE(contains(loaded.error().message, "1000")) << loaded.error().toString();
}

}  // namespace
}  // namespace hrt::testing
