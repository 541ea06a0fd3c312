// Turns one animation.xml timed value into a Curve with its points and precomputed data.
#pragma once

#include "compile/string_table.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"
#include "xml/documents.hpp"

namespace hrt::compile {

// Appends the curve and its points to `project`; returns the curve index.
Index compileCurve(const xml::TimedValueDoc& doc, StringTable& strings, ProjectData& project);

}  // namespace hrt::compile
