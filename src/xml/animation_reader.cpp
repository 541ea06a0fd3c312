// animation.xml: <animations> → <animation name> → <attrlinks>/<timedvalues> sections in file
// order (the order matters to binding, reference-behaviour.md §2) → attrlinks and curves.
#include <cstring>

#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

AttrLinkDoc readAttrLink(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"node", "attr", "timedvalue", "value"});
  AttrLinkDoc link;
  link.node = cx.text(node, "node", true);
  link.attr = cx.text(node, "attr", true);
  link.timedValue = cx.optText(node, "timedvalue");
  link.value = cx.optNumber(node, "value");
  link.line = cx.line(node);
  if (!link.timedValue && !link.value) {
    cx.warn(node, "attrlink has neither value nor timedvalue");
  } else if (link.timedValue && link.value) {
    cx.warn(node, "attrlink has both value and timedvalue");
  }
  return link;
}

// Missing attributes keep CurvePointDoc's defaults (the SDK's: 0, lockedInTime/start -1).
CurvePointDoc readPoint(Context& cx, pugi::xml_node node, CurveKind kind) {
  CurvePointDoc pt;
  pt.line = cx.line(node);
  switch (kind) {
    case CurveKind::Bezier:
      cx.checkAttributes(node, {"x", "y", "lx", "ly", "rx", "ry", "constSeg"});
      pt.x = cx.frameNumber(node, "x", 0);
      pt.y = cx.number(node, "y", 0);
      pt.lx = cx.frameNumber(node, "lx", 0);
      pt.ly = cx.number(node, "ly", 0);
      pt.rx = cx.frameNumber(node, "rx", 0);
      pt.ry = cx.number(node, "ry", 0);
      break;
    case CurveKind::Linear:
      cx.checkAttributes(node, {"x", "y"});
      pt.x = cx.frameNumber(node, "x", 0);
      pt.y = cx.number(node, "y", 0);
      break;
    case CurveKind::Catmull:
      // x/y/z are positions here, not frames; the format document also allows constSeg.
      cx.checkAttributes(node, {"x", "y", "z", "tension", "continuity", "bias", "lockedInTime",
                                "constSeg"});
      pt.x = cx.number(node, "x", 0);
      pt.y = cx.number(node, "y", 0);
      pt.z = cx.number(node, "z", 0);
      pt.tension = cx.number(node, "tension", 0);
      pt.continuity = cx.number(node, "continuity", 0);
      pt.bias = cx.number(node, "bias", 0);
      pt.lockedInTime = cx.frameNumber(node, "lockedInTime", -1);
      break;
    case CurveKind::Pivot:
      cx.checkAttributes(node, {"x", "y", "z", "start"});
      pt.x = cx.number(node, "x", 0);
      pt.y = cx.number(node, "y", 0);
      pt.z = cx.number(node, "z", 0);
      pt.start = cx.frameNumber(node, "start", -1);
      break;
  }
  if (kind == CurveKind::Bezier || kind == CurveKind::Catmull) {
    pt.constSeg = std::strcmp(node.attribute("constSeg").value(), "true") == 0;
  }
  return pt;
}

bool curveKindOf(pugi::xml_node node, CurveKind& kind) {
  if (is(node, "bezier")) {
    kind = CurveKind::Bezier;
  } else if (is(node, "linear")) {
    kind = CurveKind::Linear;
  } else if (is(node, "catmull")) {
    kind = CurveKind::Catmull;
  } else if (is(node, "pivot")) {
    kind = CurveKind::Pivot;
  } else {
    return false;
  }
  return true;
}

TimedValueDoc readCurve(Context& cx, pugi::xml_node node, CurveKind kind) {
  TimedValueDoc curve;
  curve.kind = kind;
  curve.line = cx.line(node);
  if (kind == CurveKind::Catmull) {
    cx.checkAttributes(node, {"name", "scaleX", "scaleY", "scaleZ"});
    curve.scaleX = cx.number(node, "scaleX", 1);
    curve.scaleY = cx.number(node, "scaleY", 1);
    curve.scaleZ = cx.number(node, "scaleZ", 1);
  } else {
    cx.checkAttributes(node, {"name"});
  }
  curve.name = cx.text(node, "name", true);
  const uint32_t maxPoints = cx.limits().maxPointsPerCurve;
  for (pugi::xml_node child : cx.children(node)) {
    if (!is(child, "pt")) {
      cx.warnUnknownElement(child);
      continue;
    }
    if (curve.points.size() >= maxPoints) {
      cx.fail(child, "curve '" + curve.name + "' has more than " + std::to_string(maxPoints) +
                         " points");
    }
    curve.points.push_back(readPoint(cx, child, kind));
  }
  return curve;
}

AnimationDoc readAnimation(Context& cx, pugi::xml_node node, uint64_t& curveCount) {
  cx.checkAttributes(node, {"name"});
  AnimationDoc animation;
  animation.name = cx.text(node, "name", true);
  animation.line = cx.line(node);
  for (pugi::xml_node block : cx.children(node)) {
    AnimationSection section;
    section.line = cx.line(block);
    if (is(block, "attrlinks")) {
      section.kind = AnimationSection::Kind::AttrLinks;
      cx.checkAttributes(block, {});
      for (pugi::xml_node child : cx.children(block)) {
        if (is(child, "attrlink")) {
          section.attrLinks.push_back(readAttrLink(cx, child));
        } else {
          cx.warnUnknownElement(child);
        }
      }
    } else if (is(block, "timedvalues")) {
      section.kind = AnimationSection::Kind::TimedValues;
      cx.checkAttributes(block, {});
      for (pugi::xml_node child : cx.children(block)) {
        CurveKind kind{};
        if (!curveKindOf(child, kind)) {
          cx.warnUnknownElement(child);
          continue;
        }
        if (++curveCount > cx.limits().maxCurves) {
          cx.fail(child, "more than " + std::to_string(cx.limits().maxCurves) +
                             " timed values in this file");
        }
        section.timedValues.push_back(readCurve(cx, child, kind));
      }
    } else {
      cx.warnUnknownElement(block);
      continue;
    }
    animation.sections.push_back(std::move(section));
  }
  return animation;
}

}  // namespace

Result<AnimationFile> readAnimations(std::string_view text, const std::string& file,
                                     const LoadLimits& limits, Diagnostics& diagnostics) {
  return detail::guarded<AnimationFile>([&]() {
    Context cx(text, file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "animations");
    cx.checkAttributes(root, {"version"});
    AnimationFile out;
    out.file = file;
    out.version = cx.version(root);
    uint64_t curveCount = 0;
    for (pugi::xml_node child : cx.children(root)) {
      if (is(child, "animation")) {
        out.animations.push_back(readAnimation(cx, child, curveCount));
      } else {
        cx.warnUnknownElement(child);
      }
    }
    return out;
  });
}

}  // namespace hrt::xml
