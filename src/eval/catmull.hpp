// The pieces of the Harmony catmull path shared by compile (tangents, arc length) and eval.
#pragma once

#include "hrt/evaluate.hpp"
#include "hrt/project.hpp"

namespace hrt::eval {

// Distances and tangent weights are measured with y scaled by 0.75 and z by 2 (reference §3.4).
inline constexpr double kCatmullMetric[3] = {1.0, 0.75, 2.0};
inline constexpr int kCatmullSamplesPerSegment = 50;

inline void catmullScaledDelta(const CatmullPoint& a, const CatmullPoint& b, double out[3]) {
  out[0] = (b.x - a.x) * kCatmullMetric[0];
  out[1] = (b.y - a.y) * kCatmullMetric[1];
  out[2] = (b.z - a.z) * kCatmullMetric[2];
}

// Point of the Hermite segment from a to b at u ∈ [0, 1], raw units.
void catmullSegmentPoint(const CatmullPoint& a, const CatmullPoint& b, double u, double out[3]);

// Length of the segment from a to b, summed over 50 samples in the scaled metric.
double catmullSegmentLength(const CatmullPoint& a, const CatmullPoint& b);

// Value of a catmull curve at `frame` (scaled to export units). `velocityFraction` is the node's
// velocity channel value at that frame, or null to use (frame − 1)/(lastLockedInTime − 1).
Vec3 evaluateCatmull(const Project& project, Index curve, double frame, const double* velocityFraction);

}  // namespace hrt::eval
