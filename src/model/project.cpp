#include "hrt/project.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "model/resolution_error.hpp"

namespace hrt {

Index Project::findClip(std::string_view name) const {
  for (Index i = 0; i < clips.size(); ++i) {
    if (str(clips[i].name) == name) return i;
  }
  return kNoIndex;
}

std::string_view Project::clipName(Index clip) const { return clip < clips.size() ? str(clips[clip].name) : std::string_view(); }

std::string_view Project::sheetName(Index sheet) const {
  if (sheet >= sheets.size()) return {};
  for (const SheetGroup& g : sheetGroups) {
    if (sheet >= g.sheets.first && sheet < g.sheets.end()) return str(g.name);
  }
  // A texture page: the sheet one of whose sprites it holds.
  for (const SheetGroup& g : sheetGroups) {
    for (Index s = g.sheets.first; s < g.sheets.end(); ++s) {
      const Range slots = sheets[s].spriteOfKey;
      for (Index k = slots.first; k < slots.end(); ++k) {
        if (spriteSlots[k] != kNoIndex && textureOf(s, spriteSlots[k]) == sheet) return str(g.name);
      }
    }
  }
  return {};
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

Error unknownResolution(const Project& project, std::string_view resolution) {
  std::vector<std::string_view> names;
  for (const Sheet& s : project.sheets) {
    const std::string_view name = project.str(s.resolution);
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::string known;
  for (std::string_view n : names) known += (known.empty() ? "" : ", ") + std::string(n);
  return runtimeError(ErrorCode::NotFound, "no resolution named '" + std::string(resolution) + "' (" +
                              (known.empty() ? std::string("the export has no sprite sheets") : "the export has " + known) +
                              ")");
}

bool Project::hasResolution(std::string_view resolution) const {
  if (resolution.empty()) return true;
  for (const Sheet& s : sheets) {
    if (str(s.resolution) == resolution) return true;
  }
  return false;
}

}  // namespace hrt
