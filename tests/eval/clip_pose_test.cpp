// Transforms, z, draw order, drawings, resolutions and skins of ClipPose (reference §4, §5, §7, §8).
#include <gtest/gtest.h>

#include <cmath>

#include "hrt/evaluate.hpp"
#include "support/mini_export.hpp"

namespace hrt {
namespace {

using testing::MiniExport;
using testing::TempDir;

// Skeleton S: peg P with two drawings a and b beneath it, declared a first.
MiniExport twoDrawings() {
  MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="P"/><read id="1" name="a"/><read id="2" name="b"/>
    </nodes><links><link in="S" out="0"/><link in="0" out="1"/><link in="0" out="2"/></links>
    </skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
    <drawing node="a"><drw name="s1" frame="1" repeat="2"/><drw name="s2" frame="5" repeat="2"/></drawing>
    <drawing node="b"><drw name="s3" frame="1" repeat="6"/><drw name="s4" frame="1" repeat="6"/></drawing>
    <drawing node="P"><drw name="s1" frame="1" repeat="6"/></drawing>
    </drawingAnimation></drawingAnimations>)";
  e.spriteSheets = testing::simpleSheet();
  return e;
}

std::vector<std::string> drawnNodes(const ClipPose& pose) {
  std::vector<std::string> v;
  for (const DrawItem& d : pose.draws()) v.emplace_back(pose.project().str(pose.project().nodes[d.node].name));
  return v;
}

std::string animation(const std::string& links, const std::string& values) {
  return "<animations><animation name=\"A\"><attrlinks>" + links + "</attrlinks><timedvalues>" + values +
         "</timedvalues></animation></animations>";
}

TEST(EvalClipPose, DrawingsAreHalfOpenExposuresFirstInFileOrderAndPegsNeverDraw) {
  TempDir dir;
  auto loaded = twoDrawings().load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  EXPECT_FLOAT_EQ(p.clips[0].length, 6);   // max of frame + repeat − 1
  ClipPose pose(p, 0);
  pose.evaluate(1);
  // Same z: the first node in skeleton order ends on top, i.e. is drawn last.
  EXPECT_EQ(drawnNodes(pose), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(p.str(p.sprites[pose.draws()[0].sprite].name), "s3");   // first matching drw wins
  pose.evaluate(2.99);
  EXPECT_EQ(drawnNodes(pose).size(), 2u);
  pose.evaluate(3);   // [1, 3) is over: a shows nothing in the gap
  EXPECT_EQ(drawnNodes(pose), (std::vector<std::string>{"b"}));
  pose.evaluate(5.5);
  EXPECT_EQ(p.str(p.sprites[pose.draws()[1].sprite].name), "s2");
  pose.evaluate(7);   // after the last exposure nothing is held
  EXPECT_TRUE(pose.draws().empty());
}

TEST(EvalClipPose, WorldZOrdersDrawsAndIsQuantised) {
  TempDir dir;
  MiniExport e = twoDrawings();
  e.animation = animation(
      R"(<attrlink node="a" attr="position.z" value="0.0000001"/><attrlink node="b" attr="position.z" value="-0.5"/>
         <attrlink node="P" attr="position.z" timedvalue="pz"/>)",
      R"(<linear name="pz"><pt x="1" y="0"/><pt x="3" y="2"/></linear>)");
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipPose pose(*loaded->project, 0);
  pose.evaluate(1);
  // a's z of 1e-7 rounds to 0 (quantum 1/65536); b is behind.
  EXPECT_EQ(drawnNodes(pose), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(pose.draws()[1].z, 0.0);
  EXPECT_EQ(pose.draws()[0].z, -0.5);
  pose.evaluate(2);   // P's z of 1 is added to both children
  EXPECT_EQ(pose.draws()[1].z, 1.0);
  EXPECT_EQ(pose.draws()[0].z, 0.5);
}

TEST(EvalClipPose, LocalMatrixIsPivotOffsetRotateSkewScale) {
  TempDir dir;
  MiniExport e = twoDrawings();
  e.animation = animation(
      R"(<attrlink node="P" attr="rotation.anglez" value="1.5707963267948966"/>
         <attrlink node="a" attr="skew" value="30"/><attrlink node="a" attr="scale.x" value="2"/>
         <attrlink node="a" attr="scale.xy" value="3"/><attrlink node="a" attr="offset.x" value="10"/>
         <attrlink node="a" attr="position.x" value="99"/><attrlink node="a" attr="pivot" timedvalue="pv"/>)",
      R"(<pivot name="pv"><pt x="5" y="0" z="0" start="1"/></pivot>)");
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipPose pose(*loaded->project, 0);
  pose.evaluate(1);
  const Affine& P = pose.nodes()[1].world;   // rotation in radians: a quarter turn
  EXPECT_NEAR(P.a, 0, 1e-6);
  EXPECT_NEAR(P.b, 1, 1e-6);
  // a: T(pivot + offset) · K(30°) · S(3, 3) · T(−pivot); scale.xy wins over scale.x and the first
  // X channel (offset.x) wins over position.x.
  // Channel values are single precision, as in the reference: π/2 is off by ~4e-8.
  constexpr double kFloatTolerance = 1e-6;
  const Affine& a = pose.nodes()[2].world;
  const double sn = std::sin(30 * M_PI / 180), cs = std::cos(30 * M_PI / 180);
  // Local linear part [[3, 3 sin s], [0, 3 cos s]], then P's quarter turn.
  EXPECT_NEAR(a.a, 0, kFloatTolerance);
  EXPECT_NEAR(a.b, 3, kFloatTolerance);
  EXPECT_NEAR(a.c, -3 * cs, kFloatTolerance);
  EXPECT_NEAR(a.d, 3 * sn, kFloatTolerance);
  // Local translation: (5 + 10) − 3·5 = 0 in x, 0 in y; rotated it stays 0.
  EXPECT_NEAR(a.tx, 0, kFloatTolerance);
  EXPECT_NEAR(a.ty, 0, kFloatTolerance);
}

TEST(EvalClipPose, ApplyTakesAPointThroughAMatrixWithColumnVectors) {
  const Affine quarterTurnThenMove{0, 1, -1, 0, 10, 20};   // x axis → y axis, then (10, 20)
  const Vec2 p = apply(quarterTurnThenMove, {2, 3});
  EXPECT_EQ(p.x, 10 - 3);
  EXPECT_EQ(p.y, 20 + 2);
  const Vec2 same = apply(Affine{}, {-4.5, 1e300});
  EXPECT_EQ(same.x, -4.5);
  EXPECT_EQ(same.y, 1e300);
}

TEST(EvalClipPose, TimedValuesBeforeAttrlinksAreNotBoundAndSameNamedNodesShareChannels) {
  TempDir dir;
  MiniExport e = twoDrawings();
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes>
    <peg id="0" name="P"/><read id="1" name="twin"/><read id="2" name="twin"/>
    </nodes><links><link in="S" out="0"/><link in="0" out="1"/><link in="0" out="2"/></links>
    </skeleton></skeletons>)";
  e.animation = R"(<animations><animation name="A">
    <timedvalues><linear name="early"><pt x="1" y="7"/></linear></timedvalues>
    <attrlinks><attrlink node="P" attr="position.y" timedvalue="early"/><attrlink node="twin" attr="position.x" timedvalue="tx"/></attrlinks>
    <timedvalues><linear name="tx"><pt x="1" y="4"/></linear></timedvalues>
    </animation></animations>)";
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  ClipPose pose(*loaded->project, 0);
  pose.evaluate(1);
  EXPECT_EQ(pose.nodes()[1].world.ty, 0);   // "early" came before the attrlinks
  EXPECT_EQ(pose.nodes()[2].world.tx, 4);
  EXPECT_EQ(pose.nodes()[3].world.tx, 4);   // the second "twin" animates like the first
}

