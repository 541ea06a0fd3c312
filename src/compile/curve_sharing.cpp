#include "compile/curve_sharing.hpp"

#include <map>
#include <string>
#include <string_view>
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
  // Where each curve goes (the first equal curve of its animation), before anything changes. The
  // points stay: the compiler already stores equal point runs once.
  std::vector<Index> newIndex(d.curves.size(), kNoIndex);
  std::vector<Curve> curves;
  std::vector<Range> runs;   // per animation, whose curves stay one run
  for (const Animation& a : d.animations) {
    std::map<std::string, Index> byContent;
    const auto first = static_cast<Index>(curves.size());
    for (Index i = a.curves.first; i < a.curves.first + a.curves.count; ++i) {
      const auto [it, added] = byContent.emplace(contentOf(d, d.curves[i]), static_cast<Index>(curves.size()));
      newIndex[i] = it->second;
      if (!added) continue;
      curves.push_back(d.curves[i]);
      curves.back().name = {};
    }
    runs.push_back({first, static_cast<uint32_t>(curves.size() - first)});
  }
  for (const ChannelRef& ref : d.channelRefs) {   // a curve of no animation: leave the project as it is
    if (ref.curve != kNoIndex && (ref.curve >= newIndex.size() || newIndex[ref.curve] == kNoIndex)) return;
  }
  d.curves = std::move(curves);
  for (size_t a = 0; a < d.animations.size(); ++a) d.animations[a].curves = runs[a];
  for (ChannelRef& ref : d.channelRefs) {
    if (ref.curve != kNoIndex) ref.curve = newIndex[ref.curve];
  }
  // The string table again, without the names no one refers to now.
  const std::string old = std::move(d.strings);
  d.strings.clear();
  StringTable table(d.strings);
  model::forEachStringRef(d, [&](StringRef& s) {
    s = s.size == 0 ? StringRef{} : table.add(std::string_view(old).substr(s.offset, s.size));
  });
}

}  // namespace hrt::compile
