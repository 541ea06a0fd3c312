#include "compile/texture_pages.hpp"

#include <stb_rect_pack.h>

#include <algorithm>
#include <climits>
#include <string>
#include <vector>

namespace hrt::compile {

namespace {

constexpr int32_t kBorder = 1;   // transparent pixels each sprite owns on every side

// The distinct sprites a sheet's key table names, in key order.
std::vector<Index> spritesOf(const ProjectData& p, const Sheet& sheet) {
  std::vector<Index> out;
  for (Index k = sheet.spriteOfKey.first; k < sheet.spriteOfKey.end(); ++k) {
    const Index s = p.spriteSlots[k];
    if (s != kNoIndex && std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

// Packs as many of `pending` as fit into one side × side page; returns them (with their places in
// `placed`) and leaves the rest in `pending`.
std::vector<Index> packPage(const ProjectData& p, std::vector<Index>& pending, int32_t side,
                            std::vector<stbrp_rect>& placed) {
  std::vector<stbrp_rect> rects(pending.size());
  for (size_t i = 0; i < pending.size(); ++i) {
    const Sprite& s = p.sprites[pending[i]];
    rects[i] = stbrp_rect{};
    rects[i].id = static_cast<int>(i);
    rects[i].w = s.w + 2 * kBorder;
    rects[i].h = s.h + 2 * kBorder;
  }
  std::vector<stbrp_node> nodes(static_cast<size_t>(side));
  stbrp_context context;
  stbrp_init_target(&context, side, side, nodes.data(), side);
  stbrp_pack_rects(&context, rects.data(), static_cast<int>(rects.size()));
  std::vector<Index> page, rest;
  placed.clear();
  for (const stbrp_rect& r : rects) {
    if (r.was_packed) {
      page.push_back(pending[static_cast<size_t>(r.id)]);
      placed.push_back(r);
    } else {
      rest.push_back(pending[static_cast<size_t>(r.id)]);
    }
  }
  pending = std::move(rest);
  return page;
}

}  // namespace

Status splitSheetsIntoPages(ProjectData& p, uint32_t maxSide) {
  if (maxSide == 0) return {};
  const auto side = static_cast<int32_t>(std::min<uint32_t>(maxSide, INT_MAX / 2));
  const size_t sheetCount = p.sheets.size();
  for (size_t si = 0; si < sheetCount; ++si) {
    if (p.sheets[si].width <= side && p.sheets[si].height <= side) continue;
    const Sheet original = p.sheets[si];
    std::vector<Index> pending = spritesOf(p, original);
    for (Index s : pending) {
      const Sprite& sp = p.sprites[s];
      if (sp.w + 2 * kBorder > side || sp.h + 2 * kBorder > side) {
        return makeError(ErrorCode::Limit, std::string(p.str(sp.sourceImage.size ? sp.sourceImage : original.filename)), 0,
                         "sprite '" + std::string(p.str(sp.name)) + "' is " + std::to_string(sp.w) + "x" +
                             std::to_string(sp.h) + ", too large for texture pages of " + std::to_string(side) +
                             " pixels a side (with its 1-pixel border)");
      }
    }
    if (p.spriteTextures.empty()) p.spriteTextures.assign(p.sprites.size(), kNoIndex);
    std::vector<stbrp_rect> placed;
    for (bool first = true; !pending.empty(); first = false) {
      const std::vector<Index> page = packPage(p, pending, side, placed);
      const Index pageIndex = first ? static_cast<Index>(si) : static_cast<Index>(p.sheets.size());
      int32_t width = 1, height = 1;
      for (size_t k = 0; k < page.size(); ++k) {
        Sprite& sp = p.sprites[page[k]];
        if (!original.packed) {   // copied from the sheet's PNG from now on
          sp.sourceImage = original.filename;
          sp.sourceX = sp.x;
          sp.sourceY = sp.y;
        }
        sp.x = placed[k].x + kBorder;
        sp.y = placed[k].y + kBorder;
        width = std::max(width, placed[k].x + placed[k].w);
        height = std::max(height, placed[k].y + placed[k].h);
        p.spriteTextures[page[k]] = pageIndex;
      }
      Sheet sheet = original;
      sheet.filename = StringRef{};
      sheet.packed = 1;
      sheet.width = width;
      sheet.height = height;
      sheet.image = Range{};
      if (first) {
        p.sheets[si] = sheet;
      } else {
        sheet.spriteOfKey = Range{static_cast<Index>(p.spriteSlots.size()), 0};
        p.sheets.push_back(sheet);
      }
    }
  }
  return {};
}

}  // namespace hrt::compile
