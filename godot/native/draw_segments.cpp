#include "draw_segments.hpp"

#include <algorithm>
#include <cmath>

namespace hrtgd {
namespace {

// Least-squares affine fit of matte UVs over engine positions of vertices [first, first + n),
// solved around the centroid (3×3 normal equations reduce to 2×2 there).
void fitMatteMap(const hrt_vertex_position* pos, const hrt_matte_coord* mc, uint32_t first, uint32_t n, Segment& s) {
  double cx = 0, cy = 0, cu = 0, cv = 0;
  for (uint32_t i = first; i < first + n; ++i) {
    cx += pos[i].x;
    cy += -pos[i].y;
    cu += mc[i].mu;
    cv += mc[i].mv;
  }
  cx /= n; cy /= n; cu /= n; cv /= n;
  double sxx = 0, sxy = 0, syy = 0, sxu = 0, syu = 0, sxv = 0, syv = 0;
  for (uint32_t i = first; i < first + n; ++i) {
    const double x = pos[i].x - cx, y = -pos[i].y - cy, u = mc[i].mu - cu, w = mc[i].mv - cv;
    sxx += x * x; sxy += x * y; syy += y * y;
    sxu += x * u; syu += y * u; sxv += x * w; syv += y * w;
  }
  const double det = sxx * syy - sxy * sxy;
  double a = 0, b = 0, c = 0, d = 0;
  if (std::abs(det) > 1e-12 * std::max(1.0, sxx * syy)) {
    a = (sxu * syy - syu * sxy) / det;
    b = (syu * sxx - sxu * sxy) / det;
    c = (sxv * syy - syv * sxy) / det;
    d = (syv * sxx - sxv * sxy) / det;
  }
  s.matteMap[0] = a; s.matteMap[1] = b; s.matteMap[2] = cu - a * cx - b * cy;
  s.matteMap[3] = c; s.matteMap[4] = d; s.matteMap[5] = cv - c * cx - d * cy;
  double worst = 0;
  for (uint32_t i = first; i < first + n; ++i) {
    const double x = pos[i].x, y = -pos[i].y;
    const double du = s.matteMap[0] * x + s.matteMap[1] * y + s.matteMap[2] - mc[i].mu;
    const double dv = s.matteMap[3] * x + s.matteMap[4] * y + s.matteMap[5] - mc[i].mv;
    worst = std::max({worst, std::abs(du), std::abs(dv)});
  }
  s.matteFitError = worst;
}

}  // namespace

void splitBatches(const hrt_draw_data& data, Segments& out) {
  if (data.static_version == 0 || data.static_version != out.staticVersion) {
    out.segments.clear();
    for (uint32_t bi = 0; bi < data.batch_count; ++bi) {
      const hrt_batch& b = data.batches[bi];
      if (b.index_count == 0 || uint64_t{b.first_index} + b.index_count > data.index_count) continue;
      const uint32_t* idx = data.indices + b.first_index;
      const auto [lo, hi] = std::minmax_element(idx, idx + b.index_count);
      if (*hi >= data.vertex_count) continue;
      Segment s;
      s.sheet = b.sheet;
      s.mask = b.mask;
      s.matteSheet = b.matte_sheet;
      std::copy(b.matte_rect, b.matte_rect + 4, s.matteRect);
      s.firstVertex = *lo;
      s.vertexCount = *hi - *lo + 1;
      s.firstIndex = b.first_index;
      s.indexCount = b.index_count;
      out.segments.push_back(s);
    }
    out.staticVersion = data.static_version;
  }
  for (Segment& s : out.segments) {
    if (s.mask != HRT_MASK_NONE) fitMatteMap(data.positions, data.matte_coords, s.firstVertex, s.vertexCount, s);
  }
}

}  // namespace hrtgd
