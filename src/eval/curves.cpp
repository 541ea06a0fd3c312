// Curve views, as Toon Boom's runtime evaluates them (reference §3).
#include <cmath>

#include "eval/catmull.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {


namespace {

float lerp(float a, float b, float t) { return a + (b - a) * t; }

// de Casteljau on one coordinate of a cubic bezier.
float bezierCoord(float p0, float p1, float p2, float p3, float u) {
  const float a = lerp(p0, p1, u), b = lerp(p1, p2, u), c = lerp(p2, p3, u);
  const float d = lerp(a, b, u), e = lerp(b, c, u);
  return lerp(d, e, u);
}

// Index of the first point whose key is after `frame`, or count when none is.
template <class P>
uint32_t firstAfter(const P* pts, uint32_t count, float frame) {
  uint32_t i = 0;
  while (i < count && pts[i].x <= frame) ++i;
  return i;
}

float evaluateBezier(const BezierPoint* pts, uint32_t n, float frame) {
  if (n == 1 || frame < pts[0].x) return pts[0].y;
  if (frame > pts[n - 1].x) return pts[n - 1].y;
  const uint32_t r = firstAfter(pts, n, frame);
  if (r == n || r == 0) return pts[r == n ? n - 1 : 0].y;
  const BezierPoint& L = pts[r - 1];
  const BezierPoint& R = pts[r];
  if (L.constSeg) return L.y;
  float u;
  if (frame == L.x) {
    u = 0;
  } else if (frame == R.x) {
    u = 1;
  } else {
    // Solve X(u) = frame by bisection, single precision, as the reference does.
    float lo = 0, hi = 1;
    u = 0.5f;
    for (int it = 0; it < 52; ++it) {
      u = 0.5f * (lo + hi);
      // Once the midpoint equals an end, every later step returns the same u: stopping here gives
      // the bit-identical result of all 52 steps in about half of them.
      if (u == lo || u == hi) break;
      const float x = bezierCoord(L.x, L.rx, R.lx, R.x, u);
      if (std::fabs(x - frame) <= 5e-10f) break;
      if (x < frame) {
        lo = u;
      } else {
        hi = u;
      }
    }
  }
  return bezierCoord(L.y, L.ry, R.ly, R.y, u);
}

float evaluateLinear(const LinearPoint* pts, uint32_t n, float frame) {
  if (n == 1 || frame < pts[0].x) return pts[0].y;
  if (frame > pts[n - 1].x) return pts[n - 1].y;
  const uint32_t r = firstAfter(pts, n, frame);
  if (r == n || r == 0) return pts[r == n ? n - 1 : 0].y;
  const LinearPoint& L = pts[r - 1];
  const LinearPoint& R = pts[r];
  return L.y + (frame - L.x) / (R.x - L.x) * (R.y - L.y);
}

Vec3 evaluatePivot(const PivotPoint* pts, uint32_t n, float frame) {
  uint32_t pick = 0;
  if (frame > pts[n - 1].start) {
    pick = n - 1;
  } else if (frame >= pts[0].start) {
    for (uint32_t i = 0; i < n; ++i) {
      if (pts[i].start <= frame) pick = i;
    }
  }
  return {pts[pick].x, pts[pick].y, pts[pick].z};
}

Vec3 scaled(const Curve& c, double x, double y, double z) {
  return {x * c.scale[0], y * c.scale[1], z * c.scale[2]};
}

}  // namespace

Vec3 eval::evaluateCatmull(const Project& project, Index curve, double frame, const double* velocityFraction) {
  const Curve& c = project.curves[curve];
  const CatmullPoint* pts = project.catmullPoints.data() + c.points.first;
  const uint32_t n = c.points.count;
  if (n == 0) return {};
  const CatmullPoint& first = pts[0];
  const CatmullPoint& last = pts[n - 1];
  if (frame < first.lockedInTime) return scaled(c, first.x, first.y, first.z);
  if (frame > last.lockedInTime || n == 1) return scaled(c, last.x, last.y, last.z);
  double fraction;
  if (velocityFraction) {
    fraction = *velocityFraction;
  } else {
    fraction = last.lockedInTime > 1 ? (frame - 1) / (last.lockedInTime - 1) : 0;
  }
  const double total = last.distance;
  const double d = fraction * total;
  if (d >= total) return scaled(c, last.x, last.y, last.z);
  uint32_t j = 1;
  while (j < n - 1 && pts[j].distance <= d) ++j;
  // Walk the segment's 50 samples until the cumulative distance reaches d, then interpolate.
  const CatmullPoint& a = pts[j - 1];
  const CatmullPoint& b = pts[j];
  double prev[3] = {a.x, a.y, a.z};
  double cum = a.distance;
  double cur[3] = {prev[0], prev[1], prev[2]};
  double step = 0;
  for (int k = 1; k <= model::kCatmullSamplesPerSegment; ++k) {
    model::catmullSegmentPoint(a, b, static_cast<double>(k) / model::kCatmullSamplesPerSegment, cur);
    step = model::catmullStepLength(prev, cur);
    if (cum + step >= d || k == model::kCatmullSamplesPerSegment) break;
    cum += step;
    for (int i = 0; i < 3; ++i) prev[i] = cur[i];
  }
  const double t = (d - cum) / step;
  return scaled(c, prev[0] + t * (cur[0] - prev[0]), prev[1] + t * (cur[1] - prev[1]),
                prev[2] + t * (cur[2] - prev[2]));
}

float evaluateCurve(const Project& project, Index curve, double frame) {
  const Curve& c = project.curves[curve];
  if (c.points.count == 0) return 0;
  const auto f = static_cast<float>(frame);
  switch (c.kind) {
    case CurveKind::Bezier:
      return evaluateBezier(project.bezierPoints.data() + c.points.first, c.points.count, f);
    case CurveKind::Linear:
      return evaluateLinear(project.linearPoints.data() + c.points.first, c.points.count, f);
    case CurveKind::Catmull:
    case CurveKind::Pivot:
      return static_cast<float>(evaluateCurve3(project, curve, frame).x);
  }
  return 0;
}

Vec3 evaluateCurve3(const Project& project, Index curve, double frame, Index velocity) {
  const Curve& c = project.curves[curve];
  if (c.points.count == 0) return {};
  switch (c.kind) {
    case CurveKind::Pivot:
      return evaluatePivot(project.pivotPoints.data() + c.points.first, c.points.count,
                           static_cast<float>(frame));
    case CurveKind::Catmull: {
      if (velocity == kNoIndex) return eval::evaluateCatmull(project, curve, frame, nullptr);
      const double fraction = evaluateCurve(project, velocity, frame);
      return eval::evaluateCatmull(project, curve, frame, &fraction);
    }
    case CurveKind::Bezier:
    case CurveKind::Linear:
      return {evaluateCurve(project, curve, frame), 0, 0};
  }
  return {};
}

}  // namespace hrt
