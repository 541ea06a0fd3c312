// Turns one animation.xml timed value into a Curve with its points and precomputed data.
#pragma once

#include <functional>
#include <string>
#include <string_view>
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
  struct Hash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::unordered_map<std::string, Range, Hash, std::equal_to<>> ranges_;
  std::string key_;   // reused: a curve already seen costs no allocation

};

// Appends the curve and its points to `project`; returns the curve index.
Index compileCurve(const xml::TimedValueDoc& doc, StringTable& strings, PointPool& pool, ProjectData& project);

}  // namespace hrt::compile
