// Channel values of one node at one frame, with the reference's defaults and precedence (§2).
#pragma once

#include "hrt/project.hpp"

namespace hrt::eval {

struct NodeValues {
  double x = 0, y = 0, z = 0;
  double scaleX = 1, scaleY = 1;
  double rotation = 0;   // radians
  double skew = 0;       // degrees
  double pivotX = 0, pivotY = 0, pivotZ = 0;
  double restX = 0, restY = 0, restLength = 0, restRotation = 0;
  double deformX = 0, deformY = 0, deformLength = 0, deformRotation = 0;
  double opacity = 1;
};

// `set` may be null (a node no attrlink names: every value is its default).
NodeValues evaluateNodeValues(const Project& project, const ChannelSet* set, double frame);

// Crossfade of two nodes' values: linear by `weight` (0: a, 1: b), angles in radians the shortest
// way round (as the reference's experimental blending did, §15).
NodeValues blendNodeValues(const NodeValues& a, const NodeValues& b, double weight);

// One float channel's value (constant or curve), or `fallback` when absent.
double channelValue(const Project& project, const ChannelSet& set, Channel channel, double frame,
                    double fallback);

}  // namespace hrt::eval
