// Whole-export loading never crashes on damaged files: it loads or returns an error that names
// the file (and a line for XML problems).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "hrt/evaluate.hpp"
#include "support/mini_export.hpp"

namespace hrt {
namespace {

namespace fs = std::filesystem;
const fs::path kDemo = fs::path(HRT_SOURCE_DIR) / "examples" / "demo";

class DamagedDemo : public ::testing::TestWithParam<const char*> {};

// Loads the demo with one file replaced; a successful load must also evaluate.
void expectCleanOutcome(const testing::TempDir& dir, const std::string& file) {
  Result<LoadedProject> loaded = loadProject(dir.str());
  if (!loaded) {
    EXPECT_FALSE(loaded.error().where.file.empty()) << loaded.error().toString();
    EXPECT_FALSE(loaded.error().message.empty());
    return;
  }
  const Project& p = *loaded->project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    ClipPose pose(p, c);
    pose.evaluate(1);
    pose.evaluate(p.clips[c].length / 2 + 0.5);
  }
  (void)file;
}

TEST_P(DamagedDemo, PrefixesAndByteFlipsLoadOrFailCleanly) {
  const std::string file = GetParam();
  testing::TempDir dir;
  for (const auto& e : fs::directory_iterator(kDemo)) {
    fs::copy(e.path(), dir.path() / e.path().filename(), fs::copy_options::recursive);
  }
  const std::string original = testing::readFile(kDemo / file);
  // About 60 prefixes spread over the file, including the empty one, all cutting the closing
  // root tag at least.
  const size_t complete = original.rfind('>');
  const size_t step = std::max<size_t>(1, complete / 60);
  for (size_t n = 0; n < complete; n += step) {
    testing::writeFile(dir.path() / file, original.substr(0, n));
    SCOPED_TRACE(file + " truncated to " + std::to_string(n) + " bytes");
    Result<LoadedProject> loaded = loadProject(dir.str());
    ASSERT_FALSE(loaded) << "a truncated " << file << " loaded";
    EXPECT_EQ(loaded.error().where.file, file) << loaded.error().toString();
  }
  std::mt19937 rng(1234);
  for (int trial = 0; trial < 60; ++trial) {
    std::string damaged = original;
    for (int k = 0; k < 4; ++k) {
      damaged[rng() % damaged.size()] = static_cast<char>(rng() % 256);
    }
    testing::writeFile(dir.path() / file, damaged);
    SCOPED_TRACE(file + " flip trial " + std::to_string(trial));
    expectCleanOutcome(dir, file);
  }
}

INSTANTIATE_TEST_SUITE_P(CompileBadInput, DamagedDemo,
                         ::testing::Values("stage.xml", "skeleton.xml", "animation.xml", "drawingAnimation.xml",
                                           "spriteSheets.xml"));

TEST(CompileBadInput, MissingFileIsNamed) {
  testing::TempDir dir;
  for (const auto& e : fs::directory_iterator(kDemo)) {
    fs::copy(e.path(), dir.path() / e.path().filename(), fs::copy_options::recursive);
  }
  fs::remove(dir.path() / "animation.xml");
  Result<LoadedProject> loaded = loadProject(dir.str());
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "animation.xml") << loaded.error().toString();
  fs::remove(dir.path() / "spriteSheets" / "demo-hd.png");
  loaded = loadProject(dir.str());
  ASSERT_FALSE(loaded);
}

TEST(CompileBadInput, HugeRepeatAndRectOutsideTheSheetAreErrors) {
  testing::TempDir dir;
  testing::MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="0" name="a"/></nodes><links><link in="S" out="0"/></links></skeleton></skeletons>)";
  e.drawingAnimation = "<drawingAnimations><drawingAnimation name=\"D\" spritesheet=\"sheet\">\n<drawing node=\"a\">\n"
                       "<drw name=\"s1\" frame=\"1\" repeat=\"1e12\"/></drawing></drawingAnimation></drawingAnimations>";
  e.spriteSheets = testing::simpleSheet();
  Result<LoadedProject> loaded = e.load(dir);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "drawingAnimation.xml");
  EXPECT_EQ(loaded.error().where.line, 3u);

  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"><drawing node="a"><drw name="s1"/></drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = "<spritesheets><spritesheet name=\"sheet\" resolution=\"r\" filename=\"sheet.png\">\n"
                   "<sprite name=\"s1\" rect=\"60,0,16,8\"/></spritesheet></spritesheets>";
  loaded = e.load(dir);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "spriteSheets.xml");
  EXPECT_EQ(loaded.error().where.line, 2u);
  EXPECT_NE(loaded.error().message.find("outside"), std::string::npos) << loaded.error().message;
}

}  // namespace
}  // namespace hrt
