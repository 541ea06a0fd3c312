// The curve and exposure rules of docs/spec-index.md §3 and §7 on hand-made exports: every kind of
// timed value compiled from XML (so the precomputed data is tested too) and evaluated where the
// answer can be worked out by hand. Needs no ../shared.
#include <gtest/gtest.h>

#include <string>

#include "hrt/evaluate.hpp"
#include "support/mini_export.hpp"

namespace hrt {
namespace {

using testing::MiniExport;
using testing::TempDir;

// An export whose only animation holds `timedValues` (the body of <timedvalues>), bound to nothing.
std::shared_ptr<const Project> withCurves(const std::string& timedValues, TempDir& dir) {
  MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="r"/></nodes>)"
               R"(<links><link in="S" out="1"/></links></skeleton></skeletons>)";
  e.animation = "<animations><animation name=\"A\"><attrlinks/><timedvalues>" + timedValues +
                "</timedvalues></animation></animations>";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet">)"
                       R"(<drawing node="r"><drw name="s1" frame="1" repeat="10"/></drawing>)"
                       R"(</drawingAnimation></drawingAnimations>)";
  e.spriteSheets = testing::simpleSheet();
  Result<LoadedProject> loaded = e.load(dir);
  if (!loaded) ADD_FAILURE() << loaded.error().toString();
  return loaded ? loaded->project : nullptr;
}

Index curveNamed(const Project& p, std::string_view name) {
  for (Index i = 0; i < p.curves.size(); ++i) {
    if (p.str(p.curves[i].name) == name) return i;
  }
  ADD_FAILURE() << "no curve " << name;
  return 0;
}

TEST(CurveRules, BezierClampsOutsideItsKeysAndMeetsThemExactly) {
  TempDir dir;
  // Handles a third of the way along the chord: the curve is the straight line y = x − 1.
  auto p = withCurves(R"(<bezier name="b"><pt x="1" y="0" lx="1" ly="0" rx="2" ry="1"/>)"
                      R"(<pt x="4" y="3" lx="3" ly="2" rx="4" ry="3"/></bezier>)",
                      dir);
  ASSERT_TRUE(p);
  const Index b = curveNamed(*p, "b");
  EXPECT_FLOAT_EQ(evaluateCurve(*p, b, -5), 0);    // before the first key: its value
  EXPECT_FLOAT_EQ(evaluateCurve(*p, b, 1), 0);
  EXPECT_NEAR(evaluateCurve(*p, b, 2.5), 1.5, 1e-5);
  EXPECT_NEAR(evaluateCurve(*p, b, 3.25), 2.25, 1e-5);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, b, 4), 3);     // on the last key
  EXPECT_FLOAT_EQ(evaluateCurve(*p, b, 400), 3);   // after it
}

TEST(CurveRules, BezierEasesThroughTheLeftKeysRightHandleAndTheRightKeysLeftHandle) {
  TempDir dir;
  // Flat handles at both ends (an ease in and out): symmetric, so the middle frame gives the middle
  // value; the left key's *left* handle and the right key's *right* handle must play no part.
  auto p = withCurves(R"(<bezier name="e"><pt x="1" y="0" lx="-50" ly="99" rx="1" ry="0"/>)"
                      R"(<pt x="3" y="10" lx="3" ly="10" rx="60" ry="-99"/></bezier>)",
                      dir);
  ASSERT_TRUE(p);
  const Index e = curveNamed(*p, "e");
  EXPECT_NEAR(evaluateCurve(*p, e, 2), 5, 1e-4);
  // X(u) = 1 + 2(3u² − 2u³) and Y(u) = 10(3u² − 2u³): Y = 5(X − 1) at every u, a straight line.
  EXPECT_NEAR(evaluateCurve(*p, e, 1.5), 2.5, 1e-4);
  EXPECT_NEAR(evaluateCurve(*p, e, 2.8), 9, 1e-4);
}

TEST(CurveRules, ConstSegHoldsTheLeftKeyOnlyWhenExactlyTrue) {
  TempDir dir;
  auto p = withCurves(R"(<bezier name="held"><pt x="1" y="7" lx="1" ly="7" rx="2" ry="7" constSeg="true"/>)"
                      R"(<pt x="4" y="1" lx="3" ly="1" rx="4" ry="1"/></bezier>)"
                      R"(<bezier name="notHeld"><pt x="1" y="7" lx="1" ly="7" rx="2" ry="5" constSeg="TRUE"/>)"
                      R"(<pt x="4" y="1" lx="3" ly="3" rx="4" ry="1"/></bezier>)",
                      dir);
  ASSERT_TRUE(p);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, curveNamed(*p, "held"), 3.9), 7);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, curveNamed(*p, "held"), 4), 1);
  EXPECT_NEAR(evaluateCurve(*p, curveNamed(*p, "notHeld"), 2.5), 4, 1e-4);
}

TEST(CurveRules, LinearInterpolatesBetweenItsPointsInFileOrder) {
  TempDir dir;
  auto p = withCurves(R"(<linear name="l"><pt x="1" y="0"/><pt x="3" y="10"/><pt x="7" y="-10"/></linear>)"
                      R"(<linear name="one"><pt x="5" y="42"/></linear>)",
                      dir);
  ASSERT_TRUE(p);
  const Index l = curveNamed(*p, "l");
  EXPECT_FLOAT_EQ(evaluateCurve(*p, l, 0), 0);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, l, 2), 5);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, l, 3), 10);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, l, 6), -5);
  EXPECT_FLOAT_EQ(evaluateCurve(*p, l, 8), -10);
  for (double f : {-1.0, 5.0, 99.0}) EXPECT_FLOAT_EQ(evaluateCurve(*p, curveNamed(*p, "one"), f), 42);
}

