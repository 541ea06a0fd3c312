// One table of channels (reference §2): for each channel, the fields of a node's values it sets,
// its default, when it applies and how a crossfade blends it. Evaluating a node's values
// (evaluateNodeValues), folding a clip's constants into its plan (buildClipPlan), blending two
// nodes (blendNodeValues) and ClipPose::channelValue all read it: adding a channel means a row here
// and, when it reads something new, a case where the table is read.
// Drawings are not channels: a crossfade shows the first clip's while the weight is below one half
// and the second's from then on (ClipPose::evaluateBlended).
#pragma once

#include <cstdint>
#include <iterator>

#include "eval/node_channels.hpp"
#include "hrt/project.hpp"

namespace hrt::eval {

// How a crossfade blends a channel's fields.
enum class Blend : uint8_t {
  Lerp,            // a + (b − a)·w
  ShortestAngle,   // radians, the shortest way round
  AsOwners,        // fields another channel owns (XYZ's x, y, z; ScaleXY's scales): blended as those
};

// What a channel reads and when it counts.
enum class Reads : uint8_t {
  Float,           // its float value, into each of its fields
  FloatUnlessPath, // likewise, unless XYZ is a 3D path (X, Y, Z)
  FloatUnlessBoth, // likewise, unless ScaleXY is present (ScaleX, ScaleY)
  FloatIfPresent,  // likewise, only when present: it overrides its fields' own channels (ScaleXY)
  FloatIfDeform,   // likewise, only on nodes with a bone part (ChannelSet::hasDeform)
  Path,            // a 3D curve: the position (x, y, z); not a 3D curve: nothing
  PathFraction,    // the arc-length fraction of a catmull path; read by the Path row
  Pivot,           // a 3D curve: the pivot; a constant reads as 0
};

struct ChannelRule {
  Channel channel;
  Reads reads;
  double fallback;                        // its value where absent (channelDefault)
  Blend blend;
  double NodeValues::*fields[3];          // what it sets (null-terminated)
};

inline constexpr ChannelRule kChannelRules[] = {
    {Channel::X, Reads::FloatUnlessPath, 0, Blend::Lerp, {&NodeValues::x}},
    {Channel::Y, Reads::FloatUnlessPath, 0, Blend::Lerp, {&NodeValues::y}},
    {Channel::Z, Reads::FloatUnlessPath, 0, Blend::Lerp, {&NodeValues::z}},
    {Channel::XYZ, Reads::Path, 0, Blend::AsOwners, {&NodeValues::x, &NodeValues::y, &NodeValues::z}},
    {Channel::Velocity, Reads::PathFraction, 0, Blend::AsOwners, {}},
    {Channel::ScaleX, Reads::FloatUnlessBoth, 1, Blend::Lerp, {&NodeValues::scaleX}},
    {Channel::ScaleY, Reads::FloatUnlessBoth, 1, Blend::Lerp, {&NodeValues::scaleY}},
    {Channel::ScaleXY, Reads::FloatIfPresent, 1, Blend::AsOwners, {&NodeValues::scaleX, &NodeValues::scaleY}},
    {Channel::RotationZ, Reads::Float, 0, Blend::ShortestAngle, {&NodeValues::rotation}},
    {Channel::Skew, Reads::Float, 0, Blend::Lerp, {&NodeValues::skew}},
    {Channel::Pivot, Reads::Pivot, 0, Blend::Lerp, {&NodeValues::pivotX, &NodeValues::pivotY, &NodeValues::pivotZ}},
    {Channel::RestOffsetX, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::restX}},
    {Channel::RestOffsetY, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::restY}},
    {Channel::RestLength, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::restLength}},
    {Channel::RestRotation, Reads::FloatIfDeform, 0, Blend::ShortestAngle, {&NodeValues::restRotation}},
    {Channel::DeformOffsetX, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::deformX}},
    {Channel::DeformOffsetY, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::deformY}},
    {Channel::DeformLength, Reads::FloatIfDeform, 0, Blend::Lerp, {&NodeValues::deformLength}},
    {Channel::DeformRotation, Reads::FloatIfDeform, 0, Blend::ShortestAngle, {&NodeValues::deformRotation}},
    {Channel::Opacity, Reads::Float, 1, Blend::Lerp, {&NodeValues::opacity}},
};

static_assert(std::size(kChannelRules) == kChannelCount, "one rule per channel");

constexpr const ChannelRule& channelRule(Channel c) { return kChannelRules[static_cast<int>(c)]; }

// The table is in channel order, and its defaults are the public channelDefault's.
constexpr bool rulesMatchChannels() {
  for (int c = 0; c < kChannelCount; ++c) {
    const ChannelRule& r = kChannelRules[c];
    if (static_cast<int>(r.channel) != c || r.fallback != channelDefault(r.channel)) return false;
  }
  return true;
}
static_assert(rulesMatchChannels(), "kChannelRules is in Channel order with channelDefault's defaults");

// Every field of NodeValues is owned by exactly one channel that blends it (so blending visits each once).
constexpr int ownedFields() {
  int n = 0;
  for (const ChannelRule& r : kChannelRules) {
    if (r.blend == Blend::AsOwners) continue;
    for (auto f : r.fields) n += f != nullptr;
  }
  return n;
}
static_assert(ownedFields() * sizeof(double) == sizeof(NodeValues), "every value field has one owning channel");

// True when `ref` is a 3D curve (catmull path or pivot), which no float channel reads.
inline bool isCurve3(const Project& project, const ChannelRef& ref) {
  if (ref.curve == kNoIndex) return false;
  switch (project.curves[ref.curve].kind) {
    case CurveKind::Bezier:
    case CurveKind::Linear:
      return false;
    case CurveKind::Catmull:
    case CurveKind::Pivot:
      return true;
  }
  return false;   // not a CurveKind: verified models have none
}

// True when channel `c` of `s` is present and holds a 3D curve.
inline bool has3D(const Project& project, const ChannelSet& s, Channel c) {
  return s.has(c) && isCurve3(project, project.channelRefs[s.ref(c)]);
}

// Walks the rules that count for a node with channels `s`, in table order: onFloat(rule) for each
// float channel read, onPath(rule) when XYZ is a 3D path, onPivot(rule) when the pivot is a 3D
// curve. Each field of the node's values is set by at most one of them.
template <class OnFloat, class OnPath, class OnPivot>
void forEachRule(const Project& project, const ChannelSet& s, OnFloat&& onFloat, OnPath&& onPath, OnPivot&& onPivot) {
  const bool path = has3D(project, s, Channel::XYZ);
  for (const ChannelRule& r : kChannelRules) {
    switch (r.reads) {
      case Reads::Float: onFloat(r); break;
      case Reads::FloatUnlessPath: if (!path) onFloat(r); break;
      case Reads::FloatUnlessBoth: if (!s.has(Channel::ScaleXY)) onFloat(r); break;
      case Reads::FloatIfPresent: if (s.has(r.channel)) onFloat(r); break;
      case Reads::FloatIfDeform: if (s.hasDeform) onFloat(r); break;
      case Reads::Path: if (path) onPath(r); break;
      case Reads::PathFraction: break;   // read by the path
      case Reads::Pivot: if (has3D(project, s, Channel::Pivot)) onPivot(r); break;
    }
  }
}

}  // namespace hrt::eval
