// compile::shareCurvesWithoutNames: a compiled file's curves without names, equal ones shared.
#include "compile/curve_sharing.hpp"

#include <gtest/gtest.h>

#include "compile/string_table.hpp"

namespace hrt::compile {
namespace {

// One animation of four curves: two equal linear ones, one that differs in a point, one catmull
// whose scale sets it apart from an otherwise equal one.
ProjectData fourCurves() {
  ProjectData d;
  StringTable strings(d.strings);
  d.animations.push_back({strings.add("Walk"), {0, 5}});
  d.linearPoints = {{1, 0}, {1, 0}, {1, 2}};
  d.catmullPoints.resize(2);
  d.curves.push_back({strings.add("ATV-1"), {0, 1}, CurveKind::Linear});
  d.curves.push_back({strings.add("ATV-2"), {1, 1}, CurveKind::Linear});
  d.curves.push_back({strings.add("ATV-3"), {2, 1}, CurveKind::Linear});
  d.curves.push_back({strings.add("ATV-4"), {0, 1}, CurveKind::Catmull});
  d.curves.push_back({strings.add("ATV-5"), {1, 1}, CurveKind::Catmull});
  d.curves[4].scale[0] = 2;
  d.channelRefs = {{0, 0}, {1, 0}, {2, 0}, {kNoIndex, 7}, {3, 0}, {4, 0}};
  d.clips.push_back(Clip{});
  d.clips[0].name = strings.add("Hop_Walk");
  return d;
}

TEST(CompileCurveSharing, EqualCurvesOfAnAnimationBecomeOne) {
  ProjectData d = fourCurves();
  shareCurvesWithoutNames(d);
  ASSERT_EQ(d.curves.size(), 4u);   // the two equal linear curves are one
  EXPECT_EQ(d.animations[0].curves.first, 0u);
  EXPECT_EQ(d.animations[0].curves.count, 4u);
  EXPECT_EQ(d.linearPoints.size(), 3u);   // points stay where they are
  EXPECT_EQ(d.channelRefs[0].curve, d.channelRefs[1].curve);
  EXPECT_NE(d.channelRefs[0].curve, d.channelRefs[2].curve);
  EXPECT_EQ(d.channelRefs[3].curve, kNoIndex);
  EXPECT_EQ(d.channelRefs[3].constant, 7);
  EXPECT_NE(d.channelRefs[4].curve, d.channelRefs[5].curve);   // the scale differs
  EXPECT_EQ(d.linearPoints[d.curves[d.channelRefs[2].curve].points.first].y, 2);
  for (const Curve& c : d.curves) EXPECT_EQ(c.name.size, 0u);
  EXPECT_EQ(d.strings, "Hop_WalkWalk");   // in forEachStringRef's order: clips first
  EXPECT_EQ(d.str(d.clips[0].name), "Hop_Walk");
  EXPECT_EQ(d.str(d.animations[0].name), "Walk");
}

TEST(CompileCurveSharing, CurvesAreSharedWithinAnAnimationOnly) {
  ProjectData d = fourCurves();
  d.animations[0].curves = {0, 1};
  d.animations.push_back({d.animations[0].name, {1, 4}});   // ATV-2 equals ATV-1, in another animation
  shareCurvesWithoutNames(d);
  ASSERT_EQ(d.curves.size(), 5u);
  EXPECT_NE(d.channelRefs[0].curve, d.channelRefs[1].curve);
  EXPECT_EQ(d.animations[1].curves.first, 1u);
}

TEST(CompileCurveSharing, ACurveOfNoAnimationLeavesTheProjectAsItIs) {
  ProjectData d = fourCurves();
  d.animations[0].curves = {0, 4};   // ATV-5 belongs to no animation, yet a channel uses it
  const std::string strings = d.strings;
  shareCurvesWithoutNames(d);
  EXPECT_EQ(d.curves.size(), 5u);
  EXPECT_EQ(d.strings, strings);
}

}  // namespace
}  // namespace hrt::compile
