// Tree building from skeleton.xml (reference §6).
#include <gtest/gtest.h>

#include "support/mini_export.hpp"

namespace hrt {
namespace {

using testing::MiniExport;
using testing::TempDir;

std::vector<std::string> nodeNames(const Project& p) {
  std::vector<std::string> names;
  for (const SkeletonNode& n : p.nodes) names.emplace_back(p.str(n.name));
  return names;
}

MiniExport withSkeleton(const std::string& skeleton) {
  MiniExport e;
  e.skeleton = skeleton;
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"/></drawingAnimations>)";
  e.spriteSheets = testing::simpleSheet();
  return e;
}

TEST(CompileSkeleton, LinkOrderMakesTheTreeAndTheSkeletonNameBecomesAPeg) {
  TempDir dir;
  auto loaded = withSkeleton(R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="root"/><read id="1" name="a"/><read id="2" name="b"/><peg id="3" name="loose"/>
    </nodes><links>
    <link in="S" out="0"/><link in="0" out="2"/><link in="0" out="1"/>
    </links></skeleton></skeletons>)").load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  // Declared roots keep declaration order (loose), the created peg "S" comes last, and the
  // children of root follow link order (b before a).
  EXPECT_EQ(nodeNames(p), (std::vector<std::string>{"loose", "S", "root", "b", "a"}));
  EXPECT_EQ(p.nodes[3].parent, 2u);
  EXPECT_EQ(p.nodes[2].parent, 1u);
  EXPECT_EQ(p.nodes[1].parent, kNoIndex);
  EXPECT_EQ(p.nodes[1].declared, 0);
}

TEST(CompileSkeleton, MatteSubtreeFollowsItsEffectAndHangsOffTheEffectsParent) {
  TempDir dir;
  auto loaded = withSkeleton(R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="top"/><cutter id="1" name="cut"/><read id="2" name="content"/>
    <matte id="3" name="m"/><read id="4" name="matteDrawing"/>
    </nodes><links>
    <link in="S" out="0"/><link in="0" out="1"/><link in="1" out="2"/><link in="1" out="3"/><link in="3" out="4"/>
    </links></skeleton></skeletons>)").load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  EXPECT_EQ(nodeNames(p), (std::vector<std::string>{"S", "top", "cut", "m", "matteDrawing", "content"}));
  const Index top = 1, cut = 2, matte = 3;
  EXPECT_EQ(p.nodes[cut].matte, matte);
  EXPECT_EQ(p.nodes[matte].parent, top);   // the cutter's parent, not the cutter
  EXPECT_EQ(p.nodes[matte].inMatte, 1);
  EXPECT_EQ(p.nodes[4].inMatte, 1);
  EXPECT_EQ(p.nodes[4].effectOwner, cut);
  EXPECT_EQ(p.nodes[5].parent, cut);
  EXPECT_EQ(p.nodes[5].inMatte, 0);
}

TEST(CompileSkeleton, CyclicLinkIsAnErrorWithFileAndLine) {
  TempDir dir;
  auto loaded = withSkeleton("<skeletons><skeleton name=\"S\"><nodes>\n<peg id=\"0\" name=\"a\"/>\n"
                             "<peg id=\"1\" name=\"b\"/>\n</nodes><links>\n<link in=\"0\" out=\"1\"/>\n"
                             "<link in=\"1\" out=\"0\"/>\n</links></skeleton></skeletons>")
                    .load(dir);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "skeleton.xml");
  EXPECT_EQ(loaded.error().where.line, 6u);
  EXPECT_NE(loaded.error().message.find("cyclic"), std::string::npos) << loaded.error().message;
}

TEST(CompileSkeleton, UnknownTagsAndUndeclaredIdsWarnAndBecomePegs) {
  TempDir dir;
  auto loaded = withSkeleton(R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="a"/><kinematic id="7" name="k"/><peg id="0" name="dup"/>
    </nodes><links><link in="S" out="0"/><link in="0" out="7"/></links></skeleton></skeletons>)").load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  EXPECT_EQ(nodeNames(p), (std::vector<std::string>{"S", "a", "7"}));
  std::string all;
  for (const auto& d : loaded->diagnostics) all += d.toString() + "\n";
  EXPECT_NE(all.find("kinematic"), std::string::npos) << all;
  EXPECT_NE(all.find("duplicate node id '0'"), std::string::npos) << all;
  EXPECT_NE(all.find("undeclared node '7'"), std::string::npos) << all;
}

// Harmony links roots to "Top" (the scene's top group) whatever the skeleton is called, as nearly
// every real export does: that is the root, not a lost node, and says nothing. Other undeclared
// link sources still warn.
TEST(CompileSkeleton, LinksFromTopAreTheRootAndSayNothing) {
  TempDir dir;
  auto loaded = withSkeleton(R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="a"/><peg id="1" name="b"/><peg id="2" name="c"/>
    </nodes><links><link in="Top" out="0"/><link in="Top" out="1"/><link in="Lost" out="2"/></links></skeleton></skeletons>)")
                    .load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  std::string all;
  for (const auto& d : loaded->diagnostics) all += d.toString() + "\n";
  EXPECT_EQ(all.find("'Top'"), std::string::npos) << all;
  EXPECT_NE(all.find("link names undeclared node 'Lost': it becomes a peg"), std::string::npos) << all;
}

TEST(CompileSkeleton, DanglingPlayNamesAreErrors) {
  TempDir dir;
  MiniExport e = withSkeleton(R"(<skeletons><skeleton name="S"><nodes><peg id="0" name="a"/></nodes><links/></skeleton></skeletons>)");
  e.stage = "<stages>\n<stage name=\"c\">\n<play skeleton=\"Nope\" animation=\"A\" drawingAnimation=\"D\"/>\n</stage></stages>";
  auto loaded = e.load(dir);
  ASSERT_FALSE(loaded);
  EXPECT_EQ(loaded.error().where.file, "stage.xml");
  EXPECT_EQ(loaded.error().where.line, 3u);
  EXPECT_NE(loaded.error().message.find("skeleton 'Nope'"), std::string::npos);
}

}  // namespace
}  // namespace hrt
