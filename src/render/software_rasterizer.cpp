// Deterministic software rasteriser for DrawData (reference-behaviour.md §8 and §11).
//
// Geometry: vertices are mapped to pixels with the caller's affine transform and snapped to a
// 1/256-pixel grid; coverage is decided with exact 64-bit integer edge functions at pixel centres
// (x + 0.5, y + 0.5) under the top-left fill rule, so two triangles sharing an edge cover each
// pixel along it exactly once. Both windings are drawn. Triangles reaching outside a guard band
// round the target are clipped to it first (in double, the same way for both triangles that share
// an edge), which keeps the integers far from overflow however far the geometry is zoomed.
//
// Shading: UV, matte UV and colour are interpolated barycentrically (affine, no perspective); the
// texture is sampled bilinearly with clamp-to-edge in premultiplied space; masked batches multiply
// by add + mult · matteAlpha, with the matte sampled at its UV clamped to the matte sprite's rect;
// blending is premultiplied (ONE, ONE_MINUS_SRC_ALPHA) and results are rounded to nearest.
//
// Everything is single-threaded and a pure function of its inputs: bit-identical on every run.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hrt/render.hpp"

// No fused multiply-adds: the same rounding of every operation whatever the target has (GCC does
// not contract in ISO C++ mode; clang would where FMA is available).
#if defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#endif