TEST(CurveRules, PivotIsAStepFunctionOfItsStarts) {
  TempDir dir;
  auto p = withCurves(R"(<pivot name="pv"><pt x="1" y="2" z="3" start="5"/><pt x="4" y="5" z="6" start="10"/>)"
                      R"(<pt x="7" y="8" z="9" start="20"/></pivot>)",
                      dir);
  ASSERT_TRUE(p);
  const Index pv = curveNamed(*p, "pv");
  auto x = [&](double f) { return evaluateCurve3(*p, pv, f).x; };
  EXPECT_DOUBLE_EQ(x(1), 1);     // before the first start: the first point
  EXPECT_DOUBLE_EQ(x(5), 1);
  EXPECT_DOUBLE_EQ(x(9.99), 1);
  EXPECT_DOUBLE_EQ(x(10), 4);    // no interpolation
  EXPECT_DOUBLE_EQ(x(19), 4);
  EXPECT_DOUBLE_EQ(x(20), 7);
  EXPECT_DOUBLE_EQ(x(1000), 7);
  EXPECT_DOUBLE_EQ(evaluateCurve3(*p, pv, 12).z, 6);
}

TEST(CurveRules, CatmullMovesAtConstantSpeedAlongItsArcAndScalesAfterwards) {
  TempDir dir;
  // A two-point path is a straight line; without velocity the fraction of its length is
  // (frame − 1) / (last lockedInTime − 1), and scaleX/Y/Z apply to the result.
  auto p = withCurves(R"(<catmull name="c" scaleX="2" scaleY="3" scaleZ="1">)"
                      R"(<pt x="0" y="0" z="0" lockedInTime="1"/><pt x="10" y="20" z="0" lockedInTime="11"/></catmull>)"
                      R"(<bezier name="v"><pt x="1" y="0.25" lx="1" ly="0.25" rx="1" ry="0.25"/></bezier>)",
                      dir);
  ASSERT_TRUE(p);
  const Index c = curveNamed(*p, "c");
  const Vec3 start = evaluateCurve3(*p, c, 0.5), middle = evaluateCurve3(*p, c, 6), end = evaluateCurve3(*p, c, 50);
  EXPECT_NEAR(start.x, 0, 1e-5);
  EXPECT_NEAR(middle.x, 10, 1e-3);   // half of 10, times scaleX 2
  EXPECT_NEAR(middle.y, 30, 1e-3);   // half of 20, times scaleY 3
  EXPECT_NEAR(end.x, 20, 1e-5);
  EXPECT_NEAR(end.y, 60, 1e-5);
  // With a velocity curve the fraction is its value: a constant quarter of the way.
  const Vec3 quarter = evaluateCurve3(*p, c, 9, curveNamed(*p, "v"));
  EXPECT_NEAR(quarter.x, 5, 1e-3);
  EXPECT_NEAR(quarter.y, 15, 1e-3);
}

TEST(ExposureRules, HalfOpenIntervalsFirstMatchInFileOrderAndGapsDrawNothing) {
  TempDir dir;
  MiniExport e;
  e.skeleton = R"(<skeletons><skeleton name="S"><nodes><read id="1" name="r"/></nodes>)"
               R"(<links><link in="S" out="1"/></links></skeleton></skeletons>)";
  e.drawingAnimation = R"(<drawingAnimations><drawingAnimation name="D" spritesheet="sheet"><drawing node="r">)"
                       R"(<drw name="s1" frame="1" repeat="2"/><drw name="s2" frame="5"/>)"
                       R"(<drw name="s3" frame="2" repeat="10"/><drw name="s4" frame="20" repeat="3"/>)"
                       R"(</drawing></drawingAnimation></drawingAnimations>)";
  e.spriteSheets = testing::simpleSheet();
  Result<LoadedProject> loaded = e.load(dir);
  ASSERT_TRUE(loaded) << loaded.error().toString();
  const Project& p = *loaded->project;
  EXPECT_FLOAT_EQ(p.clips[0].length, 22);   // max of frame + repeat − 1
  ClipPose pose(p, 0);
  auto shown = [&](double frame) -> std::string {
    pose.evaluate(frame);
    return pose.draws().empty() ? "-" : std::string(p.str(p.sprites[pose.draws()[0].sprite].name));
  };
  EXPECT_EQ(shown(0.5), "-");   // before the first exposure
  EXPECT_EQ(shown(1), "s1");
  EXPECT_EQ(shown(2.9), "s1");  // s1 [1, 3) comes before s3 [2, 12) in the file
  EXPECT_EQ(shown(3), "s3");
  EXPECT_EQ(shown(5), "s2");    // repeat defaults to 1: [5, 6), and s2 is before s3
  EXPECT_EQ(shown(6), "s3");
  EXPECT_EQ(shown(12), "-");    // a gap: nothing, the last drawing is not held
  EXPECT_EQ(shown(22.5), "s4");
  EXPECT_EQ(shown(23), "-");
}

}  // namespace
}  // namespace hrt
