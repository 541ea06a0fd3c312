// animation.xml: <animations> → <animation name> → <attrlinks>/<timedvalues> sections in file
// order (the order matters to binding, reference-behaviour.md §2) → attrlinks and curves.
#include <algorithm>
#include <cstring>

#include "xml/left_out_elements.hpp"
#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

AttrLinkDoc readAttrLink(Context& cx, pugi::xml_node node) {
  std::string_view v[4];
  cx.readAttributes(node, {"node", "attr", "timedvalue", "value"}, v);
  AttrLinkDoc link;
  if (v[0].data() == nullptr) cx.warn(node, "<attrlink> has no 'node' attribute");
  link.node = v[0];
  if (v[1].data() == nullptr) cx.warn(node, "<attrlink> has no 'attr' attribute");
  link.attr = v[1];
  if (v[2].data() != nullptr) link.timedValue = std::string(v[2]);
  if (v[3].data() != nullptr) link.value = cx.number(node, "value", v[3], 0);
  link.line = cx.line(node);
  if (!link.timedValue && !link.value) {
    cx.warn(node, "attrlink has neither value nor timedvalue");
  } else if (link.timedValue && link.value) {
    cx.warn(node, "attrlink has both value and timedvalue");
  }
  return link;
}

bool isTrue(std::string_view value) { return value == "true"; }

// Missing attributes keep CurvePointDoc's defaults (the SDK's: 0, lockedInTime/start -1).
CurvePointDoc readPoint(Context& cx, pugi::xml_node node, CurveKind kind) {
  CurvePointDoc pt;
  pt.line = cx.line(node);
  std::string_view v[8];
  switch (kind) {
    case CurveKind::Bezier:
      cx.readAttributes(node, {"x", "y", "lx", "ly", "rx", "ry", "constSeg"}, v);
      pt.x = cx.frameNumber(node, "x", v[0], 0);
      pt.y = cx.number(node, "y", v[1], 0);
      pt.lx = cx.frameNumber(node, "lx", v[2], 0);
      pt.ly = cx.number(node, "ly", v[3], 0);
      pt.rx = cx.frameNumber(node, "rx", v[4], 0);
      pt.ry = cx.number(node, "ry", v[5], 0);
      pt.constSeg = isTrue(v[6]);
      break;
    case CurveKind::Linear:
      cx.readAttributes(node, {"x", "y"}, v);
      pt.x = cx.frameNumber(node, "x", v[0], 0);
      pt.y = cx.number(node, "y", v[1], 0);
      break;
    case CurveKind::Catmull:
      // x/y/z are positions here, not frames; the format document also allows constSeg.
      cx.readAttributes(node, {"x", "y", "z", "tension", "continuity", "bias", "lockedInTime", "constSeg"}, v);
      pt.x = cx.number(node, "x", v[0], 0);
      pt.y = cx.number(node, "y", v[1], 0);
      pt.z = cx.number(node, "z", v[2], 0);
      pt.tension = cx.number(node, "tension", v[3], 0);
      pt.continuity = cx.number(node, "continuity", v[4], 0);
      pt.bias = cx.number(node, "bias", v[5], 0);
      pt.lockedInTime = cx.frameNumber(node, "lockedInTime", v[6], -1);
      pt.constSeg = isTrue(v[7]);
      break;
    case CurveKind::Pivot:
      cx.readAttributes(node, {"x", "y", "z", "start"}, v);
      pt.x = cx.number(node, "x", v[0], 0);
      pt.y = cx.number(node, "y", v[1], 0);
      pt.z = cx.number(node, "z", v[2], 0);
      pt.start = cx.frameNumber(node, "start", v[3], -1);
      break;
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
  const std::vector<pugi::xml_node> children = cx.children(node);
  curve.points.reserve(std::min<std::size_t>(children.size(), maxPoints));
  for (pugi::xml_node child : children) {
    if (!is(child, "pt")) {
      cx.warnUnknownElement(child);
      continue;
    }
    if (curve.points.size() >= maxPoints) {
      cx.failLimit(child, "curve '" + curve.name + "' has more than " + std::to_string(maxPoints) +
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
          cx.failLimit(child, "more than " + std::to_string(cx.limits().maxCurves) +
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
                                     const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only) {
  return detail::guarded<AnimationFile>([&]() {
    std::string cut;   // with `only`: the text without the elements it leaves out
    Context cx(detail::textToParse(text, "animation", only, cut), file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "animations");
    cx.checkAttributes(root, {"version"});
    AnimationFile out;
    out.file = file;
    out.version = cx.version(root);
    uint64_t curveCount = 0;
    for (pugi::xml_node child : cx.children(root)) {
      if (is(child, "animation")) {
        if (detail::leftOut(only, child)) continue;
        out.animations.push_back(readAnimation(cx, child, curveCount));
      } else {
        cx.warnUnknownElement(child);
      }
    }
    return out;
  });
}

}  // namespace hrt::xml
