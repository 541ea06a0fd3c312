#include "compile/curve_sharing.hpp"

#include <map>
#include <string>
#include <vector>

#include "compile/string_table.hpp"
#include "model/string_refs.hpp"

namespace hrt::compile {

namespace {

template <class Point>
std::string bytesOf(const std::vector<Point>& points, Range r) {
  return std::string(reinterpret_cast<const char*>(points.data() + r.first), size_t{r.count} * sizeof(Point));
}

// A curve's content: what its evaluation reads.
std::string contentOf(const ProjectData& d, const Curve& c) {
  std::string key(1, static_cast<char>(c.kind));
  key.append(reinterpret_cast<const char*>(c.scale), sizeof c.scale);
  switch (c.kind) {
    case CurveKind::Bezier: return key + bytesOf(d.bezierPoints, c.points);
    case CurveKind::Linear: return key + bytesOf(d.linearPoints, c.points);
    case CurveKind::Catmull: return key + bytesOf(d.catmullPoints, c.points);
    case CurveKind::Pivot: return key + bytesOf(d.pivotPoints, c.points);
  }
  return key;
}

}  // namespace

void shareCurvesWithoutNames(ProjectData& d) {
  const ProjectData old = d;
  std::vector<Index> newIndex(old.curves.size(), kNoIndex);
  d.curves.clear();   // the points stay: the compiler already stores equal point runs once
  for (Animation& a : d.animations) {
    std::map<std::string, Index> byContent;   // within one animation, whose curves stay one run
    const auto first = static_cast<Index>(d.curves.size());
    for (Index i = a.curves.first; i < a.curves.first + a.curves.count; ++i) {
      const auto [it, added] = byContent.emplace(contentOf(old, old.curves[i]), static_cast<Index>(d.curves.size()));
      newIndex[i] = it->second;
      if (!added) continue;
      Curve c = old.curves[i];
      c.name = {};
      d.curves.push_back(c);
    }
    a.curves = {first, static_cast<uint32_t>(d.curves.size() - first)};
  }
  for (ChannelRef& ref : d.channelRefs) {
    if (ref.curve == kNoIndex) continue;
    if (ref.curve >= newIndex.size() || newIndex[ref.curve] == kNoIndex) {   // a curve of no animation
      d = old;
      return;
    }
    ref.curve = newIndex[ref.curve];
  }
  // The string table again, without the names no one refers to now.
  d.strings.clear();
  StringTable table(d.strings);
  model::forEachStringRef(d, [&](StringRef& s) { s = s.size == 0 ? StringRef{} : table.add(old.str(s)); });
}

}  // namespace hrt::compile
