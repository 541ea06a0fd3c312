#include "eval/node_channels.hpp"

#include <cmath>

#include "eval/catmull.hpp"
#include "eval/channel_table.hpp"
#include "hrt/evaluate.hpp"

namespace hrt::eval {

double channelValue(const Project& project, const ChannelSet& set, Channel channel, double frame,
                    double fallback) {
  if (!set.has(channel)) return fallback;
  const ChannelRef& ref = project.channelRefs[set.ref(channel)];
  if (ref.curve == kNoIndex) return ref.constant;
  if (isCurve3(project, ref)) return fallback;   // a 3D curve on a float channel is never read
  return evaluateCurve(project, ref.curve, frame);
}

namespace {

void setFields(NodeValues& v, const ChannelRule& r, const Vec3& p) {
  const double xyz[3] = {p.x, p.y, p.z};
  for (int k = 0; k < 3 && r.fields[k]; ++k) v.*r.fields[k] = xyz[k];
}

}  // namespace

NodeValues evaluateNodeValues(const Project& project, const ChannelSet* set, double frame) {
  NodeValues v;
  if (!set) return v;
  const ChannelSet& s = *set;
  auto onFloat = [&](const ChannelRule& r) {
    const double value = channelValue(project, s, r.channel, frame, r.fallback);
    for (auto field : r.fields) {
      if (field) v.*field = value;
    }
  };
  auto onPath = [&](const ChannelRule& r) {
    // A 3D path replaces the separate position channels; its velocity gives the arc fraction.
    const Index curve = project.channelRefs[s.ref(Channel::XYZ)].curve;
    if (project.curves[curve].kind == CurveKind::Catmull && s.has(Channel::Velocity)) {
      const double fraction = channelValue(project, s, Channel::Velocity, frame, channelRule(Channel::Velocity).fallback);
      setFields(v, r, evaluateCatmull(project, curve, frame, &fraction));
    } else {
      setFields(v, r, evaluateCurve3(project, curve, frame));
    }
  };
  auto onPivot = [&](const ChannelRule& r) {
    // Only a 3D timed value is a pivot; a constant pivot reads as 0 (reference §2).
    setFields(v, r, evaluateCurve3(project, project.channelRefs[s.ref(Channel::Pivot)].curve, frame));
  };
  forEachRule(project, s, onFloat, onPath, onPivot);
  return v;
}

namespace {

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
  for (const ChannelRule& r : kChannelRules) {
    for (auto field : r.fields) {
      if (!field) continue;
      switch (r.blend) {
        case Blend::Lerp:
          v.*field = a.*field + (b.*field - a.*field) * w;
          break;
        case Blend::ShortestAngle:
          v.*field = lerpAngle(a.*field, b.*field, w);
          break;
        case Blend::AsOwners:
          break;   // the owning channel's row blends it
      }
    }
  }
  return v;
}

}  // namespace hrt::eval
