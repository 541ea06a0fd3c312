#include "compile/curve_compiler.hpp"

#include <cmath>
#include <vector>

#include "eval/catmull.hpp"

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
    eval::catmullScaledDelta(p[i - 1], p[i], d1);
    eval::catmullScaledDelta(p[i], p[i + 1], d2);
    double a1 = std::sqrt(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
    double a2 = std::sqrt(d2[0] * d2[0] + d2[1] * d2[1] + d2[2] * d2[2]);
    if (a1 + a2 == 0) continue;
    double t = src[i].tension, c = src[i].continuity, b = src[i].bias;
    for (int k = 0; k < 3; ++k) {
      double in = (1 - t) * ((1 - c) * (1 + b) * d1[k] * a2 + (1 + c) * (1 - b) * d2[k] * a1) / (a1 + a2);
      double out = (1 - t) * ((1 + c) * (1 + b) * d1[k] * a2 + (1 - c) * (1 - b) * d2[k] * a1) / (a1 + a2);
      p[i].inTangent[k] = in / eval::kCatmullMetric[k];
      p[i].outTangent[k] = out / eval::kCatmullMetric[k];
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
    p[i].distance = p[i - 1].distance + eval::catmullSegmentLength(p[i - 1], p[i]);
  }
}

}  // namespace

Index compileCurve(const xml::TimedValueDoc& doc, StringTable& strings, ProjectData& project) {
  Curve curve;
  curve.name = strings.add(doc.name);
  const auto count = static_cast<uint32_t>(doc.points.size());
  auto f = [](double v) { return static_cast<float>(v); };
  switch (doc.kind) {
    case xml::CurveKind::Bezier:
      curve.kind = CurveKind::Bezier;
      curve.points = {static_cast<Index>(project.bezierPoints.size()), count};
      for (const auto& p : doc.points) {
        project.bezierPoints.push_back(
            {f(p.x), f(p.y), f(p.lx), f(p.ly), f(p.rx), f(p.ry), p.constSeg ? 1u : 0u});
      }
      break;
    case xml::CurveKind::Linear:
      curve.kind = CurveKind::Linear;
      curve.points = {static_cast<Index>(project.linearPoints.size()), count};
      for (const auto& p : doc.points) project.linearPoints.push_back({f(p.x), f(p.y)});
      break;
    case xml::CurveKind::Pivot:
      curve.kind = CurveKind::Pivot;
      curve.points = {static_cast<Index>(project.pivotPoints.size()), count};
      for (const auto& p : doc.points) project.pivotPoints.push_back({f(p.x), f(p.y), f(p.z), f(p.start)});
      break;
    case xml::CurveKind::Catmull: {
      curve.kind = CurveKind::Catmull;
      curve.scale[0] = doc.scaleX;
      curve.scale[1] = doc.scaleY;
      curve.scale[2] = doc.scaleZ;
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
      curve.points = {static_cast<Index>(project.catmullPoints.size()), count};
      project.catmullPoints.insert(project.catmullPoints.end(), pts.begin(), pts.end());
      break;
    }
  }
  project.curves.push_back(curve);
  return static_cast<Index>(project.curves.size() - 1);
}

}  // namespace hrt::compile
