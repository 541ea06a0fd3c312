// Turns one animation.xml timed value into a Curve with its points and precomputed data.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "compile/string_table.hpp"
#include "hrt/project.hpp"
#include "model/project_data.hpp"
#include "xml/documents.hpp"

namespace hrt::compile {

// Curves whose points are identical share them; a curve whose value never changes keeps one point
// (its value at every frame is then the same, exactly).
class PointPool {
 public:
  // The range of these points of `kind` in `project`, appended unless already there.
  template <class P>
  Range add(CurveKind kind, const std::vector<P>& points, std::vector<P>& array);

 private:
  std::unordered_map<std::string, Range> ranges_;
};

// Appends the curve and its points to `project`; returns the curve index.
Index compileCurve(const xml::TimedValueDoc& doc, StringTable& strings, PointPool& pool, ProjectData& project);

}  // namespace hrt::compile
