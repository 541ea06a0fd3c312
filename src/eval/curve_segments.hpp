// Where a frame falls on a curve's keys (reference §3.1, §3.2), split from the value so that curves
// with the same key timing share it: locating the frame (and solving the bezier parameter) depends
// only on the keys' x values, handles' x values and constSeg flags, the value on the y values.
#pragma once

#include <cstdint>

#include "hrt/evaluate.hpp"

namespace hrt::eval {

// Where the current frame falls on the keys of one timing group of curves (a ClipPose keeps one
// per timing group of its plan).
enum class SegmentMode : uint8_t { First, Last, Hold, Inside };
struct SegmentState {
  uint32_t right = 0;        // the segment's right key R (its left key L is right − 1)
  SegmentMode mode = SegmentMode::First;   // First/Last: y of that end; Hold: y_L; Inside: at u
  float u = 0;               // bezier parameter (Inside)
  float hint = -1;           // Newton's starting guess, kept between frames (never changes results)
};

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
