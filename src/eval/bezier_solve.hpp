// Solving X(u) = frame on one bezier segment exactly as the reference does (spec §3.1: float de
// Casteljau, bisection from [0, 1]), and a faster solve that returns the same float, bit for bit.
#pragma once

namespace hrt::eval {

// de Casteljau on one coordinate of a cubic bezier, in float, as the reference computes it.
inline float bezierCoordinate(float p0, float p1, float p2, float p3, float u) {
  auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  const float a = lerp(p0, p1, u), b = lerp(p1, p2, u), c = lerp(p2, p3, u);
  const float d = lerp(a, b, u), e = lerp(b, c, u);
  return lerp(d, e, u);
}

// x0…x3: the segment's x control points (x_L, rx_L, lx_R, x_R); x0 < frame < x3.
// The reference's bisection, step by step: the definition the fast solve must reproduce.
float bezierParameterBisect(float x0, float x1, float x2, float x3, float frame);

// The same result as bezierParameterBisect. When the x control points are ordered (X is
// non-decreasing), a double-precision Newton solve finds the root, a window around it outside
// which every float comparison of the bisection is certain is derived from a proven error bound
// of float de Casteljau, the bisection jumps straight to the first level whose midpoint falls
// inside that window, and only the remaining steps evaluate X in float. `hint` (may be null) is a
// starting guess for Newton that the caller keeps between frames; it never changes the result.
float bezierParameter(float x0, float x1, float x2, float x3, float frame, float* hint);

}  // namespace hrt::eval
