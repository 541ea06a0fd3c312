// The checks `hrt validate` adds to loading: problems the loader tolerates, as the reference runtime
// does, but that break a character in a way its author wants to hear about.
#pragma once

#include "compile/project_compiler.hpp"
#include "hrt/error.hpp"
#include "model/project_data.hpp"

namespace hrt::compile {

// Values no Harmony export comes near (the samples stay within ±500): larger ones are typing or
// export errors that would overflow the float channels or fling a part out of sight.
inline constexpr double kMaxPlausibleValue = 1.0e6;

// Adds to `diagnostics`, each with file and line:
//  * one warning per animation file for attrlinks whose timedvalue no later <timedvalues> defines
//    (the channel keeps its default), with the count and the first few names;
//  * errors for bezier and linear points whose frames do not increase, and for curve values, handles
//    and constant values beyond ±kMaxPlausibleValue;
//  * the loader's warnings about sprite rects that are not four integers, raised to errors (the
//    drawing silently vanishes);
//  * a warning for each clip that shows no drawing at any frame.
// `compiled` may be null when compilation failed; the clip check is then skipped.
void checkExport(const ExportDocuments& docs, const ProjectData* compiled, Diagnostics& diagnostics);

}  // namespace hrt::compile
