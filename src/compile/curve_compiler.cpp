#include "compile/curve_compiler.hpp"

#include <cmath>
#include <vector>

#include "compile/to_float.hpp"
#include "model/catmull_segment.hpp"

namespace hrt::compile {

namespace {

// Kochanek–Bartels tangents with Toon Boom's cross-weighting and end rules (reference §3.4).
void computeCatmullTangents(std::vector<CatmullPoint>& p, const std::vector<xml::CurvePointDoc>& src) {
  const size_t n = p.size();
  for (auto& pt : p) {
    for (int k = 0; k < 3; ++k) pt.inTangent[k] = pt.outTangent[k] = 0;
  }
  for (size_t i = 1; i + 1 < n; ++i) {
    double d1[3], d2[3];
    model::catmullScaledDelta(p[i - 1], p[i], d1);
    model::catmullScaledDelta(p[i], p[i + 1], d2);
    double a1 = std::sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
    double a2 = std::sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]);
    if (a1 + a2 == 0) continue;
    double t = src[i].tension, c = src[i].continuity, b = src[i].bias;
    for (int k = 0; k < 3; ++k) {
      double in = (1 - t) * ((1 - c) * (1 + b) * d1[k] * a2 + (1 + c) * (1 - b) * d2[k] * a1) / (a1 + a2);
      double out = (1 - t) * ((1 + c) * (1 + b) * d1[k] * a2 + (1 - c) * (1 - b) * d2[k] * a1) / (a1 + a2);
      p[i].inTangent[k] = in / model::kCatmullMetric[k];
      p[i].outTangent[k] = out / model::kCatmullMetric[k];
    }
  }
  if (n >= 2) {
    const double first[3] = {p[0].x, p[0].y, p[0].z};
    const double second[3] = {p[1].x, p[1].y, p[1].z};
    for (int k = 0; k < 3; ++k) {
      p[0].inTangent[k] = 0;
      p[0].outTangent[k] = 2 * (second[k] - first[k]) - p[1].inTangent[k];
    }
    const double last[3] = {p[n - 1].x, p[n - 1].y, p[n - 1].z};
    const double prev[3] = {p[n - 2].x, p[n - 2].y, p[n - 2].z};
    for (int k = 0; k < 3; ++k) {
      p[n - 1].inTangent[k] = 2 * (last[k] - prev[k]) - p[n - 2].outTangent[k];
      p[n - 1].outTangent[k] = 0;
    }
  }
  p[0].distance = 0;
  for (size_t i = 1; i < n; ++i) {
    p[i].distance = p[i - 1].distance + model::catmullSegmentLength(p[i - 1], p[i]);
  }
}

bool constantValue(const std::vector<BezierPoint>& pts) {
  for (const BezierPoint& p : pts) {
    if (p.y != pts[0].y || p.ly != pts[0].y || p.ry != pts[0].y) return false;
  }
  return true;
}
bool constantValue(const std::vector<LinearPoint>& pts) {
  for (const LinearPoint& p : pts) {
    if (p.y != pts[0].y) return false;
  }
  return true;
}
bool constantValue(const std::vector<PivotPoint>& pts) {
  for (const PivotPoint& p : pts) {
    if (p.x != pts[0].x || p.y != pts[0].y || p.z != pts[0].z) return false;
  }
  return true;
}
bool constantValue(const std::vector<CatmullPoint>&) { return false; }

}  // namespace

template <class P>
Range PointPool::add(CurveKind kind, const std::vector<P>& points, std::vector<P>& array) {
  // Every float and the zero padding take part, so equal keys mean equal values.
  const size_t count = !points.empty() && constantValue(points) ? 1 : points.size();
  key_.assign(1, static_cast<char>(kind));
  key_.append(reinterpret_cast<const char*>(points.data()), count * sizeof(P));
  auto it = ranges_.find(std::string_view(key_));
  if (it != ranges_.end()) return it->second;
  Range r{static_cast<Index>(array.size()), static_cast<uint32_t>(count)};
  array.insert(array.end(), points.begin(), points.begin() + static_cast<std::ptrdiff_t>(count));
  ranges_.emplace(key_, r);
  return r;
}

Index compileCurve(const xml::TimedValueDoc& doc, StringTable& strings, PointPool& pool, ProjectData& project) {
  Curve curve;
  curve.name = strings.add(doc.name);
  const auto count = static_cast<uint32_t>(doc.points.size());
  auto f = [](double v) { return toFloat(v); };
  switch (doc.kind) {
    case xml::CurveKind::Bezier:
    {
      curve.kind = CurveKind::Bezier;
      std::vector<BezierPoint> pts;
      pts.reserve(count);
      for (const auto& p : doc.points) {
        pts.push_back({f(p.x), f(p.y), f(p.lx), f(p.ly), f(p.rx), f(p.ry), p.constSeg ? 1u : 0u});
      }
      curve.points = pool.add(curve.kind, pts, project.bezierPoints);
      break;
    }
    case xml::CurveKind::Linear:
    {
      curve.kind = CurveKind::Linear;
      std::vector<LinearPoint> pts;
      pts.reserve(count);
      for (const auto& p : doc.points) pts.push_back({f(p.x), f(p.y)});
      curve.points = pool.add(curve.kind, pts, project.linearPoints);
      break;
    }
    case xml::CurveKind::Pivot:
    {
      curve.kind = CurveKind::Pivot;
      std::vector<PivotPoint> pts;
      pts.reserve(count);
      for (const auto& p : doc.points) pts.push_back({f(p.x), f(p.y), f(p.z), f(p.start)});
      curve.points = pool.add(curve.kind, pts, project.pivotPoints);
      break;
    }
    case xml::CurveKind::Catmull: {
      curve.kind = CurveKind::Catmull;
      curve.scale[0] = f(doc.scaleX);
      curve.scale[1] = f(doc.scaleY);
      curve.scale[2] = f(doc.scaleZ);
      std::vector<CatmullPoint> pts;
      pts.reserve(count);
      for (const auto& p : doc.points) {
        CatmullPoint c{};
        c.x = p.x;
        c.y = p.y;
        c.z = p.z;
        c.lockedInTime = p.lockedInTime;
        pts.push_back(c);
      }
      if (!pts.empty()) computeCatmullTangents(pts, doc.points);
      curve.points = pool.add(curve.kind, pts, project.catmullPoints);
      break;
    }
  }
  project.curves.push_back(curve);
  return static_cast<Index>(project.curves.size() - 1);
}

}  // namespace hrt::compile
