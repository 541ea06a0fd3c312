#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <filesystem>

#include "commands.hpp"
#include "hrt/open.hpp"
#include "load_or_report.hpp"
#include "model_names.hpp"

namespace hrt::cli {

namespace {

struct InfoArgs {
  std::string input;
  bool clipsOnly = false;
};

std::string s(const Project& p, StringRef r) { return std::string(p.str(r)); }

int runInfo(const InfoArgs& args) {
  auto loaded = loadOrReport(args.input);
  if (!loaded) return kExitFailure;
  const Project& p = *loaded->project;
  if (args.clipsOnly) {
    for (const Clip& c : p.clips) std::printf("%s\n", s(p, c.name).c_str());
    return kExitOk;
  }
  std::printf("export: %s\n", args.input.c_str());
  if (const std::optional<FormatVersion> version = compiledFileVersion(args.input)) {
    std::error_code ec;
    bool embedded = !p.sheets.empty();
    for (const Sheet& sh : p.sheets) embedded = embedded && sh.image.count > 0;
    std::printf("compiled hrt file, format %u.%u, %ju bytes; textures %s\n", version->major, version->minor,
                static_cast<uintmax_t>(std::filesystem::file_size(args.input, ec)),
                embedded ? "embedded" : ("read from " + p.origin).c_str());
  }
  std::printf("clips: %zu\n", p.clips.size());
  for (const Clip& c : p.clips) {
    std::printf("  %-6s %-32s length %g", c.kind == ClipKind::Props ? "props" : "stage",
                ("'" + s(p, c.name) + "'").c_str(), static_cast<double>(c.length));
    if (c.framerate > 0) std::printf(", %g fps", static_cast<double>(c.framerate));
    std::printf(", %u play(s)\n", c.plays.count);
    for (Index i = c.plays.first; i < c.plays.end(); ++i) {
      const Play& pl = p.plays[i];
      const Binding& b = p.bindings[pl.binding];
      std::printf("    play '%s': skeleton '%s', animation '%s', drawings '%s'\n", s(p, pl.name).c_str(),
                  s(p, p.skeletons[b.skeleton].name).c_str(),
                  b.animation == kNoIndex ? "-" : s(p, p.animations[b.animation].name).c_str(),
                  b.drawingAnimation == kNoIndex ? "-" : s(p, p.drawingAnimations[b.drawingAnimation].name).c_str());
    }
    for (Index i = c.sounds.first; i < c.sounds.end(); ++i) {
      std::printf("    sound '%s' at frame %g\n", s(p, p.sounds[i].path).c_str(), static_cast<double>(p.sounds[i].time));
    }
    for (Index i = c.anchors.first; i < c.anchors.end(); ++i) {
      std::printf("    anchor '%s' (play '%s')\n", s(p, p.anchors[i].node).c_str(), s(p, p.anchors[i].play).c_str());
    }
    for (Index i = c.metas.first; i < c.metas.end(); ++i) {
      const Meta& m = p.metas[i];
      std::printf("    meta %s = '%s'%s\n", s(p, m.name).c_str(), s(p, m.value).c_str(),
                  m.node.size ? (" (node '" + s(p, m.node) + "')").c_str() : "");
    }
    if (c.groups.count || c.skins.count) {
      std::printf("    skins:");
      for (Index i = c.skins.first; i < c.skins.end(); ++i) std::printf(" %d=%s", p.skins[i].id, s(p, p.skins[i].name).c_str());
      std::printf("\n    groups:");
      for (Index i = c.groups.first; i < c.groups.end(); ++i) std::printf(" %d=%s", p.groups[i].id, s(p, p.groups[i].name).c_str());
      std::printf("\n");
    }
  }
  std::printf("skeletons: %zu\n", p.skeletons.size());
  for (const Skeleton& sk : p.skeletons) {
    std::map<std::string, int> kinds;
    for (Index i = sk.nodes.first; i < sk.nodes.end(); ++i) kinds[tools::nodeKindName(p.nodes[i].kind)]++;
    std::printf("  '%s': %u nodes (", s(p, sk.name).c_str(), sk.nodes.count);
    bool first = true;
    for (const auto& [k, n] : kinds) {
      std::printf("%s%s %d", first ? "" : ", ", k.c_str(), n);
      first = false;
    }
    std::printf(")\n");
  }
  int byKind[4] = {};
  for (const Curve& c : p.curves) byKind[static_cast<int>(c.kind)]++;
  std::printf("animations: %zu, curves: %zu (bezier %d, linear %d, catmull %d, pivot %d)\n", p.animations.size(),
              p.curves.size(), byKind[0], byKind[1], byKind[2], byKind[3]);
  std::printf("drawing animations: %zu, exposures: %zu\n", p.drawingAnimations.size(), p.exposures.size());
  std::printf("sprite sheets: %zu\n", p.sheetGroups.size());
  for (const SheetGroup& g : p.sheetGroups) {
    std::printf("  '%s':", s(p, g.name).c_str());
    for (Index i = g.sheets.first; i < g.sheets.end(); ++i) {
      const Sheet& sh = p.sheets[i];
      uint32_t sprites = 0;
      for (Index k = 0; k < sh.spriteOfKey.count; ++k) sprites += p.spriteSlots[sh.spriteOfKey.first + k] != kNoIndex;
      const size_t pages = p.texturesOf(i).size();
      const std::string paged = pages > 1 ? ", " + std::to_string(pages) + " texture pages" : "";
      std::printf(" %s %dx%d (%u sprites%s%s)%s", s(p, sh.resolution).c_str(), sh.width, sh.height, sprites,
                  sh.packed ? ", packed" : "", paged.c_str(), i + 1 < g.sheets.end() ? "," : "");
    }
    std::printf("\n");
  }
  if (!loaded->diagnostics.empty()) {
    std::printf("warnings: %zu (run hrt validate for the list)\n", loaded->diagnostics.size());
  }
  return kExitOk;
}


const RegisterCommand kInfo{{10, "info", "Summarise an export: clips, skeletons, curves, sheets", [](CLI::App& cmd) {
  auto args = std::make_shared<InfoArgs>();
  addExportArgument(cmd, args->input);
  cmd.add_flag("--clips", args->clipsOnly, "print only the clip names, one per line");
  return std::function<int()>([args] { return runInfo(*args); });
}}};

}  // namespace

}  // namespace hrt::cli
