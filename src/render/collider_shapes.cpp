// Shapes of a drawn frame for colliders and picking (reference §15: CalculateConvexHull). The
// outline polygons (CalculatePolygons) need a polygon union: render/outline/, outside the runtime.
#include <algorithm>
#include <cmath>

#include "hrt/render.hpp"

namespace hrt {

namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

Vec2 vertexAt(const DrawData& data, uint32_t index) {
  const VertexPosition& v = data.positions[data.indices[index]];
  return {v.x, v.y};
}

bool inTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  if (cross(a, b, c) == 0) return false;   // degenerate: covers nothing
  const double d1 = cross(a, b, p), d2 = cross(b, c, p), d3 = cross(c, a, p);
  const bool negative = d1 < 0 || d2 < 0 || d3 < 0;
  const bool positive = d1 > 0 || d2 > 0 || d3 > 0;
  return !(negative && positive);
}

}  // namespace

// Andrew's monotone chain over every vertex that a triangle uses.
void convexHull(const DrawData& data, std::vector<Vec2>& out) {
  out.clear();
  for (uint32_t i : data.indices) out.push_back({data.positions[i].x, data.positions[i].y});
  std::sort(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  out.erase(std::unique(out.begin(), out.end(), [](const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }),
            out.end());
  const size_t n = out.size();
  if (n < 3) return;
  // The hull is built after the sorted points in the same buffer, then moved to the front: a
  // caller reusing `out` allocates nothing once it has grown.
  out.reserve(2 * n + 1);
  for (int pass = 0; pass < 2; ++pass) {   // lower hull left to right, then upper right to left
    const size_t floor = out.size();
    for (size_t k = 0; k < n; ++k) {
      const Vec2 p = pass == 0 ? out[k] : out[n - 1 - k];
      while (out.size() >= floor + 2 && cross(out[out.size() - 2], out.back(), p) <= 0) out.pop_back();
      out.push_back(p);
    }
    out.pop_back();   // the last point starts the other half
  }
  out.erase(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n));
}

const DrawnItem* itemAt(const DrawData& data, double x, double y) {
  const Vec2 p{x, y};
  for (size_t k = data.items.size(); k-- > 0;) {   // front to back
    const DrawnItem& item = data.items[k];
    const size_t end = std::min<size_t>(size_t(item.firstIndex) + item.indexCount, data.indices.size());
    for (size_t i = item.firstIndex; i + 3 <= end; i += 3) {
      const auto at = [&](size_t n) { return vertexAt(data, static_cast<uint32_t>(n)); };
      if (inTriangle(p, at(i), at(i + 1), at(i + 2))) return &item;
    }
  }
  return nullptr;
}

}  // namespace hrt
