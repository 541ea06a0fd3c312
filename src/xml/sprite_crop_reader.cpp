// One loose-sprite crop file (sprites/<sheet>/<resolution>/<name>.png.sprite): a single
// <crop centreX centreY pivotX pivotY scaleX scaleY angleDegrees rectX rectY rectWidth rectHeight/>.
#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

int32_t readExtent(Context& cx, pugi::xml_node node, const char* name) {
  const int32_t value = cx.integer(node, name, 0);
  if (value < 0) {
    cx.fail(node, std::string("attribute '") + name + "' of <crop> is negative: " +
                      std::to_string(value));
  }
  return value;
}

}  // namespace

Result<SpriteDoc> readSpriteCrop(std::string_view text, const std::string& file,
                                 const std::string& name, const LoadLimits& limits,
                                 Diagnostics& diagnostics) {
  return detail::guarded<SpriteDoc>([&]() {
    Context cx(text, file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "crop");
    cx.checkAttributes(root, {"centreX", "centreY", "pivotX", "pivotY", "scaleX", "scaleY",
                              "angleDegrees", "rectX", "rectY", "rectWidth", "rectHeight"});
    SpriteDoc sprite;
    sprite.name = name;
    sprite.file = file;
    sprite.line = cx.line(root);
    // Toon Boom's .tbg importer (reference-behaviour §8.1): the pivot is
    // where the node's origin sits, measured from the PNG's centre, so the PNG's centre is drawn
    // at −pivot. centre equals pivot in every export seen and stands in when pivot is absent.
    // The caller shifts the offset to the crop rect's centre once it knows the PNG's size.
    // angleDegrees is not read by the importer (always 0), so neither is it here.
    sprite.offsetX = -cx.number(root, "pivotX", cx.number(root, "centreX", 0));
    sprite.offsetY = -cx.number(root, "pivotY", cx.number(root, "centreY", 0));
    sprite.scaleX = cx.number(root, "scaleX", 1);
    sprite.scaleY = cx.number(root, "scaleY", 1);
    cx.optNumber(root, "angleDegrees");
    sprite.sourceX = cx.integer(root, "rectX", 0);
    sprite.sourceY = cx.integer(root, "rectY", 0);
    sprite.w = readExtent(cx, root, "rectWidth");
    sprite.h = readExtent(cx, root, "rectHeight");
    sprite.rectValid = true;
    // Older exports (Xml2Bin-era SDK) write no rect at all: w = h = 0 then means "the whole PNG",
    // which the caller sizes from the image. A rect with only some of its parts is broken.
    const int present = static_cast<int>(static_cast<bool>(root.attribute("rectX"))) +
                        static_cast<int>(static_cast<bool>(root.attribute("rectY"))) +
                        static_cast<int>(static_cast<bool>(root.attribute("rectWidth"))) +
                        static_cast<int>(static_cast<bool>(root.attribute("rectHeight")));
    if (present != 0 && present != 4) {
      cx.warn(root, "crop has only " + std::to_string(present) +
                        " of rectX, rectY, rectWidth, rectHeight; the sprite will be dropped");
      sprite.rectValid = false;
    }
    for (pugi::xml_node child : cx.children(root)) cx.warnUnknownElement(child);
    return sprite;
  });
}

}  // namespace hrt::xml
