#include <gtest/gtest.h>

#include "hrt/evaluate.hpp"

namespace hrt {
namespace {

TEST(EvalCurves, BezierClampsAndHolds) {
  Project p;
  p.bezierPoints = {{1, 10, 1, 10, 1, 10, 1}, {5, 20, 5, 20, 5, 20, 0}};
  p.curves.push_back(Curve{{}, CurveKind::Bezier, {}, {0, 2}, {1, 1, 1}});
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 0), 10);
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 3), 10);   // constSeg holds the left key
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 5), 20);
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 9), 20);
}

}  // namespace
}  // namespace hrt
