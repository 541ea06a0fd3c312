// Where a sprite's pixels are in its texture, as 0…1 coordinates (reference §8): shared by the quads
// and meshes of draw data and the skin plans of deformed drawings, so their UVs agree bit for bit.
#pragma once

#include <cstdint>

#include "hrt/project.hpp"

namespace hrt::render {

struct UvRect {
  double u0, v0, u1, v1;
};

inline UvRect uvRect(const Sprite& s, double sheetW, double sheetH) {
  return {s.x / sheetW, s.y / sheetH, (s.x + s.w) / sheetW, (s.y + s.h) / sheetH};
}

// The texture coordinate of column c of `cols` (row r of `rows`): evenly spaced, the first and last
// exactly the rect's edges. The quads, meshes and skin plans all take their UVs from these. The
// first skips the division: u0 + step · 0 is u0 for the finite step of a rect from integer pixels
// and a sheet of at least 1 pixel, so a quad's UVs need none.
inline float gridU(const UvRect& uv, uint32_t c, uint32_t cols) {
  if (c + 1 == cols) return static_cast<float>(uv.u1);
  return static_cast<float>(c == 0 ? uv.u0 : uv.u0 + (uv.u1 - uv.u0) / (cols - 1) * c);
}
inline float gridV(const UvRect& uv, uint32_t r, uint32_t rows) {
  if (r + 1 == rows) return static_cast<float>(uv.v1);
  return static_cast<float>(r == 0 ? uv.v0 : uv.v0 + (uv.v1 - uv.v0) / (rows - 1) * r);
}

// A sheet's pixel size as divisors (a sheet without a size cannot produce finite UVs otherwise).
inline void sheetSize(const Sheet& sheet, double& w, double& h) {
  w = sheet.width > 0 ? sheet.width : 1;
  h = sheet.height > 0 ? sheet.height : 1;
}

}  // namespace hrt::render
