// Geometry of one Harmony catmull path segment (reference §3.4): what compile precomputes
// (tangents, arc lengths) and eval walks, in one place.
#pragma once

#include "hrt/export.hpp"
#include "hrt/project.hpp"

namespace hrt::model {

// Distances and tangent weights are measured with y scaled by 0.75 and z by 2.
inline constexpr double kCatmullMetric[3] = {1.0, 0.75, 2.0};
inline constexpr int kCatmullSamplesPerSegment = 50;

inline void catmullScaledDelta(const CatmullPoint& a, const CatmullPoint& b, double out[3]) {
  out[0] = (b.x - a.x) * kCatmullMetric[0];
  out[1] = (b.y - a.y) * kCatmullMetric[1];
  out[2] = (b.z - a.z) * kCatmullMetric[2];
}

// Point of the Hermite segment from a to b at u ∈ [0, 1], raw units.
void catmullSegmentPoint(const CatmullPoint& a, const CatmullPoint& b, double u, double out[3]);

// Length of one sampling step from p to q in the scaled metric; a zero-length step counts as 1e-7.
double catmullStepLength(const double p[3], const double q[3]);

// Length of the segment from a to b, summed over 50 samples in the scaled metric.
HRT_INTERNAL_API double catmullSegmentLength(const CatmullPoint& a, const CatmullPoint& b);

}  // namespace hrt::model
