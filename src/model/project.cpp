#include "hrt/project.hpp"

namespace hrt {

Index Project::findClip(std::string_view name) const {
  for (Index i = 0; i < clips.size(); ++i) {
    if (str(clips[i].name) == name) return i;
  }
  return kNoIndex;
}

Index Project::chooseSheet(Index sheetGroup, std::string_view resolution) const {
  const SheetGroup& g = sheetGroups[sheetGroup];
  if (g.sheets.count == 0) return kNoIndex;
  for (Index i = g.sheets.first; i < g.sheets.end(); ++i) {
    if (str(sheets[i].resolution) == resolution) return i;
  }
  return g.sheets.first;
}

}  // namespace hrt
