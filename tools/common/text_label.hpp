// Short labels burnt into rendered images (the cells of a contact sheet name their export, clip
// and frame), in a built-in 5×7 pixel font: capitals, digits and a little punctuation; lower case
// is drawn as capitals and anything else as '?'.
#pragma once

#include <cstdint>
#include <string_view>

#include "hrt/render.hpp"

namespace hrt::tools {

inline constexpr int32_t kLabelLineHeight = 9;   // 7 pixels of glyph and a pixel above and below

// Draws `text` on one line with its top-left corner at (x, y), clipped to x … x + maxWidth and to
// the image; each glyph advances 6 pixels. `rgba` is premultiplied.
void drawLabel(RasterImage& image, int32_t x, int32_t y, int32_t maxWidth, std::string_view text,
               const uint8_t rgba[4]);

}  // namespace hrt::tools
