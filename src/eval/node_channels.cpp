#include "eval/node_channels.hpp"

#include <cmath>

#include "eval/catmull.hpp"
#include "hrt/evaluate.hpp"

namespace hrt::eval {

namespace {

bool isCurve3(const Project& project, const ChannelRef& ref) {
  if (ref.curve == kNoIndex) return false;
  const CurveKind k = project.curves[ref.curve].kind;
  return k == CurveKind::Catmull || k == CurveKind::Pivot;
}

}  // namespace

double channelValue(const Project& project, const ChannelSet& set, Channel channel, double frame,
                    double fallback) {
  if (!set.has(channel)) return fallback;
  const ChannelRef& ref = project.channelRefs[set.ref(channel)];
  if (ref.curve == kNoIndex) return ref.constant;
  if (isCurve3(project, ref)) return fallback;   // a 3D curve on a float channel is never read
  return evaluateCurve(project, ref.curve, frame);
}

NodeValues evaluateNodeValues(const Project& project, const ChannelSet* set, double frame) {
  NodeValues v;
  if (!set) return v;
  const ChannelSet& s = *set;
  auto value = [&](Channel c, double fallback) { return channelValue(project, s, c, frame, fallback); };

  if (s.has(Channel::XYZ) && isCurve3(project, project.channelRefs[s.ref(Channel::XYZ)])) {
    const ChannelRef& path = project.channelRefs[s.ref(Channel::XYZ)];
    // A 3D path replaces the separate position channels; its velocity gives the arc fraction.
    Vec3 p;
    if (project.curves[path.curve].kind == CurveKind::Catmull && s.has(Channel::Velocity)) {
      const double fraction = value(Channel::Velocity, 0);
      p = evaluateCatmull(project, path.curve, frame, &fraction);
    } else {
      p = evaluateCurve3(project, path.curve, frame);
    }
    v.x = p.x;
    v.y = p.y;
    v.z = p.z;
  } else {
    v.x = value(Channel::X, 0);
    v.y = value(Channel::Y, 0);
    v.z = value(Channel::Z, 0);
  }
  if (s.has(Channel::ScaleXY)) {
    v.scaleX = v.scaleY = value(Channel::ScaleXY, 1);
  } else {
    v.scaleX = value(Channel::ScaleX, 1);
    v.scaleY = value(Channel::ScaleY, 1);
  }
  v.rotation = value(Channel::RotationZ, 0);
  v.skew = value(Channel::Skew, 0);
  if (s.has(Channel::Pivot) && isCurve3(project, project.channelRefs[s.ref(Channel::Pivot)])) {
    const ChannelRef& pivot = project.channelRefs[s.ref(Channel::Pivot)];
    // Only a 3D timed value is a pivot; a constant pivot reads as 0 (reference §2).
    const Vec3 p = evaluateCurve3(project, pivot.curve, frame);
    v.pivotX = p.x;
    v.pivotY = p.y;
    v.pivotZ = p.z;
  }
  if (s.hasDeform) {
    v.restX = value(Channel::RestOffsetX, 0);
    v.restY = value(Channel::RestOffsetY, 0);
    v.restLength = value(Channel::RestLength, 0);
    v.restRotation = value(Channel::RestRotation, 0);
    v.deformX = value(Channel::DeformOffsetX, 0);
    v.deformY = value(Channel::DeformOffsetY, 0);
    v.deformLength = value(Channel::DeformLength, 0);
    v.deformRotation = value(Channel::DeformRotation, 0);
  }
  v.opacity = value(Channel::Opacity, 1);
  return v;
}

namespace {

double lerp(double a, double b, double w) { return a + (b - a) * w; }

double lerpAngle(double a, double b, double w) {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  double d = std::remainder(b - a, kTwoPi);   // in [−π, π]
  return a + d * w;
}

}  // namespace

NodeValues blendNodeValues(const NodeValues& a, const NodeValues& b, double w) {
  if (w <= 0) return a;
  if (w >= 1) return b;
  NodeValues v;
  v.x = lerp(a.x, b.x, w);
  v.y = lerp(a.y, b.y, w);
  v.z = lerp(a.z, b.z, w);
  v.scaleX = lerp(a.scaleX, b.scaleX, w);
  v.scaleY = lerp(a.scaleY, b.scaleY, w);
  v.rotation = lerpAngle(a.rotation, b.rotation, w);
  v.skew = lerp(a.skew, b.skew, w);
  v.pivotX = lerp(a.pivotX, b.pivotX, w);
  v.pivotY = lerp(a.pivotY, b.pivotY, w);
  v.pivotZ = lerp(a.pivotZ, b.pivotZ, w);
  v.restX = lerp(a.restX, b.restX, w);
  v.restY = lerp(a.restY, b.restY, w);
  v.restLength = lerp(a.restLength, b.restLength, w);
  v.restRotation = lerpAngle(a.restRotation, b.restRotation, w);
  v.deformX = lerp(a.deformX, b.deformX, w);
  v.deformY = lerp(a.deformY, b.deformY, w);
  v.deformLength = lerp(a.deformLength, b.deformLength, w);
  v.deformRotation = lerpAngle(a.deformRotation, b.deformRotation, w);
  v.opacity = lerp(a.opacity, b.opacity, w);
  return v;
}

}  // namespace hrt::eval
