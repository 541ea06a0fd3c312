// Where a sprite's pixels are in its texture, as 0…1 coordinates (reference §8): shared by the quads
// and meshes of draw data and the skin plans of deformed drawings, so their UVs agree bit for bit.
#pragma once

#include "hrt/project.hpp"

namespace hrt::render {

struct UvRect {
  double u0, v0, u1, v1;
};

inline UvRect uvRect(const Sprite& s, double sheetW, double sheetH) {
  return {s.x / sheetW, s.y / sheetH, (s.x + s.w) / sheetW, (s.y + s.h) / sheetH};
}

// A sheet's pixel size as divisors (a sheet without a size cannot produce finite UVs otherwise).
inline void sheetSize(const Sheet& sheet, double& w, double& h) {
  w = sheet.width > 0 ? sheet.width : 1;
  h = sheet.height > 0 ? sheet.height : 1;
}

}  // namespace hrt::render
