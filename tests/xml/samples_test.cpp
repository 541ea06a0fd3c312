// Every real export in ../shared/samples reads without errors and without warnings: every
// attribute and element Harmony writes is known. The one exception is <kinematic>, a node type the
// reference runtime does not know; it must be warned about.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "xml/left_out_elements.hpp"
#include "xml/readers.hpp"
#include "xml/xml_test_support.hpp"

namespace hrt::xml {
namespace {

namespace fs = std::filesystem;
using test::describe;
using test::readWholeFile;
using test::samplesDir;

std::vector<fs::path> exportFolders() {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(samplesDir(), ec)) {
    if (entry.is_directory() && fs::exists(entry.path() / "stage.xml")) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Only "unknown skeleton node type <kinematic>" is expected; anything else fails the test.
void expectClean(const Diagnostics& d, const std::string& what) {
  Diagnostics unexpected;
  for (const Diagnostic& x : d) {
    if (x.message.find("<kinematic>") == std::string::npos) unexpected.push_back(x);
  }
  EXPECT_TRUE(unexpected.empty()) << what << ":\n" << describe(unexpected);
}

size_t countKinematic(const Diagnostics& d) {
  return static_cast<size_t>(std::count_if(d.begin(), d.end(), [](const Diagnostic& x) {
    return x.message.find("<kinematic>") != std::string::npos;
  }));
}

TEST(XmlSamples, EveryExportFileReadsCleanly) {
  if (!fs::is_directory(samplesDir())) {
    GTEST_SKIP() << "sample exports not found at " << samplesDir()
                 << " (they live outside the repository; see DESIGN.md)";
  }
  const std::vector<fs::path> folders = exportFolders();
  ASSERT_FALSE(folders.empty());
  const LoadLimits limits;
  size_t filesRead = 0;
  for (const fs::path& folder : folders) {
    const std::string name = folder.filename().string();
    SCOPED_TRACE(name);
    const auto readIf = [&](const char* file, auto&& reader) {
      const fs::path path = folder / file;
      if (!fs::exists(path)) return;
      Diagnostics d;
      const std::string text = readWholeFile(path);
      const auto r = reader(text, std::string(file), limits, d);
      ASSERT_TRUE(r.ok()) << name << ": " << r.error().toString();
      expectClean(d, name + "/" + file);
      ++filesRead;
      if constexpr (std::is_same_v<std::decay_t<decltype(*r)>, SkeletonFile>) {
        size_t kinematic = 0;
        for (const SkeletonDoc& s : r->skeletons) {
          for (const SkeletonNodeDoc& n : s.nodes) kinematic += n.tag == "kinematic" ? 1 : 0;
        }
        EXPECT_EQ(countKinematic(d), kinematic) << "every <kinematic> node is warned about";
      }
    };
    readIf("stage.xml", readStage);
    readIf("skeleton.xml", [](auto&&... a) { return readSkeletons(a...); });
    readIf("animation.xml", [](auto&&... a) { return readAnimations(a...); });
    readIf("drawingAnimation.xml", [](auto&&... a) { return readDrawingAnimations(a...); });
    readIf("spriteSheets.xml", [](auto&&... a) { return readSpriteSheets(a...); });
  }
  EXPECT_GE(filesRead, folders.size() * 4);
}

// A load naming its clips cuts the others out of these files before parsing (left_out_elements):
// the scan must follow every real export, not fall back to parsing the file whole.
TEST(XmlSamples, TheClipScanFollowsEveryExportFile) {
  if (!fs::is_directory(samplesDir())) GTEST_SKIP() << "sample exports not found at " << samplesDir();
  const NameSet none;
  size_t files = 0;
  for (const fs::path& folder : exportFolders()) {
    for (const auto& [file, tag] : {std::pair{"skeleton.xml", "skeleton"}, {"animation.xml", "animation"},
                                    {"drawingAnimation.xml", "drawingAnimation"}, {"spriteSheets.xml", "spritesheet"}}) {
      if (!fs::exists(folder / file)) continue;
      const std::string text = readWholeFile(folder / file);
      const std::optional<std::string> cut = detail::withoutLeftOutElements(text, tag, none);
      ASSERT_TRUE(cut) << folder.filename() << "/" << file;
      EXPECT_EQ(std::count(cut->begin(), cut->end(), '\n'), std::count(text.begin(), text.end(), '\n'));
      EXPECT_EQ(cut->find(std::string("<") + tag + " "), std::string::npos) << folder.filename() << "/" << file;
      ++files;
    }
  }
  EXPECT_GE(files, 30u);
}

TEST(XmlSamples, EveryCropFileReadsCleanly) {
  if (!fs::is_directory(samplesDir())) {
    GTEST_SKIP() << "sample exports not found at " << samplesDir()
                 << " (they live outside the repository; see DESIGN.md)";
  }
  const LoadLimits limits;
  size_t crops = 0;
  for (const fs::path& folder : exportFolders()) {
    const fs::path sprites = folder / "sprites";
    if (!fs::is_directory(sprites)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(sprites)) {
      const std::string file = entry.path().filename().string();
      if (!entry.is_regular_file() || !file.ends_with(".png.sprite")) continue;
      const std::string rel = fs::relative(entry.path(), folder).generic_string();
      const std::string spriteName = file.substr(0, file.size() - std::string(".sprite").size());
      Diagnostics d;
      const auto r = readSpriteCrop(readWholeFile(entry.path()), rel, spriteName, limits, d);
      ASSERT_TRUE(r.ok()) << r.error().toString();
      EXPECT_TRUE(d.empty()) << describe(d);
      EXPECT_EQ(r->name, spriteName);
      EXPECT_EQ(r->file, rel);
      EXPECT_TRUE(r->rectValid) << rel;
      ++crops;
    }
  }
  EXPECT_GT(crops, 0u);
}

// Spot checks that the readers see what SOURCES.md counts.
TEST(XmlSamples, CountsMatchSourcesNotes) {
  const fs::path wishling = samplesDir() / "wishling";
  const fs::path perry = samplesDir() / "perry_gamesdk_sprites_props";
  if (!fs::is_directory(wishling) || !fs::is_directory(perry)) {
    GTEST_SKIP() << "sample exports wishling / perry_gamesdk_sprites_props not found under "
                 << samplesDir();
  }
  const LoadLimits limits;
  Diagnostics d;
  auto anim = readAnimations(readWholeFile(wishling / "animation.xml"), "animation.xml", limits, d);
  ASSERT_TRUE(anim.ok()) << anim.error().toString();
  size_t links = 0, constants = 0, points = 0;
  size_t kinds[4] = {0, 0, 0, 0};
  for (const AnimationDoc& a : anim->animations) {
    for (const AnimationSection& s : a.sections) {
      links += s.attrLinks.size();
      for (const AttrLinkDoc& l : s.attrLinks) constants += l.value ? 1 : 0;
      for (const TimedValueDoc& t : s.timedValues) {
        ++kinds[static_cast<int>(t.kind)];
        points += t.points.size();
      }
    }
  }
  EXPECT_EQ(anim->animations.size(), 18u);
  EXPECT_EQ(links, 6761u);
  EXPECT_EQ(constants, 2010u);
  EXPECT_EQ(kinds[static_cast<int>(CurveKind::Bezier)], 2608u);
  EXPECT_EQ(kinds[static_cast<int>(CurveKind::Linear)], 1512u);
  EXPECT_EQ(kinds[static_cast<int>(CurveKind::Catmull)], 18u);
  EXPECT_EQ(kinds[static_cast<int>(CurveKind::Pivot)], 613u);
  EXPECT_EQ(points, 29903u);

  auto stage = readStage(readWholeFile(perry / "stage.xml"), "stage.xml", limits, d);
  ASSERT_TRUE(stage.ok()) << stage.error().toString();
  size_t stages = 0, props = 0, skins = 0, groups = 0, nodes = 0, anchors = 0;
  for (const ClipDoc& c : stage->clips) {
    (c.kind == ClipKind::Stage ? stages : props) += 1;
    skins += c.skins.size();
    groups += c.groups.size();
    nodes += c.nodes.size();
    anchors += c.anchors.size();
    if (c.kind == ClipKind::Props) {
      EXPECT_EQ(c.plays.size(), 1u) << c.name;
    }
  }
  EXPECT_EQ(stages, 6u);
  EXPECT_EQ(props, 6u);
  EXPECT_EQ(skins, 36u);
  EXPECT_EQ(groups, 18u);
  EXPECT_EQ(nodes, 210u);
  EXPECT_EQ(anchors, 6u);
  // Clips alternate stage, props, stage, props ... as written.
  ASSERT_EQ(stage->clips.size(), 12u);
  for (size_t i = 0; i < stage->clips.size(); ++i) {
    EXPECT_EQ(stage->clips[i].kind, i % 2 == 0 ? ClipKind::Stage : ClipKind::Props) << i;
  }
  EXPECT_TRUE(d.empty()) << describe(d);
}

}  // namespace
}  // namespace hrt::xml
