#include "compile/loose_sprites.hpp"

#include <stb_rect_pack.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <optional>
#include <set>

#include "model/relative_path.hpp"
#include "xml/readers.hpp"

namespace hrt::compile {

namespace {

constexpr int32_t kBorder = 1;  // transparent pixels each sprite owns on every side (header)
constexpr std::string_view kPngSuffix = ".png";
constexpr std::string_view kCropSuffix = ".png.sprite";

bool endsWith(const std::string& s, std::string_view suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

void warn(Diagnostics& diagnostics, const std::string& file, std::string message) {
  diagnostics.push_back(Diagnostic{Severity::Warning, Location{file, 0, -1}, std::move(message)});
}

std::string rectText(int32_t x, int32_t y, int32_t w, int32_t h) {
  return std::to_string(x) + "," + std::to_string(y) + "," + std::to_string(w) + "," +
         std::to_string(h);
}

// One sprite from its crop file and its PNG's header; nullopt when it is skipped (warned).
Result<std::optional<xml::SpriteDoc>> readSprite(io::ExportSource& source,
                                                 const std::string& folder,
                                                 const std::string& pngName,
                                                 const LoadLimits& limits,
                                                 Diagnostics& diagnostics) {
  const std::string pngPath = model::joinPath(folder, pngName);
  const std::string cropPath = pngPath + ".sprite";
  Result<std::string> cropText = source.read(cropPath);
  if (!cropText) return cropText.error();
  Result<xml::SpriteDoc> crop =
      xml::readSpriteCrop(*cropText, cropPath, pngName, limits, diagnostics);
  if (!crop) return crop.error();
  xml::SpriteDoc sprite = std::move(*crop);
  if (!sprite.rectValid) return std::optional<xml::SpriteDoc>();  // the reader warned

  Result<std::string> png = source.readHead(pngPath, image::kPngSizeBytes);
  if (!png) return png.error();
  Result<image::ImageSize> size = image::readPngSize(*png, pngPath);
  if (!size) return size.error();

  if (sprite.w == 0 && sprite.h == 0) {  // no rect in the crop file: the whole PNG
    sprite.sourceX = sprite.sourceY = 0;
    sprite.w = size->width;
    sprite.h = size->height;
  } else if (sprite.w == 0 || sprite.h == 0) {
    warn(diagnostics, cropPath,
         "empty crop rect " + rectText(sprite.sourceX, sprite.sourceY, sprite.w, sprite.h) +
             "; sprite '" + pngName + "' skipped");
    return std::optional<xml::SpriteDoc>();
  }
  if (sprite.sourceX < 0 || sprite.sourceY < 0 || sprite.w < 0 || sprite.h < 0 ||
      int64_t{sprite.sourceX} + sprite.w > size->width ||
      int64_t{sprite.sourceY} + sprite.h > size->height) {
    return makeError(ErrorCode::Inconsistent, cropPath, sprite.line,
                     "crop rect " + rectText(sprite.sourceX, sprite.sourceY, sprite.w, sprite.h) +
                         " lies outside " + pngName + " (" + std::to_string(size->width) + "x" +
                         std::to_string(size->height) + ")");
  }
  if (int64_t{sprite.w} + 2 * kBorder > limits.maxImageSide ||
      int64_t{sprite.h} + 2 * kBorder > limits.maxImageSide) {
    return makeError(ErrorCode::Limit, cropPath, sprite.line,
                     "sprite is " + std::to_string(sprite.w) + "x" + std::to_string(sprite.h) +
                         ", too large for a sheet of at most " +
                         std::to_string(limits.maxImageSide) + " pixels a side");
  }
  // The quad is the crop rect, not the whole PNG: move it from the PNG's centre to the rect's
  // (y up), so that every pixel stays where the whole PNG would put it (§8.1).
  sprite.offsetX += sprite.sourceX + 0.5 * sprite.w - 0.5 * size->width;
  sprite.offsetY += 0.5 * size->height - sprite.sourceY - 0.5 * sprite.h;
  sprite.sourceImage = pngPath;
  return std::optional<xml::SpriteDoc>(std::move(sprite));
}

// Packs `rects` into a width × maxHeight area; the height used, or -1 when they do not all fit.
int64_t packInto(int32_t width, int32_t maxHeight, std::vector<stbrp_rect>& rects) {
  std::vector<stbrp_node> nodes(static_cast<size_t>(width));  // one per column: exact widths
  stbrp_context context;
  stbrp_init_target(&context, width, maxHeight, nodes.data(), width);
  if (stbrp_pack_rects(&context, rects.data(), static_cast<int>(rects.size())) == 0) return -1;
  int64_t used = 0;
  for (const stbrp_rect& r : rects) used = std::max<int64_t>(used, int64_t{r.y} + r.h);
  return used;
}

// Places every sprite (x, y) and sets the sheet size; see the header for the rules.
Status packSheet(xml::SpriteSheetDoc& sheet, const std::string& folder, const LoadLimits& limits) {
  const int32_t maxSide =
      static_cast<int32_t>(std::min<uint32_t>(limits.maxImageSide, INT_MAX / 2));
  if (sheet.sprites.size() > static_cast<size_t>(INT_MAX)) {
    return makeError(ErrorCode::Limit, folder, 0, "too many sprites");
  }
  std::vector<stbrp_rect> rects(sheet.sprites.size());
  int64_t area = 0;
  int32_t widest = 1;
  for (size_t i = 0; i < rects.size(); ++i) {
    rects[i] = stbrp_rect{};
    rects[i].id = static_cast<int>(i);
    rects[i].w = sheet.sprites[i].w + 2 * kBorder;
    rects[i].h = sheet.sprites[i].h + 2 * kBorder;
    area += int64_t{rects[i].w} * rects[i].h;
    widest = std::max(widest, rects[i].w);
  }
  // No width below the widest sprite or below the square root of the area can hold the sprites
  // with height ≤ width, so start at the power of two covering both.
  int64_t width = 1;
  while (width < widest || width * width < area) width *= 2;

  std::optional<int32_t> fitWidth;  // first width at which everything fits at all
  int64_t fitHeight = 0;
  for (;;) {
    const auto w = static_cast<int32_t>(std::min<int64_t>(width, maxSide));
    std::vector<stbrp_rect> trial = rects;
    const int64_t used = packInto(w, maxSide, trial);
    if (used >= 0 && !fitWidth) {
      fitWidth = w;
      fitHeight = used;
      rects = trial;
    }
    if (used >= 0 && used <= w) {
      fitWidth = w;
      fitHeight = used;
      rects = std::move(trial);
      break;
    }
    if (w >= maxSide) break;
    width *= 2;
  }
  if (!fitWidth) {
    return makeError(ErrorCode::Limit, folder, 0,
                     std::to_string(sheet.sprites.size()) + " sprites do not fit in one " +
                         std::to_string(maxSide) + "x" + std::to_string(maxSide) + " sheet");
  }
  for (const stbrp_rect& r : rects) {
    xml::SpriteDoc& sprite = sheet.sprites[static_cast<size_t>(r.id)];
    sprite.x = r.x + kBorder;
    sprite.y = r.y + kBorder;
  }
  sheet.width = *fitWidth;
  sheet.height = static_cast<int32_t>(fitHeight);
  return {};
}

// sprites/<sheetName>/<resolution>/ → one packed sheet (possibly with no sprites).
Result<xml::SpriteSheetDoc> readResolution(io::ExportSource& source, const std::string& sheetName,
                                           const std::string& resolution, const LoadLimits& limits,
                                           Diagnostics& diagnostics) {
  const std::string folder = "sprites/" + sheetName + "/" + resolution;
  const std::vector<std::string> files = source.listFiles(folder);
  const std::set<std::string> present(files.begin(), files.end());

  xml::SpriteSheetDoc sheet;
  sheet.name = sheetName;
  sheet.resolution = resolution;
  sheet.packed = true;
  for (const std::string& file : files) {
    if (endsWith(file, kCropSuffix)) {
      const std::string pngName = file.substr(0, file.size() - std::strlen(".sprite"));
      if (present.count(pngName) == 0) {
        warn(diagnostics, model::joinPath(folder, file),
             "crop file without its image " + pngName + "; sprite skipped");
      }
      continue;
    }
    if (!endsWith(file, kPngSuffix)) continue;  // other files are not sprites
    if (present.count(file + ".sprite") == 0) {
      warn(diagnostics, model::joinPath(folder, file),
           "image without a .png.sprite crop file (offset and scale unknown); sprite skipped");
      continue;
    }
    Result<std::optional<xml::SpriteDoc>> sprite =
        readSprite(source, folder, file, limits, diagnostics);
    if (!sprite) return sprite.error();
    if (*sprite) sheet.sprites.push_back(std::move(**sprite));
  }
  if (sheet.sprites.empty()) return sheet;
  if (Status packed = packSheet(sheet, folder, limits); !packed) return packed.error();
  return sheet;
}

}  // namespace

Result<xml::SpriteSheetFile> readLooseSprites(io::ExportSource& source, const LoadLimits& limits,
                                              Diagnostics& diagnostics, const xml::NameSet* only) {
  xml::SpriteSheetFile out;
  out.file = "sprites";
  for (const std::string& sheetName : source.listDirs("sprites")) {
    if (only != nullptr && !only->contains(sheetName)) continue;
    for (const std::string& resolution : source.listDirs("sprites/" + sheetName)) {
      Result<xml::SpriteSheetDoc> sheet =
          readResolution(source, sheetName, resolution, limits, diagnostics);
      if (!sheet) return sheet.error();
      if (sheet->sprites.empty()) {
        warn(diagnostics, "sprites/" + sheetName + "/" + resolution,
             "no usable sprites; resolution ignored");
        continue;
      }
      out.sheets.push_back(std::move(*sheet));
    }
  }
  return out;
}

Result<image::Image> assemblePackedSheet(io::ExportSource& source, const xml::SpriteSheetDoc& sheet,
                                      const LoadLimits& limits) {
  const std::string where = "sprites/" + sheet.name + "/" + sheet.resolution;
  const int32_t width = sheet.width.value_or(0);
  const int32_t height = sheet.height.value_or(0);
  if (!sheet.packed) return makeError(ErrorCode::InvalidArgument, where, 0, "not a packed sheet");
  if (width <= 0 || height <= 0 || static_cast<uint32_t>(width) > limits.maxImageSide ||
      static_cast<uint32_t>(height) > limits.maxImageSide) {
    return makeError(ErrorCode::Limit,
        where, 0,
        "invalid packed sheet size " + std::to_string(width) + "x" + std::to_string(height));
  }
  image::Image image;
  image.width = width;
  image.height = height;
  image.rgba.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  // Pages of a split sheet copy every sprite from one big PNG: decode each source once in a row.
  std::string decodedPath;
  image::Image decoded;
  for (const xml::SpriteDoc& sprite : sheet.sprites) {
    if (sprite.sourceImage.empty() || sprite.w <= 0 || sprite.h <= 0) continue;
    const std::string& file = sprite.file.empty() ? sprite.sourceImage : sprite.file;
    if (sprite.x < 0 || sprite.y < 0 || int64_t{sprite.x} + sprite.w > width ||
        int64_t{sprite.y} + sprite.h > height) {
      return makeError(ErrorCode::Inconsistent, file, sprite.line,
                       "sprite rect " + rectText(sprite.x, sprite.y, sprite.w, sprite.h) +
                           " lies outside its " + std::to_string(width) + "x" +
                           std::to_string(height) + " sheet");
    }
    if (sprite.sourceImage != decodedPath) {
      Result<std::string> bytes = source.read(sprite.sourceImage);
      if (!bytes) return bytes.error();
      Result<image::Image> png = image::decodePng(*bytes, sprite.sourceImage, limits);
      if (!png) return png.error();
      decoded = std::move(*png);
      decodedPath = sprite.sourceImage;
    }
    const image::Image* png = &decoded;
    if (sprite.sourceX < 0 || sprite.sourceY < 0 ||
        int64_t{sprite.sourceX} + sprite.w > png->width ||
        int64_t{sprite.sourceY} + sprite.h > png->height) {
      return makeError(ErrorCode::Inconsistent, file, sprite.line,
                       "crop rect " + rectText(sprite.sourceX, sprite.sourceY, sprite.w, sprite.h) +
                           " lies outside " + sprite.sourceImage);
    }
    const size_t rowBytes = static_cast<size_t>(sprite.w) * 4;
    for (int32_t row = 0; row < sprite.h; ++row) {
      const size_t from =
          (static_cast<size_t>(sprite.sourceY + row) * static_cast<size_t>(png->width) +
           static_cast<size_t>(sprite.sourceX)) *
          4;
      const size_t to = (static_cast<size_t>(sprite.y + row) * static_cast<size_t>(width) +
                         static_cast<size_t>(sprite.x)) *
                        4;
      std::memcpy(&image.rgba[to], &png->rgba[from], rowBytes);
    }
  }
  return image;
}

}  // namespace hrt::compile
