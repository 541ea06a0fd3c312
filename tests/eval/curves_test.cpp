#include <gtest/gtest.h>

#include "binary/project_image.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {
namespace {

TEST(EvalCurves, BezierClampsAndHolds) {
  ProjectData d;
  d.bezierPoints = {{1, 10, 1, 10, 1, 10, 1}, {5, 20, 5, 20, 5, 20, 0}};
  Curve c{};
  c.kind = CurveKind::Bezier;
  c.points = {0, 2};
  d.curves.push_back(c);
  const Project p = binary::packProject(d);
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 0), 10);
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 3), 10);   // constSeg holds the left key
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 5), 20);
  EXPECT_FLOAT_EQ(evaluateCurve(p, 0, 9), 20);
}

}  // namespace
}  // namespace hrt
