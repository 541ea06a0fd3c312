#include <algorithm>

#include "hrt/render.hpp"

namespace hrt {

void Bounds::add(const Bounds& b) {
  if (b.empty()) return;
  if (empty()) {
    *this = b;
    return;
  }
  x0 = std::min(x0, b.x0);
  y0 = std::min(y0, b.y0);
  x1 = std::max(x1, b.x1);
  y1 = std::max(y1, b.y1);
}

Bounds boundsOf(const DrawData& data) {
  Bounds b;
  for (const VertexPosition& v : data.positions) b.add(Bounds{v.x, v.y, v.x, v.y});
  return b;
}

}  // namespace hrt
