// stage.xml: <stages> → <stage>/<props> clips in file order (reference-behaviour.md §9).
#include <cstring>

#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

PlayDoc readPlay(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"name", "skeleton", "animation", "drawingAnimation", "framerate",
                            "markerLength"});
  PlayDoc play;
  play.name = cx.text(node, "name");
  play.skeleton = cx.text(node, "skeleton", true);
  play.animation = cx.text(node, "animation", true);
  play.drawingAnimation = cx.text(node, "drawingAnimation", true);
  play.framerate = cx.optNumber(node, "framerate");
  play.markerLength = cx.optNumber(node, "markerLength");
  play.line = cx.line(node);
  return play;
}

// "0,3,4": the skins a stage-level node belongs to. Empty attribute = no skins.
std::vector<int32_t> readSkinList(Context& cx, pugi::xml_node node) {
  std::vector<int32_t> ids;
  const std::string_view list = detail::trimSpaces(node.attribute("skinId").value());
  if (list.empty()) return ids;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = list.find(',', begin);
    const std::string_view item = list.substr(begin, comma - begin);
    int32_t id = 0;
    if (!detail::parseInt(item, id)) {
      cx.fail(node, "attribute 'skinId' of <node> is not a comma-separated list of integers: " +
                        Context::quote(list));
    }
    ids.push_back(id);
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  return ids;
}

void readStageChild(Context& cx, pugi::xml_node node, ClipDoc& clip) {
  const uint32_t line = cx.line(node);
  if (is(node, "play")) {
    clip.plays.push_back(readPlay(cx, node));
  } else if (is(node, "sound")) {
    cx.checkAttributes(node, {"name", "time"});
    clip.sounds.push_back(
        SoundDoc{cx.text(node, "name", true), cx.frameNumber(node, "time", 1.0), line});
  } else if (is(node, "anchor")) {
    cx.checkAttributes(node, {"node", "play"});
    clip.anchors.push_back(AnchorDoc{cx.text(node, "node", true), cx.text(node, "play"), line});
  } else if (is(node, "meta")) {
    cx.checkAttributes(node, {"name", "value", "node", "play"});
    clip.metas.push_back(MetaDoc{cx.text(node, "name", true), cx.text(node, "value"),
                                 cx.text(node, "node"), cx.text(node, "play"), line});
  } else if (is(node, "skin")) {
    cx.checkAttributes(node, {"skinId", "name"});
    clip.skins.push_back(SkinDoc{cx.integer(node, "skinId", 0), cx.text(node, "name"), line});
  } else if (is(node, "group")) {
    cx.checkAttributes(node, {"groupId", "name"});
    clip.groups.push_back(GroupDoc{cx.integer(node, "groupId", 0), cx.text(node, "name"), line});
  } else if (is(node, "node")) {
    cx.checkAttributes(node, {"name", "groupId", "skinId", "drwId"});
    StageNodeDoc doc;
    doc.name = cx.text(node, "name", true);
    doc.groupId = cx.integer(node, "groupId", 0);
    doc.skinIds = readSkinList(cx, node);
    doc.drwId = cx.integer(node, "drwId", -1);
    doc.line = line;
    clip.nodes.push_back(std::move(doc));
  } else {
    cx.warnUnknownElement(node);
  }
}

ClipDoc readClip(Context& cx, pugi::xml_node node, ClipKind kind, std::vector<ClipDoc>& nested) {
  ClipDoc clip;
  clip.kind = kind;
  clip.line = cx.line(node);
  if (kind == ClipKind::Stage) {
    cx.checkAttributes(node, {"name", "unitWidth", "unitHeight", "resolutionWidth",
                              "resolutionHeight"});
    clip.unitWidth = cx.optNumber(node, "unitWidth");
    clip.unitHeight = cx.optNumber(node, "unitHeight");
    clip.resolutionWidth = cx.optNumber(node, "resolutionWidth");
    clip.resolutionHeight = cx.optNumber(node, "resolutionHeight");
  } else {
    cx.checkAttributes(node, {"name"});
  }
  clip.name = cx.text(node, "name", true);
  for (pugi::xml_node child : cx.children(node)) {
    if (kind == ClipKind::Props) {
      if (is(child, "prop")) {
        clip.plays.push_back(readPlay(cx, child));
      } else {
        cx.warnUnknownElement(child);
      }
    } else if (is(child, "props")) {
      // A <props> written inside its <stage>: still a clip of its own, listed after the stage.
      nested.push_back(readClip(cx, child, ClipKind::Props, nested));
    } else {
      readStageChild(cx, child, clip);
    }
  }
  return clip;
}

}  // namespace

Result<StageFile> readStage(std::string_view text, const std::string& file, const LoadLimits& limits,
                            Diagnostics& diagnostics) {
  return detail::guarded<StageFile>([&]() {
    Context cx(text, file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "stages");
    cx.checkAttributes(root, {"version"});
    StageFile out;
    out.file = file;
    out.version = cx.version(root);
    for (pugi::xml_node child : cx.children(root)) {
      const bool stage = is(child, "stage");
      if (!stage && !is(child, "props")) {
        cx.warnUnknownElement(child);
        continue;
      }
      std::vector<ClipDoc> nested;
      out.clips.push_back(readClip(cx, child, stage ? ClipKind::Stage : ClipKind::Props, nested));
      for (ClipDoc& clip : nested) out.clips.push_back(std::move(clip));
    }
    return out;
  });
}

}  // namespace hrt::xml