namespace hrt {

namespace {

constexpr int kSubBits = 8;                       // sub-pixel precision: 1/256 pixel
constexpr int64_t kSub = int64_t{1} << kSubBits;
constexpr int64_t kHalf = kSub / 2;
constexpr int32_t kMaxSide = 1 << 20;             // larger targets are not drawn
constexpr double kGuard = 1024.0;                 // pixels of guard band round the target

// A vertex after the view transform, with everything the fragment stage interpolates.
struct PixelVertex {
  double x, y;                     // pixels, y down
  float u, v, mu, mv, r, g, b, a;  // colour 0…1, premultiplied
};

// A texture ready for sampling.
struct Sampler {
  const uint8_t* rgba = nullptr;
  int32_t width = 0, height = 0;
  float fw = 0, fh = 0;
  explicit operator bool() const { return rgba != nullptr; }
};

Sampler samplerOf(const RasterImage* image) {
  Sampler s;
  if (image == nullptr || image->width <= 0 || image->height <= 0) return s;
  const size_t needed = static_cast<size_t>(image->width) * static_cast<size_t>(image->height) * 4;
  if (image->rgba.size() < needed) return s;
  s.rgba = image->rgba.data();
  s.width = image->width;
  s.height = image->height;
  s.fw = static_cast<float>(image->width);
  s.fh = static_cast<float>(image->height);
  return s;
}

constexpr float kInv255 = 1.0f / 255.0f;

// Texel pair and weight along one axis: coordinate x (texels, centres at i + 0.5, already minus
// 0.5) between texels i0 and i1 with weight w of i1, clamped to the edge. Out-of-range coordinates
// (and NaN) are first clamped to [−1, size], where every texel read is the edge one anyway; then x + 1
// is not negative and truncation is floor (std::floor is a library call without SSE4.1).
inline void axis(float x, float size, int32_t last, int32_t& i0, int32_t& i1, float& w) {
  x = x > -1.0f ? (x < size ? x : size) : -1.0f;
  const float t = x + 1.0f;
  const auto i = static_cast<int32_t>(t);
  w = t - static_cast<float>(i);
  i0 = std::clamp(i - 1, 0, last);
  i1 = std::min(i, last);
}

// Bilinear, clamp-to-edge, texel centres at (i + 0.5) / W. Returns premultiplied RGBA in 0…1.
inline std::array<float, 4> sampleBilinear(const Sampler& t, float u, float v) {
  int32_t ix0, ix1, iy0, iy1;
  float ax, ay;
  axis(u * t.fw - 0.5f, t.fw, t.width - 1, ix0, ix1, ax);
  axis(v * t.fh - 0.5f, t.fh, t.height - 1, iy0, iy1, ay);
  const size_t stride = static_cast<size_t>(t.width) * 4;
  const uint8_t* r0 = t.rgba + static_cast<size_t>(iy0) * stride;
  const uint8_t* r1 = t.rgba + static_cast<size_t>(iy1) * stride;
  const uint8_t* p00 = r0 + static_cast<size_t>(ix0) * 4;
  const uint8_t* p10 = r0 + static_cast<size_t>(ix1) * 4;
  const uint8_t* p01 = r1 + static_cast<size_t>(ix0) * 4;
  const uint8_t* p11 = r1 + static_cast<size_t>(ix1) * 4;
  const float w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
  std::array<float, 4> out{};
  for (size_t k = 0; k < 4; ++k) {
    out[k] = (w00 * p00[k] + w10 * p10[k] + w01 * p01[k] + w11 * p11[k]) * kInv255;
  }
  return out;
}

// Matte sampling state of one batch.
struct Matte {
  Sampler tex;
  float add = 1, mult = 0;
  float u0 = 0, u1 = 1, v0 = 0, v1 = 1;   // texel-centre clamp range
  bool active = false;                    // mult != 0
};

// Clamps [lo, hi] (a UV rect side) to texel centres: the border texels of the rect are the
// outermost ones sampled, as the reference shader's clamp to the sprite rect does.
void centreClamp(float lo, float hi, float size, float& outLo, float& outHi) {
  if (lo > hi) std::swap(lo, hi);
  const float half = 0.5f / size;
  outLo = lo + half;
  outHi = hi - half;
  if (outLo > outHi) outLo = outHi = 0.5f * (lo + hi);   // narrower than one texel
}

Matte matteOf(const RenderBatch& batch, const Sampler& matteTex) {
  Matte m;
  switch (batch.mask) {
    case MaskMode::None: return m;
    case MaskMode::Cutter: m.add = 1; m.mult = -1; break;
    case MaskMode::InverseCutter: m.add = 0; m.mult = 1; break;
  }
  m.active = true;
  m.tex = matteTex;
  if (m.tex) {
    centreClamp(batch.matteRect[0], batch.matteRect[2], m.tex.fw, m.u0, m.u1);
    centreClamp(batch.matteRect[1], batch.matteRect[3], m.tex.fh, m.v0, m.v1);
  }
  return m;
}

inline float matteFactor(const Matte& m, float mu, float mv) {
  if (!m.active) return m.add;
  float alpha = 0;   // no matte texture: nothing masks
  if (m.tex) {
    const float cu = mu == mu ? std::clamp(mu, m.u0, m.u1) : m.u0;
    const float cv = mv == mv ? std::clamp(mv, m.v0, m.v1) : m.v0;
    alpha = sampleBilinear(m.tex, cu, cv)[3];
  }
  return m.add + m.mult * alpha;
}

inline uint8_t toByte(float v) {   // 0…1 → 0…255, round to nearest (branch-free min / max)
  float s = v * 255.0f + 0.5f;
  s = 0.0f < s ? s : 0.0f;   // also NaN
  s = s < 255.0f ? s : 255.0f;
  return static_cast<uint8_t>(s);
}

// floor(a / b) and ceil(a / b) for b > 0.
inline int64_t floorDiv(int64_t a, int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }
inline int64_t ceilDiv(int64_t a, int64_t b) { return a >= 0 ? (a + b - 1) / b : -((-a) / b); }

inline int64_t snap(double v) { return static_cast<int64_t>(std::floor(v * static_cast<double>(kSub) + 0.5)); }

struct Context {
  RasterImage& target;
  Sampler tex;
  Matte matte;
};

// Rasterises one triangle whose vertices lie inside the guard band.
void rasterTriangle(const Context& ctx, const PixelVertex& p0, const PixelVertex& p1In,
                    const PixelVertex& p2In) {
  // Fixed-point positions.
  int64_t x0 = snap(p0.x), y0 = snap(p0.y);
  int64_t x1 = snap(p1In.x), y1 = snap(p1In.y);
  int64_t x2 = snap(p2In.x), y2 = snap(p2In.y);
  const PixelVertex* v1 = &p1In;
  const PixelVertex* v2 = &p2In;
  // Twice the signed area; make it positive (clockwise on screen, y down) by swapping 1 and 2.
  int64_t area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
  if (area == 0) return;
  if (area < 0) {
    std::swap(x1, x2);
    std::swap(y1, y2);
    std::swap(v1, v2);
    area = -area;
  }

  const int32_t width = ctx.target.width, height = ctx.target.height;
  // Pixel x is sampled at kSub·x + kHalf: the covered columns of [minX, maxX].
  const int64_t minX = std::min({x0, x1, x2}), maxX = std::max({x0, x1, x2});
  const int64_t minY = std::min({y0, y1, y2}), maxY = std::max({y0, y1, y2});
  const int64_t px0 = std::max<int64_t>(0, ceilDiv(minX - kHalf, kSub));
  const int64_t px1 = std::min<int64_t>(width - 1, floorDiv(maxX - kHalf, kSub));
  const int64_t py0 = std::max<int64_t>(0, ceilDiv(minY - kHalf, kSub));
  const int64_t py1 = std::min<int64_t>(height - 1, floorDiv(maxY - kHalf, kSub));
  if (px0 > px1 || py0 > py1) return;

  // Edge i goes from vertex i+1 to vertex i+2 (opposite vertex i): E_i(p) = cross(b - a, p - a),
  // positive inside. Top-left rule (y down, positive area): an edge going up (dy < 0) is a left
  // edge, a horizontal edge going right (dy == 0, dx > 0) a top edge; pixels exactly on other
  // edges belong to the neighbour. F_i = E_i − bias_i ≥ 0 ⇔ covered.
  struct Edge {
    int64_t stepX, stepY;   // change of E per pixel to the right / per row down
    int64_t rowStart;       // F at (px0, py) for the current row
    int64_t bias;           // 0 for top and left edges, else 1
  };
  const int64_t ex[3][2] = {{x1, y1}, {x2, y2}, {x0, y0}};
  const int64_t eb[3][2] = {{x2, y2}, {x0, y0}, {x1, y1}};
  Edge edges[3];
  const int64_t cx = px0 * kSub + kHalf, cy = py0 * kSub + kHalf;
  for (int i = 0; i < 3; ++i) {
    const int64_t ax = ex[i][0], ay = ex[i][1];
    const int64_t dx = eb[i][0] - ax, dy = eb[i][1] - ay;
    const bool topLeft = dy < 0 || (dy == 0 && dx > 0);
    edges[i].stepX = -dy * kSub;
    edges[i].stepY = dx * kSub;
    edges[i].bias = topLeft ? 0 : 1;
    edges[i].rowStart = dx * (cy - ay) - dy * (cx - ax) - edges[i].bias;
  }
  const double invArea = 1.0 / static_cast<double>(area);

  // Attributes are affine in the pixel position: A = A0 + (E_1 · ΔA_1 + E_2 · ΔA_2) / area, where
  // E_1 / area and E_2 / area are the barycentric weights of vertices 1 and 2 (E without the bias)
  // and ΔA_i = A(vertex i) − A0. Each row evaluates that at its first covered pixel and steps
  // along x by the constant gradient.
  enum { kU, kV, kMu, kMv, kR, kG, kB, kA, kAttributes };
  const float base[kAttributes] = {p0.u, p0.v, p0.mu, p0.mv, p0.r, p0.g, p0.b, p0.a};
  const float at1[kAttributes] = {v1->u, v1->v, v1->mu, v1->mv, v1->r, v1->g, v1->b, v1->a};
  const float at2[kAttributes] = {v2->u, v2->v, v2->mu, v2->mv, v2->r, v2->g, v2->b, v2->a};
  double delta1[kAttributes], delta2[kAttributes];
  float gradient[kAttributes];
  for (int i = 0; i < kAttributes; ++i) {
    delta1[i] = static_cast<double>(at1[i]) - base[i];
    delta2[i] = static_cast<double>(at2[i]) - base[i];
    gradient[i] = static_cast<float>((delta1[i] * static_cast<double>(edges[1].stepX) +
                                      delta2[i] * static_cast<double>(edges[2].stepX)) * invArea);
  }
  const bool constantColour = at1[kR] == base[kR] && at2[kR] == base[kR] && at1[kG] == base[kG] &&
                              at2[kG] == base[kG] && at1[kB] == base[kB] && at2[kB] == base[kB] &&
                              at1[kA] == base[kA] && at2[kA] == base[kA];
  const int attributeCount = constantColour ? (ctx.matte.active ? kMv + 1 : kV + 1) : kAttributes;

  uint8_t* const pixels = ctx.target.rgba.data();
  const size_t stride = static_cast<size_t>(width) * 4;
  const int64_t spanWidth = px1 - px0;

  for (int64_t py = py0; py <= py1; ++py) {
    // The covered span of this row: F_i(k) = F_i(0) + stepX_i · k ≥ 0 for every edge.
    int64_t kMin = 0, kMax = spanWidth;
    for (const Edge& e : edges) {
      if (e.stepX > 0) {
        kMin = std::max(kMin, ceilDiv(-e.rowStart, e.stepX));
      } else if (e.stepX < 0) {
        kMax = std::min(kMax, floorDiv(e.rowStart, -e.stepX));
      } else if (e.rowStart < 0) {
        kMax = -1;
      }
    }
    if (kMin <= kMax) {
      uint8_t* d = pixels + static_cast<size_t>(py) * stride + static_cast<size_t>(px0 + kMin) * 4;
      const auto e1 = static_cast<double>(edges[1].rowStart + edges[1].bias + edges[1].stepX * kMin);
      const auto e2 = static_cast<double>(edges[2].rowStart + edges[2].bias + edges[2].stepX * kMin);
      float start[kAttributes];
      for (int i = 0; i < kAttributes; ++i) {
        start[i] = i < attributeCount ? static_cast<float>(base[i] + (e1 * delta1[i] + e2 * delta2[i]) * invArea)
                                      : base[i];
      }
      float j = 0;   // pixels from the span's start (exact: spans are < 2^24 pixels)
      for (int64_t k = kMin; k <= kMax; ++k, j += 1.0f, d += 4) {
        const std::array<float, 4> t =
            sampleBilinear(ctx.tex, start[kU] + j * gradient[kU], start[kV] + j * gradient[kV]);
        // A fully transparent texel adds nothing and keeps dst (round trip of a byte through
        // d / 255 · 255 is exact): skip it, and the matte sample with it.
        if (t[0] == 0.0f && t[1] == 0.0f && t[2] == 0.0f && t[3] == 0.0f) continue;
        float cr = start[kR], cg = start[kG], cb = start[kB], ca = start[kA];
        if (!constantColour) {
          cr += j * gradient[kR];
          cg += j * gradient[kG];
          cb += j * gradient[kB];
          ca += j * gradient[kA];
        }
        if (ctx.matte.active) {
          const float f = matteFactor(ctx.matte, start[kMu] + j * gradient[kMu], start[kMv] + j * gradient[kMv]);
          if (f == 0.0f) continue;   // hidden: as above
          cr *= f;
          cg *= f;
          cb *= f;
          ca *= f;
        }
        const float sr = cr * t[0], sg = cg * t[1], sb = cb * t[2], sa = ca * t[3];
        const float keep = (1.0f - sa) * kInv255;
        d[0] = toByte(sr + static_cast<float>(d[0]) * keep);
        d[1] = toByte(sg + static_cast<float>(d[1]) * keep);
        d[2] = toByte(sb + static_cast<float>(d[2]) * keep);
        d[3] = toByte(sa + static_cast<float>(d[3]) * keep);
      }
    }
    for (Edge& e : edges) e.rowStart += e.stepY;
  }
}

// Clipping to the guard band (only for triangles that leave it).
struct Plane {
  int axis;       // 0: x, 1: y
  double limit;
  bool keepBelow; // keep coordinate ≤ limit (else ≥ limit)
};

inline double coord(const PixelVertex& v, int axis) { return axis == 0 ? v.x : v.y; }

inline bool inside(const PixelVertex& v, const Plane& p) {
  const double c = coord(v, p.axis);
  return p.keepBelow ? c <= p.limit : c >= p.limit;
}

// Where segment a–b meets the plane. Computed from the endpoints in a canonical order, so the two
// triangles sharing an edge get the very same point.
PixelVertex intersect(const PixelVertex& aIn, const PixelVertex& bIn, const Plane& p) {
  const bool swapEnds = aIn.x > bIn.x || (aIn.x == bIn.x && aIn.y > bIn.y);
  const PixelVertex& a = swapEnds ? bIn : aIn;
  const PixelVertex& b = swapEnds ? aIn : bIn;
  const double ca = coord(a, p.axis), cb = coord(b, p.axis);
  const double t = (p.limit - ca) / (cb - ca);
  const auto tf = static_cast<float>(t);
  PixelVertex r;
  r.x = p.axis == 0 ? p.limit : a.x + t * (b.x - a.x);
  r.y = p.axis == 1 ? p.limit : a.y + t * (b.y - a.y);
  r.u = a.u + tf * (b.u - a.u);
  r.v = a.v + tf * (b.v - a.v);
  r.mu = a.mu + tf * (b.mu - a.mu);
  r.mv = a.mv + tf * (b.mv - a.mv);
  r.r = a.r + tf * (b.r - a.r);
  r.g = a.g + tf * (b.g - a.g);
  r.b = a.b + tf * (b.b - a.b);
  r.a = a.a + tf * (b.a - a.a);
  return r;
}

void clipAndRaster(const Context& ctx, const PixelVertex& v0, const PixelVertex& v1, const PixelVertex& v2) {
  const double w = ctx.target.width, h = ctx.target.height;
  const Plane planes[4] = {{0, -kGuard, false}, {0, w + kGuard, true}, {1, -kGuard, false}, {1, h + kGuard, true}};
  // A triangle clipped by 4 planes has at most 7 vertices.
  std::array<PixelVertex, 9> bufA{}, bufB{};
  bufA[0] = v0;
  bufA[1] = v1;
  bufA[2] = v2;
  size_t count = 3;
  PixelVertex* in = bufA.data();
  PixelVertex* out = bufB.data();
  for (const Plane& plane : planes) {
    size_t n = 0;
    for (size_t i = 0; i < count; ++i) {
      const PixelVertex& a = in[i];
      const PixelVertex& b = in[(i + 1) % count];
      const bool ia = inside(a, plane), ib = inside(b, plane);
      if (ia) out[n++] = a;
      if (ia != ib) out[n++] = intersect(a, b, plane);
    }
    count = n;
    std::swap(in, out);
    if (count < 3) return;
  }
  for (size_t i = 1; i + 1 < count; ++i) rasterTriangle(ctx, in[0], in[i], in[i + 1]);
}

}  // namespace

void SoftwareRasterizer::setTexture(Index sheet, const RasterImage* image) {
  if (sheet == kNoIndex) return;
  if (sheet >= textures_.size()) {
    if (image == nullptr) return;
    textures_.resize(static_cast<size_t>(sheet) + 1, nullptr);
  }
  textures_[sheet] = image;
}

void SoftwareRasterizer::draw(const DrawData& data, const Affine& worldToPixel, RasterImage& target) const {
  if (target.width <= 0 || target.height <= 0 || target.width > kMaxSide || target.height > kMaxSide) return;
  const size_t pixelBytes = static_cast<size_t>(target.width) * static_cast<size_t>(target.height) * 4;
  if (target.rgba.size() != pixelBytes) target.rgba.resize(pixelBytes, 0);

  const double gx0 = -kGuard, gy0 = -kGuard;
  const double gx1 = target.width + kGuard, gy1 = target.height + kGuard;
  const size_t vertexCount =
      std::min({data.positions.size(), data.uvs.size(), data.colors.size(), data.matteCoords.size()});
  auto toPixel = [&](uint32_t i) {
    const VertexPosition& at = data.positions[i];
    const VertexUv& uv = data.uvs[i];
    const VertexColor& color = data.colors[i];
    const MatteCoord& matte = data.matteCoords[i];
    PixelVertex p;
    p.x = worldToPixel.a * at.x + worldToPixel.c * at.y + worldToPixel.tx;
    p.y = worldToPixel.b * at.x + worldToPixel.d * at.y + worldToPixel.ty;
    p.u = uv.u;
    p.v = uv.v;
    p.mu = matte.mu;
    p.mv = matte.mv;
    p.r = static_cast<float>(color.r) * kInv255;
    p.g = static_cast<float>(color.g) * kInv255;
    p.b = static_cast<float>(color.b) * kInv255;
    p.a = static_cast<float>(color.a) * kInv255;
    return p;
  };
  auto inBand = [&](const PixelVertex& p) { return p.x >= gx0 && p.x <= gx1 && p.y >= gy0 && p.y <= gy1; };
  auto finite = [](const PixelVertex& p) { return std::isfinite(p.x) && std::isfinite(p.y); };

  for (const RenderBatch& batch : data.batches) {
    const Sampler tex = samplerOf(batch.sheet < textures_.size() ? textures_[batch.sheet] : nullptr);
    if (!tex) continue;
    const Sampler matteTex =
        samplerOf(batch.matteSheet < textures_.size() ? textures_[batch.matteSheet] : nullptr);
    const Context ctx{target, tex, matteOf(batch, matteTex)};

    const size_t first = std::min<size_t>(batch.firstIndex, data.indices.size());
    const size_t end = std::min<size_t>(first + batch.indexCount, data.indices.size());
    for (size_t i = first; i + 3 <= end; i += 3) {
      const uint32_t i0 = data.indices[i], i1 = data.indices[i + 1], i2 = data.indices[i + 2];
      if (i0 >= vertexCount || i1 >= vertexCount || i2 >= vertexCount) continue;
      const PixelVertex p0 = toPixel(i0);
      const PixelVertex p1 = toPixel(i1);
      const PixelVertex p2 = toPixel(i2);
      if (!finite(p0) || !finite(p1) || !finite(p2)) continue;
      if (inBand(p0) && inBand(p1) && inBand(p2)) {
        rasterTriangle(ctx, p0, p1, p2);
      } else {
        clipAndRaster(ctx, p0, p1, p2);
      }
    }
  }
}

}  // namespace hrt
