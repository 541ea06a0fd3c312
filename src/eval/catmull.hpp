// Evaluating a Harmony catmull path (its segment geometry is in model/catmull_segment.hpp).
#pragma once

#include "hrt/evaluate.hpp"
#include "hrt/project.hpp"
#include "model/catmull_segment.hpp"

namespace hrt::eval {

// Value of a catmull curve at `frame` (scaled to export units). `velocityFraction` is the node's
// velocity channel value at that frame, or null to use (frame − 1)/(lastLockedInTime − 1).
Vec3 evaluateCatmull(const Project& project, Index curve, double frame, const double* velocityFraction);

}  // namespace hrt::eval
