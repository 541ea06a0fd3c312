// skeleton.xml: <skeletons> → <skeleton name> → <nodes>, <links> (reference-behaviour.md §6).
// Nodes and links are kept as written; building the tree is compile's work.
#include <array>
#include <cstring>

#include "xml/left_out_elements.hpp"
#include "xml/readers.hpp"
#include "xml/xml_support.hpp"

namespace hrt::xml {

namespace {

using detail::Context;

constexpr std::array<const char*, 8> kNodeTags = {"peg",    "read",          "bone",  "cutter",
                                                  "inverseCutter", "matte", "deform",
                                                  "deformRoot"};

bool is(pugi::xml_node node, const char* name) { return std::strcmp(node.name(), name) == 0; }

bool isKnownNodeTag(pugi::xml_node node) {
  for (const char* tag : kNodeTags) {
    if (is(node, tag)) return true;
  }
  return false;
}

void readNodes(Context& cx, pugi::xml_node nodes, SkeletonDoc& skeleton) {
  cx.checkAttributes(nodes, {});
  for (pugi::xml_node node : cx.children(nodes)) {
    if (!isKnownNodeTag(node)) {
      // Kept anyway (e.g. <kinematic>): compile decides what an unknown node type means.
      cx.warn(node, "unknown skeleton node type <" + std::string(node.name()) +
                        "> (kept; the reference runtime ignores it)");
    }
    if (skeleton.nodes.size() >= cx.limits().maxNodesPerSkeleton) {
      cx.failLimit(node, "skeleton '" + skeleton.name + "' has more than " +
                        std::to_string(cx.limits().maxNodesPerSkeleton) + " nodes");
    }
    // Only <read> carries a visibility flag; other tags accept just id and name.
    if (is(node, "read")) {
      cx.checkAttributes(node, {"id", "name", "visible"});
    } else {
      cx.checkAttributes(node, {"id", "name"});
    }
    SkeletonNodeDoc doc;
    doc.tag = node.name();
    doc.id = cx.optText(node, "id");
    doc.name = cx.text(node, "name", true);
    if (const pugi::xml_attribute visible = node.attribute("visible")) {
      if (std::strcmp(visible.value(), "true") == 0) {
        doc.visible = true;
      } else if (std::strcmp(visible.value(), "false") == 0) {
        doc.visible = false;
      } else {
        cx.warn(node, "attribute 'visible' of <" + doc.tag + "> is neither 'true' nor 'false': " +
                          Context::quote(visible.value()) + "; ignored");
      }
    }
    doc.line = cx.line(node);
    skeleton.nodes.push_back(std::move(doc));
  }
}

void readLinks(Context& cx, pugi::xml_node links, SkeletonDoc& skeleton) {
  cx.checkAttributes(links, {});
  for (pugi::xml_node link : cx.children(links)) {
    if (!is(link, "link")) {
      cx.warnUnknownElement(link);
      continue;
    }
    cx.checkAttributes(link, {"in", "out", "port"});
    LinkDoc doc;
    doc.in = cx.text(link, "in", true);
    doc.out = cx.text(link, "out", true);
    doc.port = cx.optInt(link, "port");
    doc.line = cx.line(link);
    skeleton.links.push_back(std::move(doc));
  }
}

SkeletonDoc readSkeleton(Context& cx, pugi::xml_node node) {
  cx.checkAttributes(node, {"name"});
  SkeletonDoc skeleton;
  skeleton.name = cx.text(node, "name", true);
  skeleton.line = cx.line(node);
  for (pugi::xml_node child : cx.children(node)) {
    if (is(child, "nodes")) {
      readNodes(cx, child, skeleton);
    } else if (is(child, "links")) {
      readLinks(cx, child, skeleton);
    } else {
      cx.warnUnknownElement(child);
    }
  }
  return skeleton;
}

}  // namespace

Result<SkeletonFile> readSkeletons(std::string_view text, const std::string& file,
                                   const LoadLimits& limits, Diagnostics& diagnostics, const NameSet* only) {
  return detail::guarded<SkeletonFile>([&]() {
    std::string cut;   // with `only`: the text without the elements it leaves out
    Context cx(detail::textToParse(text, "skeleton", only, cut), file, limits, diagnostics);
    pugi::xml_document doc;
    const pugi::xml_node root = cx.parseRoot(doc, "skeletons");
    cx.checkAttributes(root, {"version", "tgspath"});
    SkeletonFile out;
    out.file = file;
    out.version = cx.version(root);
    out.tgsPath = cx.optText(root, "tgspath");
    for (pugi::xml_node child : cx.children(root)) {
      if (is(child, "skeleton")) {
        if (detail::leftOut(only, child)) continue;
        out.skeletons.push_back(readSkeleton(cx, child));
      } else {
        cx.warnUnknownElement(child);
      }
    }
    return out;
  });
}

}  // namespace hrt::xml
