#include "hrt/project.hpp"

#include <algorithm>

namespace hrt {

Index Project::findClip(std::string_view name) const {
  for (Index i = 0; i < clips.size(); ++i) {
    if (str(clips[i].name) == name) return i;
  }
  return kNoIndex;
}

std::vector<Index> Project::texturesOf(Index sheet) const {
  std::vector<Index> out{sheet};
  if (sheet >= sheets.size() || spriteTextures.empty()) return out;
  const Range slots = sheets[sheet].spriteOfKey;
  for (Index k = slots.first; k < slots.end(); ++k) {
    const Index sprite = spriteSlots[k];
    if (sprite == kNoIndex) continue;
    const Index texture = textureOf(sheet, sprite);
    if (std::find(out.begin(), out.end(), texture) == out.end()) out.push_back(texture);
  }
  return out;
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
