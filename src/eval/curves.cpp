// Curve views, as Toon Boom's runtime evaluates them (reference §3).
#include <cmath>

#include "eval/bezier_solve.hpp"
#include "eval/catmull.hpp"
#include "eval/curve_segments.hpp"
#include "hrt/evaluate.hpp"

namespace hrt {

namespace {

// Index of the first point whose key is after `frame`, or n when none is: the reference's scan,
// or (sorted keys) the same index found from the previous frame's segment or by bisection.
template <class P>
uint32_t firstAfter(const P* pts, uint32_t n, bool sorted, float frame, uint32_t previous) {
  if (sorted && frame == frame) {
    if (previous >= 1 && previous < n && pts[previous - 1].x <= frame && frame < pts[previous].x) return previous;
    uint32_t lo = 0, hi = n;   // first index in [lo, hi) with x > frame
    while (lo < hi) {
      const uint32_t mid = (lo + hi) / 2;
      if (pts[mid].x <= frame) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  uint32_t i = 0;
  while (i < n && pts[i].x <= frame) ++i;
  return i;
}

// The clamps and segment search shared by bezier and linear curves; false when no segment applies.
template <class P>
bool locate(const P* pts, uint32_t n, bool sorted, float frame, eval::SegmentState& s) {
  using eval::SegmentMode;
  if (frame < pts[0].x) {
    s.mode = SegmentMode::First;
    return false;
  }
  if (frame > pts[n - 1].x) {
    s.mode = SegmentMode::Last;
    return false;
  }
  const uint32_t r = firstAfter(pts, n, sorted, frame, s.right);
  if (r == n || r == 0) {
    s.mode = r == n ? SegmentMode::Last : SegmentMode::First;
    return false;
  }
  if (s.right != r) s.hint = -1;
  s.right = r;
  return true;
}

}  // namespace

namespace eval {

void locateBezier(const BezierPoint* pts, uint32_t n, bool sorted, float frame, SegmentState& s) {
  if (!locate(pts, n, sorted, frame, s)) return;
  const BezierPoint& L = pts[s.right - 1];
  const BezierPoint& R = pts[s.right];
  if (L.constSeg) {
    s.mode = SegmentMode::Hold;
    return;
  }
  s.mode = SegmentMode::Inside;
  if (frame == L.x) {
    s.u = 0;
  } else if (frame == R.x) {
    s.u = 1;
  } else {
    s.u = bezierParameter(L.x, L.rx, R.lx, R.x, frame, &s.hint);
  }
}

float bezierValue(const BezierPoint* pts, uint32_t n, const SegmentState& s) {
  switch (s.mode) {
    case SegmentMode::First: return pts[0].y;
    case SegmentMode::Last: break;
    case SegmentMode::Hold: return pts[s.right - 1].y;
    case SegmentMode::Inside: {
      const BezierPoint& L = pts[s.right - 1];
      const BezierPoint& R = pts[s.right];
      return bezierCoordinate(L.y, L.ry, R.ly, R.y, s.u);
    }
  }
  return pts[n - 1].y;
}

void locateLinear(const LinearPoint* pts, uint32_t n, bool sorted, float frame, SegmentState& s) {
  if (locate(pts, n, sorted, frame, s)) s.mode = SegmentMode::Inside;
}

float linearValue(const LinearPoint* pts, uint32_t n, const SegmentState& s, float frame) {
  switch (s.mode) {
    case SegmentMode::First: return pts[0].y;
    case SegmentMode::Last: break;
    case SegmentMode::Hold: return pts[s.right - 1].y;
    case SegmentMode::Inside: {
      const LinearPoint& L = pts[s.right - 1];
      const LinearPoint& R = pts[s.right];
      return L.y + (frame - L.x) / (R.x - L.x) * (R.y - L.y);
    }
  }
  return pts[n - 1].y;
}

}  // namespace eval

namespace {

float evaluateBezier(const BezierPoint* pts, uint32_t n, float frame) {
  if (n == 1) return pts[0].y;
  eval::SegmentState s;
  eval::locateBezier(pts, n, false, frame, s);
  return eval::bezierValue(pts, n, s);
}

float evaluateLinear(const LinearPoint* pts, uint32_t n, float frame) {
  if (n == 1) return pts[0].y;
  eval::SegmentState s;
  eval::locateLinear(pts, n, false, frame, s);
  return eval::linearValue(pts, n, s, frame);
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

void eval::appendCatmullDistances(const Project& project, Index curve, std::vector<double>& out) {
  const Curve& c = project.curves[curve];
  const CatmullPoint* pts = project.catmullPoints.data() + c.points.first;
  for (uint32_t j = 1; j < c.points.count; ++j) {
    const CatmullPoint& a = pts[j - 1];
    const CatmullPoint& b = pts[j];
    double prev[3] = {a.x, a.y, a.z};
    double cum = a.distance;
    for (int k = 1; k <= model::kCatmullSamplesPerSegment; ++k) {
      double cur[3];
      model::catmullSegmentPoint(a, b, static_cast<double>(k) / model::kCatmullSamplesPerSegment, cur);
      cum += model::catmullStepLength(prev, cur);
      out.push_back(cum);
      for (int i = 0; i < 3; ++i) prev[i] = cur[i];
    }
  }
}

Vec3 eval::evaluateCatmull(const Project& project, Index curve, double frame, const double* velocityFraction,
                           const double* distances) {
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
  constexpr int kSamples = model::kCatmullSamplesPerSegment;
  if (distances) {
    // The sample the walk below stops at, found in the sums it would make, and its two points.
    const double* after = distances + size_t{j - 1} * kSamples;
    int k = 1;
    while (k < kSamples && !(after[k - 1] >= d)) ++k;
    if (k > 1) {
      model::catmullSegmentPoint(a, b, static_cast<double>(k - 1) / kSamples, prev);
      cum = after[k - 2];
    }
    model::catmullSegmentPoint(a, b, static_cast<double>(k) / kSamples, cur);
    step = model::catmullStepLength(prev, cur);
  } else {
    for (int k = 1; k <= kSamples; ++k) {
      model::catmullSegmentPoint(a, b, static_cast<double>(k) / kSamples, cur);
      step = model::catmullStepLength(prev, cur);
      if (cum + step >= d || k == kSamples) break;
      cum += step;
      for (int i = 0; i < 3; ++i) prev[i] = cur[i];
    }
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