// No name is the reference's default, the first sheet; a name no sheet has is an error that keeps
// the resolution in use (issue 12 #6: bad options are errors, not fallbacks).
TEST(EvalClipPose, ResolutionFallsBackToTheFirstSheetOnlyWhenNoneIsNamed) {
  TempDir dir;
  MiniExport e = twoDrawings();
  e.spriteSheets = R"(<spritesheets>
    <spritesheet name="sheet" resolution="hd" filename="sheet.png"><sprite name="s3" rect="0,0,16,8" scaleX="1"/></spritesheet>
    <spritesheet name="sheet" resolution="sd" filename="sheet.png"><sprite name="s3" rect="0,0,8,4" scaleX="2" scaleY="2"/></spritesheet>
    </spritesheets>)";
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  ClipPose pose(p, 0);
  ASSERT_TRUE(pose.setResolution("sd"));
  pose.evaluate(1);
  ASSERT_EQ(pose.draws().size(), 1u);   // a's sprites are in no resolution
  EXPECT_EQ(pose.draws()[0].matrix.a, 2);
  const Status unknown = pose.setResolution("retina");
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error().message, "no resolution named 'retina' (the export has hd, sd)");
  pose.evaluate(1);
  EXPECT_EQ(pose.draws()[0].matrix.a, 2) << "the resolution in use stays";
  ASSERT_TRUE(pose.setResolution(""));
  pose.evaluate(1);
  EXPECT_EQ(pose.draws()[0].matrix.a, 1);
}

TEST(EvalClipPose, SkinChoiceFiltersExposuresOfGroupedNodes) {
  TempDir dir;
  MiniExport e = twoDrawings();
  e.stage = R"(<stages><stage name="clip"><skin skinId="0" name="none"/><skin skinId="1" name="Red"/><skin skinId="2" name="Blue"/>
    <group groupId="1" name="Eyes"/><node name="b" groupId="1" skinId="0,1,2" drwId="2"/>
    <play name="p" skeleton="S" animation="A" drawingAnimation="D"/></stage></stages>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">
    <drawing node="b"><drw skinId="1" name="s3" frame="1" repeat="6"/><drw skinId="2" name="s4" frame="1" repeat="6"/></drawing>
    </drawingAnimation></drawingAnimations>)";
  auto loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  ClipPose pose(p, 0);
  pose.evaluate(1);   // default: every exposure takes part, the first listed wins (reference)
  EXPECT_EQ(p.str(p.sprites[pose.draws()[0].sprite].name), "s3");
  pose.setSkin(0, 2);
  pose.evaluate(1);
  EXPECT_EQ(p.str(p.sprites[pose.draws()[0].sprite].name), "s4");
  pose.setSkin(0, 0);
  pose.evaluate(1);
  EXPECT_TRUE(pose.draws().empty());
}

}  // namespace
}  // namespace hrt
