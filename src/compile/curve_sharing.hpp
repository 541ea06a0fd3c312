// What a compiled file leaves out by default (ConvertOptions::keepCurveNames): the timed values'
// names, which nothing reads once attrlinks are bound, and so the copies of one curve. Harmony
// writes a timed value per channel, and most hold the same keys (a constant 0, a 1): the demo's
// 415 curves are 102 distinct ones, wishling's 4,751 are 2,493.
#pragma once

#include "model/project_data.hpp"

namespace hrt::compile {

// Gives every curve an empty name and makes the channels of each animation that use equal curves
// (same kind, catmull scale and points, byte for byte) use one of them; the curves no channel uses
// any more go, and the string table keeps only the strings still named. Evaluation
// is unchanged bit for bit: a channel reads the same points as before.
void shareCurvesWithoutNames(ProjectData& data);

}  // namespace hrt::compile
