#include "model/catmull_segment.hpp"

#include <cmath>

namespace hrt::model {

void catmullSegmentPoint(const CatmullPoint& a, const CatmullPoint& b, double u, double out[3]) {
  const double pa[3] = {a.x, a.y, a.z};
  const double pb[3] = {b.x, b.y, b.z};
  const double u2 = u * u, u3 = u2 * u;
  for (int k = 0; k < 3; ++k) {
    const double d1 = a.outTangent[k], d2 = b.inTangent[k];
    out[k] = (2 * pa[k] - 2 * pb[k] + d1 + d2) * u3 + (-3 * pa[k] + 3 * pb[k] - 2 * d1 - d2) * u2 +
             d1 * u + pa[k];
  }
}

double catmullStepLength(const double p[3], const double q[3]) {
  double len = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = (q[k] - p[k]) * kCatmullMetric[k];
    len += d * d;
  }
  len = std::sqrt(len);
  return len == 0 ? 1e-7 : len;
}

double catmullSegmentLength(const CatmullPoint& a, const CatmullPoint& b) {
  double prev[3] = {a.x, a.y, a.z};
  double total = 0;
  for (int k = 1; k <= kCatmullSamplesPerSegment; ++k) {
    double cur[3];
    catmullSegmentPoint(a, b, static_cast<double>(k) / kCatmullSamplesPerSegment, cur);
    total += catmullStepLength(prev, cur);
    for (int i = 0; i < 3; ++i) prev[i] = cur[i];
  }
  return total;
}

}  // namespace hrt::model
