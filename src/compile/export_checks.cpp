#include "compile/export_checks.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <unordered_set>

namespace hrt::compile {

namespace {

constexpr size_t kNamesShown = 3;   // names quoted in a summary; the rest are counted

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void error(Diagnostics& out, const std::string& file, uint32_t line, std::string message) {
  out.push_back({Severity::Error, {file, line, -1}, std::move(message)});
}

// Timed links are bound only by a <timedvalues> after their <attrlinks> and before the next one
// (reference §2): whatever is still pending then is a link to no curve.
void checkUnboundLinks(const xml::AnimationFile& file, Diagnostics& out) {
  size_t count = 0;
  uint32_t firstLine = 0;
  std::string names;
  auto flush = [&](std::unordered_set<std::string_view>& pending,
                   const xml::AnimationSection& section) {
    for (const xml::AttrLinkDoc& link : section.attrLinks) {
      if (!link.timedValue || pending.count(*link.timedValue) == 0) continue;
      pending.erase(*link.timedValue);   // one report per name and section
      if (count == 0) firstLine = link.line;
      if (count < kNamesShown) names += (count ? ", '" : "'") + *link.timedValue + "'";
      ++count;
    }
  };
  for (const xml::AnimationDoc& animation : file.animations) {
    std::unordered_set<std::string_view> pending;
    const xml::AnimationSection* links = nullptr;
    for (const xml::AnimationSection& section : animation.sections) {
      if (section.kind == xml::AnimationSection::Kind::AttrLinks) {
        if (links) flush(pending, *links);
        pending.clear();
        links = &section;
        for (const xml::AttrLinkDoc& link : section.attrLinks) {
          if (link.timedValue) pending.insert(*link.timedValue);
        }
      } else {
        for (const xml::TimedValueDoc& tv : section.timedValues) pending.erase(tv.name);
      }
    }
    if (links) flush(pending, *links);
  }
  if (count == 0) return;
  out.push_back({Severity::Warning, {file.file, firstLine, -1},
                 std::to_string(count) +
                     (count == 1 ? " attrlink names a timedvalue that no <timedvalues> after it defines: "
                                 : " attrlinks name timedvalues that no <timedvalues> after them defines: ") +
                     names + (count > kNamesShown ? ", …" : "") +
                     "; those channels keep their default values"});
}

void checkValue(const std::string& file, const xml::TimedValueDoc& tv, uint32_t line, const char* what,
                double v, Diagnostics& out) {
  if (std::fabs(v) <= kMaxPlausibleValue) return;
  error(out, file, line, "timed value '" + tv.name + "': " + what + " " + number(v) + " is beyond ±" +
                             number(kMaxPlausibleValue) + ", far outside what any export uses");
}

void checkCurves(const xml::AnimationFile& file, Diagnostics& out) {
  for (const xml::AnimationDoc& animation : file.animations) {
    for (const xml::AnimationSection& section : animation.sections) {
      for (const xml::AttrLinkDoc& link : section.attrLinks) {
        if (link.value && std::fabs(*link.value) > kMaxPlausibleValue) {
          error(out, file.file, link.line, "attrlink of '" + link.node + "' " + link.attr + ": value " +
                                               number(*link.value) + " is beyond ±" + number(kMaxPlausibleValue));
        }
      }
      for (const xml::TimedValueDoc& tv : section.timedValues) {
        const bool framed = tv.kind == xml::CurveKind::Bezier || tv.kind == xml::CurveKind::Linear;
        for (size_t i = 0; i < tv.points.size(); ++i) {
          const xml::CurvePointDoc& p = tv.points[i];
          if (framed && i > 0 && !(p.x > tv.points[i - 1].x)) {
            error(out, file.file, p.line, "timed value '" + tv.name + "': point at frame " + number(p.x) +
                                              " does not come after the previous point's frame " +
                                              number(tv.points[i - 1].x));
          }
          switch (tv.kind) {
            case xml::CurveKind::Bezier:
              checkValue(file.file, tv, p.line, "value", p.y, out);
              checkValue(file.file, tv, p.line, "left handle", p.ly, out);
              checkValue(file.file, tv, p.line, "right handle", p.ry, out);
              break;
            case xml::CurveKind::Linear:
              checkValue(file.file, tv, p.line, "value", p.y, out);
              break;
            case xml::CurveKind::Catmull:
            case xml::CurveKind::Pivot:
              checkValue(file.file, tv, p.line, "x", p.x, out);
              checkValue(file.file, tv, p.line, "y", p.y, out);
              checkValue(file.file, tv, p.line, "z", p.z, out);
              break;
          }
        }
      }
    }
  }
}

// The loader drops a sprite whose rect is not four integers with a warning, as the reference does;
// for validation that warning is an error.
void raiseBadRects(const xml::SpriteSheetFile& sheets, Diagnostics& out) {
  for (const xml::SpriteSheetDoc& sheet : sheets.sheets) {
    if (sheet.packed) continue;   // loose sprites report their own crop problems
    for (const xml::SpriteDoc& sprite : sheet.sprites) {
      if (sprite.rectValid) continue;
      const std::string& file = sprite.file.empty() ? sheets.file : sprite.file;
      bool raised = false;
      for (Diagnostic& d : out) {
        if (d.severity == Severity::Warning && d.where.file == file && d.where.line == sprite.line) {
          d.severity = Severity::Error;
          raised = true;
        }
      }
      if (!raised) error(out, file, sprite.line, "sprite '" + sprite.name + "' has no usable rect");
    }
  }
}

// Whether any exposure of the clip's plays names a sprite some resolution of its sheet has.
bool showsADrawing(const ProjectData& p, const Clip& clip) {
  for (Index pl = clip.plays.first; pl < clip.plays.end(); ++pl) {
    const Binding& b = p.bindings[p.plays[pl].binding];
    if (b.skeleton == kNoIndex || b.sheetGroup == kNoIndex) continue;
    const SheetGroup& group = p.sheetGroups[b.sheetGroup];
    for (Index n = 0; n < p.skeletons[b.skeleton].nodes.count; ++n) {
      const Range r = p.nodeDrawings[b.drawingOfNode + n];
      for (Index e = r.first; e < r.end(); ++e) {
        const Index key = p.exposures[e].spriteKey;
        for (Index s = group.sheets.first; s < group.sheets.end(); ++s) {
          const Range slots = p.sheets[s].spriteOfKey;
          if (key < slots.count && p.spriteSlots[slots.first + key] != kNoIndex) return true;
        }
      }
    }
  }
  return false;
}

void checkClipsDraw(const xml::StageFile& stage, const ProjectData& p, Diagnostics& out) {
  for (const Clip& clip : p.clips) {
    if (showsADrawing(p, clip)) continue;
    const std::string_view name = p.str(clip.name);
    uint32_t line = 0;
    for (const xml::ClipDoc& doc : stage.clips) {
      if (doc.name == name) {
        line = doc.line;
        break;
      }
    }
    out.push_back({Severity::Warning, {stage.file, line, -1},
                   std::string(clip.kind == ClipKind::Props ? "props clip '" : "clip '") + std::string(name) +
                       "' shows no drawing at any frame (no exposure names a sprite of its sheet)"});
  }
}

}  // namespace

void checkExport(const ExportDocuments& docs, const ProjectData* compiled, Diagnostics& diagnostics) {
  checkUnboundLinks(docs.animations, diagnostics);
  checkCurves(docs.animations, diagnostics);
  raiseBadRects(docs.spriteSheets, diagnostics);
  if (compiled) checkClipsDraw(docs.stage, *compiled, diagnostics);
}

}  // namespace hrt::compile
