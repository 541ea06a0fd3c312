// A draw-data vertex with its three streams side by side, for tests that read or write whole
// vertices (DrawData keeps positions, colours, UVs and matte coordinates apart).
#pragma once

#include <cstddef>
#include <vector>

#include "hrt/render.hpp"

namespace hrt::test {

struct Vertex {
  float x = 0, y = 0, u = 0, v = 0, mu = 0, mv = 0;
  uint8_t r = 0, g = 0, b = 0, a = 0;
};

inline Vertex vertexAt(const DrawData& d, size_t i) {
  const VertexPosition& p = d.positions[i];
  const VertexUv& t = d.uvs[i];
  const VertexColor& c = d.colors[i];
  const MatteCoord& m = d.matteCoords[i];
  return {p.x, p.y, t.u, t.v, m.mu, m.mv, c.r, c.g, c.b, c.a};
}

inline std::vector<Vertex> verticesOf(const DrawData& d) {
  std::vector<Vertex> out(d.positions.size());
  for (size_t i = 0; i < out.size(); ++i) out[i] = vertexAt(d, i);
  return out;
}

inline void pushVertex(DrawData& d, const Vertex& v) {
  d.positions.push_back({v.x, v.y});
  d.uvs.push_back({v.u, v.v});
  d.colors.push_back({v.r, v.g, v.b, v.a});
  d.matteCoords.push_back({v.mu, v.mv});
}

inline void setVertices(DrawData& d, const std::vector<Vertex>& vs) {
  d.positions.clear();
  d.uvs.clear();
  d.colors.clear();
  d.matteCoords.clear();
  for (const Vertex& v : vs) pushVertex(d, v);
}

}  // namespace hrt::test
