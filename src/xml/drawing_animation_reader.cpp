// drawingAnimation.xml: <drawingAnimations> → <drawingAnimation name spritesheet> →
// <drawing node> → <drw name frame repeat> (reference-behaviour.md §7).
#include <cstring>

#include "xml/left_out_elements.hpp"
#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

DrawingDoc readDrawing(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"node", "name", "drwId"});
  DrawingDoc drawing;
  drawing.node = cx.text(node, "node", true);
  drawing.name = cx.text(node, "name");
  drawing.drwId = cx.optInt(node, "drwId");
  drawing.line = cx.line(node);
  for (pugi::xml_node child : cx.children(node)) {
    if (!is(child, "drw")) {
      cx.warnUnknownElement(child);
      continue;
    }
    if (drawing.drws.size() >= cx.limits().maxExposuresPerDrawing) {
      cx.failLimit(child, "drawing for node '" + drawing.node + "' has more than " +
                         std::to_string(cx.limits().maxExposuresPerDrawing) + " exposures");
    }
    // offsetX/offsetY appear in some exports; the SDK ignores them and so do we.
    cx.checkAttributes(child, {"name", "frame", "repeat", "skinId", "offsetX", "offsetY"});
    DrwDoc drw;
    drw.frame = cx.frameNumber(child, "frame", 1);
    drw.repeat = cx.frameNumber(child, "repeat", 1);
    drw.skinId = cx.optInt(child, "skinId");
    drw.line = cx.line(child);
    if (!child.attribute("name")) {
      // The SDK cannot show a sprite without a name: the exposure does not exist.
      cx.warn(child, "<drw> has no 'name' attribute; skipped");
      continue;
    }
    drw.name = child.attribute("name").value();
    drawing.drws.push_back(std::move(drw));
  }
  if (drawing.drws.empty()) cx.warn(node, "empty drawing for node '" + drawing.node + "'");
  return drawing;
}

DrawingAnimationDoc readDrawingAnimation(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"name", "spritesheet"});
  DrawingAnimationDoc animation;
  animation.name = cx.text(node, "name", true);
  animation.spriteSheet = cx.optText(node, "spritesheet");
  animation.line = cx.line(node);
  if (!animation.spriteSheet) {
    cx.warn(node, "drawingAnimation '" + animation.name +
                      "' has no 'spritesheet' attribute; the reference runtime ignores it");
  }
  for (pugi::xml_node child : cx.children(node)) {
    if (is(child, "drawing")) {
      animation.drawings.push_back(readDrawing(cx, child));
    } else {
      cx.warnUnknownElement(child);
    }
  }
  return animation;
}

}  // namespace

Result<DrawingAnimationFile> readDrawingAnimations(std::string_view text, const std::string& file,
                                                   const LoadLimits& limits,
                                                   Diagnostics& diagnostics, const NameSet* only) {
  return detail::guarded<DrawingAnimationFile>([&]() {
    std::string cut;   // with `only`: the text without the elements it leaves out
    Context cx(detail::textToParse(text, "drawingAnimation", only, cut), file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "drawingAnimations");
    cx.checkAttributes(root, {"version"});
    DrawingAnimationFile out;
    out.file = file;
    out.version = cx.version(root);
    for (pugi::xml_node child : cx.children(root)) {
      if (is(child, "drawingAnimation")) {
        if (detail::leftOut(only, child)) continue;
        out.drawingAnimations.push_back(readDrawingAnimation(cx, child));
      } else {
        cx.warnUnknownElement(child);
      }
    }
    return out;
  });
}

}  // namespace hrt::xml
