// The fast bezier solve must return the reference bisection's float, bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "eval/bezier_solve.hpp"

namespace hrt::eval {
namespace {

// Segments shaped like exports' (integer keys, handles anywhere between, eased ends with handles on
// the keys, long and short spans, negative frames), frames random and on a regular grid.
TEST(EvalBezierSolve, MatchesTheReferenceBisectionBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> unit(0, 1);
  long compared = 0;
  for (int s = 0; s < 40000; ++s) {
    const float x0 = std::floor(unit(rng) * 400) - 100;
    const float span = s % 7 == 0 ? 0.25f + unit(rng) : 1 + std::floor(unit(rng) * 120);
    const float x3 = x0 + span;
    float x1 = s % 4 == 0 ? x0 : x0 + unit(rng) * span * 0.7f;
    float x2 = s % 4 == 1 ? x3 : x3 - unit(rng) * span * 0.7f;
    if (x1 > x2) std::swap(x1, x2);
    float hint = -1;
    for (int k = 0; k < 24; ++k) {
      const float frame = k < 12 ? x0 + unit(rng) * span : x0 + static_cast<float>(k - 11) * span / 13;
      if (!(frame > x0 && frame < x3)) continue;
      const float expected = bezierParameterBisect(x0, x1, x2, x3, frame);
      ASSERT_EQ(bezierParameter(x0, x1, x2, x3, frame, &hint), expected)
          << "segment " << x0 << " " << x1 << " " << x2 << " " << x3 << " frame " << frame;
      ASSERT_EQ(bezierParameter(x0, x1, x2, x3, frame, nullptr), expected);
      ++compared;
    }
  }
  EXPECT_GT(compared, 700000);
}

// Handles out of order (X not monotone) and huge values take the reference path itself.
TEST(EvalBezierSolve, UnorderedOrHugeSegmentsFallBackToTheBisection) {
  const float cases[][5] = {{0, 8, 2, 10, 5}, {0, -3, 12, 10, 4.5f}, {-1e35f, 0, 1, 1e35f, 0.5f}};
  for (const auto& c : cases) {
    EXPECT_EQ(bezierParameter(c[0], c[1], c[2], c[3], c[4], nullptr), bezierParameterBisect(c[0], c[1], c[2], c[3], c[4]));
  }
}

}  // namespace
}  // namespace hrt::eval
