#include "eval/bezier_solve.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace hrt::eval {

namespace {

// Levels the bisection may skip: every midpoint of levels 0…19 is k/2^20, exact in float, so
// 0.5f * (lo + hi) there is the exact dyadic midpoint and never equals lo or hi.
constexpr int kSkipLevels = 20;

// The reference's bisection from level `level` of [lo, hi] on, except that midpoints at or below
// `wl` (at or above `wh`) are known to give x < frame (x > frame) and are not evaluated.
float bisect(float x0, float x1, float x2, float x3, float frame, float lo, float hi, int level, double wl,
             double wh) {
  float u = 0.5f * (lo + hi);
  for (int it = level; it < 52; ++it) {
    u = 0.5f * (lo + hi);
    // Once the midpoint equals an end, every later step returns the same u: stopping here gives
    // the bit-identical result of all 52 steps.
    if (u == lo || u == hi) break;
    if (u <= wl) {
      lo = u;
      continue;
    }
    if (u >= wh) {
      hi = u;
      continue;
    }
    const float x = bezierCoordinate(x0, x1, x2, x3, u);
    if (std::fabs(x - frame) <= 5e-10f) break;
    if (x < frame) {
      lo = u;
    } else {
      hi = u;
    }
  }
  return u;
}

}  // namespace

float bezierParameterBisect(float x0, float x1, float x2, float x3, float frame) {
  return bisect(x0, x1, x2, x3, frame, 0, 1, 0, -1, 2);   // nothing known: every midpoint evaluated
}

// Why the window is safe. Each float lerp a + (b − a)·t with |a|, |b| ≤ M and t ∈ [0, 1] adds an
// error of at most (2·|b − a|·t + |a + (b − a)·t|)·2⁻²⁴ ≤ 5.1·M·2⁻²⁴, and a convex combination of
// inputs that are already off by ε is off by at most ε; three levels give ≤ 15.3·M·2⁻²⁴ < 2⁻²⁰·M,
// with M = max |x_i| (de Casteljau stays in the hull). The double polynomial below is within
// 2⁻⁴⁰·M of the exact X (a dozen roundings of terms ≤ 30·M, each 2⁻⁵³ relative). So where the
// double value is below frame − E, E = 2⁻²⁰·M + 2⁻⁴⁰·M + 1e-9, the reference's float X is below
// frame − 1e-9: it keeps the upper half and never stops early (|x − frame| > 5e-10). With X
// non-decreasing (ordered control points), that holds for every u left of a point where it holds.
float bezierParameter(float x0, float x1, float x2, float x3, float frame, float* hint) {
  if (!(x0 <= x1 && x1 <= x2 && x2 <= x3) || !(x0 < frame && frame < x3)) {
    return bezierParameterBisect(x0, x1, x2, x3, frame);
  }
  // Far beyond any frame number: the polynomial could overflow, so keep to the definition.
  if (!(std::fabs(x0) < 1e30f && std::fabs(x3) < 1e30f)) return bezierParameterBisect(x0, x1, x2, x3, frame);
  const double p0 = x0, p1 = x1, p2 = x2, p3 = x3, f = frame;
  const double c1 = 3 * (p1 - p0), c2 = 3 * (p2 - 2 * p1 + p0), c3 = p3 - 3 * p2 + 3 * p1 - p0;
  auto X = [&](double u) { return ((c3 * u + c2) * u + c1) * u + p0; };
  auto dX = [&](double u) { return (3 * c3 * u + 2 * c2) * u + c1; };
  const double m = std::max(std::fabs(p0), std::fabs(p3));   // ordered: the ends bound every |x_i|
  const double e = m * (0x1p-20 + 0x1p-40) + 1e-9;

  // Safeguarded Newton in [a, b], X(a) < f < X(b).
  double a = 0, b = 1;
  double r = hint && *hint > 0 && *hint < 1 ? *hint : (f - p0) / (p3 - p0);
  for (int k = 0; k < 12; ++k) {
    const double g = X(r) - f;
    if (g < 0) {
      a = r;
    } else if (g > 0) {
      b = r;
    } else {
      break;
    }
    const double d = dX(r);
    double next = d > 0 ? r - g / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    const double step = std::fabs(next - r);
    r = next;
    if (step < 1e-8) break;   // the window below absorbs what is left (it is checked)
  }
  if (hint) *hint = static_cast<float>(r);

  // The window (wl, wh) around r outside which every comparison is certain (checked, not assumed).
  const double slope = dX(r);
  double delta = slope > 0 ? 1.25 * e / slope + 1e-12 : 1.0 / 1024;
  double wl = 0, wh = 1;
  for (double dl = delta;; dl *= 4) {
    if (r - dl <= 0) break;
    if (X(r - dl) < f - e) {
      wl = r - dl;
      break;
    }
  }
  for (double dh = delta;; dh *= 4) {
    if (r + dh >= 1) break;
    if (X(r + dh) > f + e) {
      wh = r + dh;
      break;
    }
  }

  // Skip the levels whose midpoints all lie outside the window: the level-K interval is the
  // longest dyadic prefix shared by every level-20 cell the open window touches.
  constexpr double kCells = 0x1p20;
  const auto cellLo = static_cast<uint32_t>(std::floor(wl * kCells));
  const auto cellHi = std::max(cellLo, static_cast<uint32_t>(std::ceil(wh * kCells)) - 1u);
  const int differing = std::bit_width(cellLo ^ cellHi);
  const int level = kSkipLevels - differing;
  const uint32_t j = cellLo >> differing;
  const float lo = std::ldexp(static_cast<float>(j), -level);
  const float hi = std::ldexp(static_cast<float>(j + 1), -level);

  return bisect(x0, x1, x2, x3, frame, lo, hi, level, wl, wh);
}

}  // namespace hrt::eval
