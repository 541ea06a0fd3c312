// Where a frame falls on a curve's keys (reference §3.1, §3.2), split from the value so that curves
// with the same key timing share it: locating the frame (and solving the bezier parameter) depends
// only on the keys' x values, handles' x values and constSeg flags, the value on the y values.
#pragma once

#include <cstdint>

#include "hrt/evaluate.hpp"

namespace hrt::eval {

// SegmentState is declared in hrt/evaluate.hpp (a ClipPose keeps one per timing group).

// `sorted`: the keys' x never decrease, so the segment search may start from state.right or
// bisect; otherwise it scans from the first key as the reference does. n ≥ 2.
void locateBezier(const BezierPoint* pts, uint32_t n, bool sorted, float frame, SegmentState& state);
float bezierValue(const BezierPoint* pts, uint32_t n, const SegmentState& state);
void locateLinear(const LinearPoint* pts, uint32_t n, bool sorted, float frame, SegmentState& state);
float linearValue(const LinearPoint* pts, uint32_t n, const SegmentState& state, float frame);

// True when the points' x never decrease.
template <class P>
bool keysSorted(const P* pts, uint32_t n) {
  for (uint32_t i = 1; i < n; ++i) {
    if (!(pts[i - 1].x <= pts[i].x)) return false;
  }
  return true;
}

}  // namespace hrt::eval
