// Outline polygons of a drawn frame (reference §15: CalculatePolygons, which unites the skinned
// quads with Clipper at ×1024 fixed point). Not in libhrt_runtime: the union needs polyclipping,
// which the runtime does not link; libhrt_import carries it (docs/architecture.md).
#include <cmath>

#include <polyclipping/clipper.hpp>

#include "hrt/playback.hpp"
#include "hrt/render.hpp"

namespace hrt {

namespace {

constexpr double kFixedPoint = 1024.0;

Vec2 vertexAt(const DrawData& data, uint32_t index) {
  const VertexPosition& v = data.positions[data.indices[index]];
  return {v.x, v.y};
}

}  // namespace

void outlinePolygons(const DrawData& data, std::vector<std::vector<Vec2>>& out) {
  out.clear();
  ClipperLib::Paths triangles;
  triangles.reserve(data.indices.size() / 3);
  for (size_t i = 0; i + 2 < data.indices.size(); i += 3) {
    ClipperLib::Path t;
    for (size_t k = 0; k < 3; ++k) {
      const Vec2 p = vertexAt(data, static_cast<uint32_t>(i + k));
      t.emplace_back(static_cast<ClipperLib::cInt>(std::llround(p.x * kFixedPoint)),
                     static_cast<ClipperLib::cInt>(std::llround(p.y * kFixedPoint)));
    }
    if (ClipperLib::Area(t) != 0) triangles.push_back(std::move(t));
  }
  ClipperLib::Clipper clipper;
  clipper.AddPaths(triangles, ClipperLib::ptSubject, true);
  ClipperLib::Paths united;
  clipper.Execute(ClipperLib::ctUnion, united, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  for (const ClipperLib::Path& path : united) {
    std::vector<Vec2>& ring = out.emplace_back();
    for (const ClipperLib::IntPoint& p : path) ring.push_back({double(p.X) / kFixedPoint, double(p.Y) / kFixedPoint});
  }
}

void ClipInstance::outlinePolygons(std::vector<std::vector<Vec2>>& out) { hrt::outlinePolygons(drawData(), out); }

}  // namespace hrt
