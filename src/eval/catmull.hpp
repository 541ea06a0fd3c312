// Evaluating a Harmony catmull path (its segment geometry is in model/catmull_segment.hpp).
#pragma once

#include "hrt/evaluate.hpp"
#include "hrt/project.hpp"
#include <vector>

#include "model/catmull_segment.hpp"

namespace hrt::eval {

// Value of a catmull curve at `frame` (scaled to export units). `velocityFraction` is the node's
// velocity channel value at that frame, or null to use (frame − 1)/(lastLockedInTime − 1).
// `distances` (may be null) is what appendCatmullDistances gives for the curve: the walk along a segment's samples is
// then a lookup, with the same result bit for bit.
Vec3 evaluateCatmull(const Project& project, Index curve, double frame, const double* velocityFraction,
                     const double* distances = nullptr);

// Appends to `out` the cumulative arc distance after each of the kCatmullSamplesPerSegment samples
// of every segment of catmull curve `curve`, summed in the order evaluateCatmull walks them.
void appendCatmullDistances(const Project& project, Index curve, std::vector<double>& out);

}  // namespace hrt::eval
