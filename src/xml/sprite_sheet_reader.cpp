// spriteSheets.xml: <spritesheets> → <spritesheet name resolution filename [width height]> →
// <sprite name rect offsetX offsetY scaleX scaleY angleDegrees> (reference-behaviour.md §8).
#include <array>
#include <cstring>

#include "xml/left_out_elements.hpp"
#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

// True for an integer written in digits (with a sign) that does not fit 32 bits.
bool overflowsInt(std::string_view token) {
  while (!token.empty() && (token.front() == ' ' || token.front() == '\t')) token.remove_prefix(1);
  while (!token.empty() && (token.back() == ' ' || token.back() == '\t')) token.remove_suffix(1);
  if (!token.empty() && (token.front() == '+' || token.front() == '-')) token.remove_prefix(1);
  if (token.empty()) return false;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
  }
  int32_t ignored = 0;
  return !detail::parseInt(token, ignored);
}

// "x,y,w,h": exactly four integers, or the SDK drops the sprite (rectValid stays false).
void readRect(Context& cx, pugi::xml_node node, SpriteDoc& sprite) {
  const pugi::xml_attribute rect = node.attribute("rect");
  if (!rect) {
    cx.warn(node, "sprite '" + sprite.name + "' has no 'rect' attribute; it will be dropped");
    return;
  }
  const std::string_view text = rect.value();
  std::array<int32_t, 4> v{};
  std::size_t begin = 0;
  std::size_t count = 0;
  bool good = true;
  std::string_view overflowing;
  while (good) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view token = text.substr(begin, comma == std::string_view::npos ? comma : comma - begin);
    if (count == v.size() || !detail::parseInt(token, v[count])) {
      if (count < v.size() && overflowsInt(token)) overflowing = token;
      good = false;
      break;
    }
    ++count;
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (!overflowing.empty()) {
    cx.warn(node, "sprite '" + sprite.name + "' has rect " + Context::quote(text) + ", whose value " +
                      Context::quote(overflowing) + " overflows a 32-bit integer; it will be dropped");
    return;
  }
  if (!good || count != v.size()) {
    cx.warn(node, "sprite '" + sprite.name + "' has rect " + Context::quote(text) +
                      ", not four comma-separated integers; it will be dropped");
    return;
  }
  if (v[2] < 0 || v[3] < 0) {
    cx.fail(node, "sprite '" + sprite.name + "' has a negative size in rect " +
                      Context::quote(text));
  }
  sprite.x = v[0];
  sprite.y = v[1];
  sprite.w = v[2];
  sprite.h = v[3];
  sprite.rectValid = true;
}

SpriteDoc readSprite(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"name", "rect", "offsetX", "offsetY", "scaleX", "scaleY",
                            "angleDegrees"});
  SpriteDoc sprite;
  sprite.name = cx.text(node, "name", true);
  sprite.offsetX = cx.number(node, "offsetX", 0);
  sprite.offsetY = cx.number(node, "offsetY", 0);
  sprite.scaleX = cx.number(node, "scaleX", 1);
  sprite.scaleY = cx.number(node, "scaleY", 1);
  sprite.angleDegrees = cx.number(node, "angleDegrees", 0);
  sprite.line = cx.line(node);
  sprite.file = cx.file();
  readRect(cx, node, sprite);
  return sprite;
}

std::optional<int32_t> readSize(Context& cx, pugi::xml_node node, const char* name) {
  const std::optional<int32_t> size = cx.optInt(node, name);
  if (size && *size < 0) {
    cx.fail(node, std::string("attribute '") + name + "' of <spritesheet> is negative: " +
                      std::to_string(*size));
  }
  return size;
}

SpriteSheetDoc readSheet(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"name", "resolution", "filename", "width", "height"});
  SpriteSheetDoc sheet;
  sheet.name = cx.text(node, "name", true);
  sheet.resolution = cx.text(node, "resolution", true);
  sheet.filename = cx.text(node, "filename", true);
  sheet.width = readSize(cx, node, "width");
  sheet.height = readSize(cx, node, "height");
  sheet.line = cx.line(node);
  for (pugi::xml_node child : cx.children(node)) {
    if (is(child, "sprite")) {
      sheet.sprites.push_back(readSprite(cx, child));
    } else {
      cx.warnUnknownElement(child);
    }
  }
  return sheet;
}

}  // namespace

Result<SpriteSheetFile> readSpriteSheets(std::string_view text, const std::string& file,
                                         const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only) {
  return detail::guarded<SpriteSheetFile>([&]() {
    std::string cut;   // with `only`: the text without the elements it leaves out
    Context cx(detail::textToParse(text, "spritesheet", only, cut), file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "spritesheets");
    // No export seen writes a version here; accept one for symmetry with the other files.
    cx.checkAttributes(root, {"version"});
    cx.version(root);
    SpriteSheetFile out;
    out.file = file;
    for (pugi::xml_node child : cx.children(root)) {
      if (is(child, "spritesheet")) {
        if (detail::leftOut(only, child)) continue;
        out.sheets.push_back(readSheet(cx, child));
      } else {
        cx.warnUnknownElement(child);
      }
    }
    return out;
  });
}

}  // namespace hrt::xml
