#include "compile/project_compiler.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "compile/channel_binder.hpp"
#include "compile/curve_compiler.hpp"
#include "compile/skeleton_builder.hpp"
#include "compile/string_table.hpp"
#include "compile/to_float.hpp"
#include "model/relative_path.hpp"
#include "model/affine.hpp"

namespace hrt::compile {

namespace {

bool receivesDrawings(NodeKind k) {
  // Pegs and bones get an empty drawing sequence at build time (reference §6), so they never
  // receive drawings.
  return k != NodeKind::Peg && k != NodeKind::Bone;
}

class Compiler {
 public:
  Compiler(const ExportDocuments& docs, const LoadLimits& limits, Diagnostics& diagnostics)
      : docs_(docs), limits_(limits), diagnostics_(diagnostics), strings_(project_.strings) {}

  Result<ProjectData> run() {
    compileSkeletons();
    compileAnimations();
    compileSheets();
    compileDrawingAnimations();
    compileClips();
    fillSpriteSlots();
    if (firstError_) return *firstError_;
    return std::move(project_);
  }

 private:
  void error(ErrorCode code, const std::string& file, uint32_t line, std::string message) {
    diagnostics_.push_back({Severity::Error, {file, line, -1}, message});
    if (!firstError_) firstError_ = makeError(code, file, line, std::move(message));
  }
  void warn(const std::string& file, uint32_t line, std::string message) {
    diagnostics_.push_back({Severity::Warning, {file, line, -1}, std::move(message)});
  }

  void compileSkeletons() {
    const std::string& file = docs_.skeletons.file;
    for (const auto& doc : docs_.skeletons.skeletons) {
      if (skeletonByName_.count(doc.name)) {
        warn(file, doc.line, "duplicate skeleton '" + doc.name + "': the first one is used");
        continue;
      }
      Status s = buildSkeleton(doc, file, limits_, strings_, project_, diagnostics_);
      if (!s) {
        error(s.error().code, s.error().where.file, s.error().where.line, s.error().message);
        continue;
      }
      skeletonByName_.emplace(doc.name, static_cast<Index>(project_.skeletons.size() - 1));
    }
  }

  void compileAnimations() {
    for (const auto& doc : docs_.animations.animations) {
      if (animationByName_.count(doc.name)) {
        warn(docs_.animations.file, doc.line, "duplicate animation '" + doc.name + "': the first one is used");
        continue;
      }
      Animation anim;
      anim.name = strings_.add(doc.name);
      anim.curves.first = static_cast<Index>(project_.curves.size());
      for (const auto& section : doc.sections) {
        for (const auto& tv : section.timedValues) compileCurve(tv, strings_, points_, project_);
      }
      anim.curves.count = static_cast<uint32_t>(project_.curves.size() - anim.curves.first);
      animationByName_.emplace(doc.name, static_cast<Index>(project_.animations.size()));
      animationDocs_.push_back(&doc);
      project_.animations.push_back(anim);
    }
  }

  Index sheetGroupFor(const std::string& name) {
    auto it = sheetGroupByName_.find(name);
    if (it != sheetGroupByName_.end()) return it->second;
    SheetGroup g;
    g.name = strings_.add(name);
    Index index = static_cast<Index>(project_.sheetGroups.size());
    project_.sheetGroups.push_back(g);
    groupKeys_.emplace_back();
    groupSheetDocs_.emplace_back();
    sheetGroupByName_.emplace(name, index);
    return index;
  }

  Index keyFor(Index group, const std::string& spriteName) {
    auto& keys = groupKeys_[group];
    auto it = keys.find(spriteName);
    if (it != keys.end()) return it->second;
    Index key = project_.sheetGroups[group].keyCount++;
    keys.emplace(spriteName, key);
    return key;
  }

  void compileSheets() {
    const std::string& file = docs_.spriteSheets.file;
    for (const auto& sheet : docs_.spriteSheets.sheets) {
      Index g = sheetGroupFor(sheet.name);
      for (const xml::SpriteSheetDoc* other : groupSheetDocs_[g]) {
        if (other->resolution == sheet.resolution) {
          warn(file, sheet.line, "sheet '" + sheet.name + "' lists resolution '" + sheet.resolution +
                                     "' twice: the first one is used");
        }
      }
      groupSheetDocs_[g].push_back(&sheet);
      for (const auto& sprite : sheet.sprites) {
        if (sprite.rectValid) keyFor(g, sprite.name);
      }
    }
  }

  // Exposure frames at which this node first draws each sprite: bone weights are computed there
  // (reference §10; per node, as playing the clip from frame 1 would meet them). Exposure i is
  // first shown at the first whole frame of [frame, frame + repeat) that no earlier exposure
  // covers (or at its own frame when there is none); a sprite's weight frame is the earliest over
  // its exposures. The whole frames covered so far are kept as disjoint intervals, merged when
  // they touch, so each exposure costs O(log n) and a drawing O(n log n).
  static void assignWeightFrames(Exposure* e, uint32_t count) {
    std::map<double, double> covered;   // first whole frame → one past the last
    for (uint32_t i = 0; i < count; ++i) {
      double begin = std::ceil(static_cast<double>(e[i].frame));
      double end = std::ceil(static_cast<double>(e[i].frame) + e[i].repeat);   // whole f < frame + repeat
      float first = -1;
      if (begin < end) {
        double f = begin;
        auto it = covered.upper_bound(f);
        if (it != covered.begin() && std::prev(it)->second > f) f = std::prev(it)->second;   // inside an interval
        if (f < end) first = static_cast<float>(f);
        // Add [begin, end), merging every interval it overlaps or touches.
        auto from = covered.upper_bound(begin);
        if (from != covered.begin() && std::prev(from)->second >= begin) --from;
        auto to = from;
        while (to != covered.end() && to->first <= end) {
          begin = std::min(begin, to->first);
          end = std::max(end, to->second);
          ++to;
        }
        covered.erase(from, to);
        covered.emplace(begin, end);
      }
      e[i].weightFrame = first < 0 ? e[i].frame : first;
    }
    std::unordered_map<Index, float> earliest;
    for (uint32_t i = 0; i < count; ++i) {
      auto [it, added] = earliest.try_emplace(e[i].spriteKey, e[i].weightFrame);
      if (!added) it->second = std::min(it->second, e[i].weightFrame);
    }
    for (uint32_t i = 0; i < count; ++i) e[i].weightFrame = earliest[e[i].spriteKey];
  }

  void compileDrawingAnimations() {
    const std::string& file = docs_.drawingAnimations.file;
    for (const auto& doc : docs_.drawingAnimations.drawingAnimations) {
      if (drawingAnimationByName_.count(doc.name)) {
        warn(file, doc.line, "duplicate drawing animation '" + doc.name + "': the first one is used");
        continue;
      }
      DrawingAnimation da;
      da.name = strings_.add(doc.name);
      if (!doc.spriteSheet) {
        warn(file, doc.line, "drawing animation '" + doc.name + "' has no spritesheet: it draws nothing");
      } else {
        da.sheetGroup = sheetGroupFor(*doc.spriteSheet);
        if (groupSheetDocs_[da.sheetGroup].empty()) {
          warn(file, doc.line, "drawing animation '" + doc.name + "' uses sprite sheet '" +
                                   *doc.spriteSheet + "', which no sheet provides");
        }
        for (const auto& drawing : doc.drawings) {
          for (const auto& drw : drawing.drws) {
            auto& keys = groupKeys_[da.sheetGroup];
            if (!keys.count(drw.name) && !groupSheetDocs_[da.sheetGroup].empty()) {
              warn(file, drw.line, "sprite '" + drw.name + "' is in no resolution of sheet '" +
                                       *doc.spriteSheet + "'");
            }
            keyFor(da.sheetGroup, drw.name);
          }
        }
      }
      drawingAnimationByName_.emplace(doc.name, static_cast<Index>(project_.drawingAnimations.size()));
      drawingAnimationDocs_.push_back(&doc);
      project_.drawingAnimations.push_back(da);
    }
  }

  // Drawing sequences of one (skeleton, drawing animation) pair (reference §7).
  void bindDrawings(Index skeletonIndex, Index drawingAnimation, Index firstSlot) {
    const Skeleton& sk = project_.skeletons[skeletonIndex];
    for (uint32_t i = 0; i < sk.nodes.count; ++i) project_.nodeDrawings[firstSlot + i] = Range{};
    if (drawingAnimation == kNoIndex) return;
    const DrawingAnimation& da = project_.drawingAnimations[drawingAnimation];
    if (da.sheetGroup == kNoIndex) return;
    const xml::DrawingAnimationDoc& doc = *drawingAnimationDocs_[drawingAnimation];
    std::unordered_multimap<std::string_view, uint32_t> nodesByName;
    for (uint32_t i = 0; i < sk.nodes.count; ++i) {
      nodesByName.emplace(project_.str(project_.nodes[sk.nodes.first + i].name), i);
    }
    std::vector<uint8_t> hasSequence(sk.nodes.count, 0);
    for (uint32_t i = 0; i < sk.nodes.count; ++i) {
      hasSequence[i] = receivesDrawings(project_.nodes[sk.nodes.first + i].kind) ? 0 : 1;
    }
    for (const auto& drawing : doc.drawings) {
      std::vector<uint32_t> targets;
      auto [b, e] = nodesByName.equal_range(drawing.node);
      for (auto it = b; it != e; ++it) {
        if (!hasSequence[it->second]) targets.push_back(it->second);
      }
      if (b == e) {
        warn(docs_.drawingAnimations.file, drawing.line,
             "drawing names node '" + drawing.node + "', which skeleton '" +
                 std::string(project_.str(sk.name)) + "' does not have");
        continue;
      }
      if (targets.empty()) continue;   // a second <drawing> for a node is ignored
      Range seq{static_cast<Index>(project_.exposures.size()), 0};
      for (const auto& drw : drawing.drws) {
        if (drw.frame + drw.repeat > limits_.maxFrame) {
          error(ErrorCode::Limit, docs_.drawingAnimations.file, drw.line,
                "exposure of '" + drw.name + "' ends after frame " + std::to_string(limits_.maxFrame) +
                    " (the limit)");
          continue;
        }
        Exposure ex{};
        ex.frame = toFloat(drw.frame);
        ex.repeat = toFloat(drw.repeat);
        ex.spriteKey = keyFor(da.sheetGroup, drw.name);
        ex.skinId = drw.skinId ? *drw.skinId : -1;
        project_.exposures.push_back(ex);
        ++seq.count;
      }
      assignWeightFrames(project_.exposures.data() + seq.first, seq.count);
      for (uint32_t t : targets) {
        project_.nodeDrawings[firstSlot + t] = seq;
        hasSequence[t] = 1;
      }
    }
  }

  Index bindingFor(const xml::PlayDoc& play, const std::string& file) {
    auto sk = skeletonByName_.find(play.skeleton);
    if (sk == skeletonByName_.end()) {
      error(ErrorCode::Inconsistent, file, play.line, "play '" + play.name + "' names skeleton '" + play.skeleton +
                                 "', which skeleton.xml does not define");
      return kNoIndex;
    }
    Index anim = kNoIndex, drawing = kNoIndex;
    if (auto it = animationByName_.find(play.animation); it != animationByName_.end()) {
      anim = it->second;
    } else {
      error(ErrorCode::Inconsistent, file, play.line, "play '" + play.name + "' names animation '" + play.animation +
                                 "', which animation.xml does not define");
    }
    if (auto it = drawingAnimationByName_.find(play.drawingAnimation); it != drawingAnimationByName_.end()) {
      drawing = it->second;
    } else {
      error(ErrorCode::Inconsistent, file, play.line, "play '" + play.name + "' names drawing animation '" +
                                 play.drawingAnimation + "', which drawingAnimation.xml does not define");
    }
    auto key = std::make_tuple(sk->second, anim, drawing);
    if (auto it = bindingByKey_.find(key); it != bindingByKey_.end()) return it->second;

    const Skeleton& skeleton = project_.skeletons[sk->second];
    Binding b;
    b.skeleton = sk->second;
    b.animation = anim;
    b.drawingAnimation = drawing;
    b.sheetGroup = drawing == kNoIndex ? kNoIndex : project_.drawingAnimations[drawing].sheetGroup;
    b.channelSetOfNode = static_cast<Index>(project_.nodeChannelSets.size());
    project_.nodeChannelSets.resize(project_.nodeChannelSets.size() + skeleton.nodes.count, kNoIndex);
    if (anim != kNoIndex) {
      bindChannels(*animationDocs_[anim], docs_.animations.file, project_.animations[anim].curves.first,
                   skeleton, b.channelSetOfNode, project_, diagnostics_);
    }
    b.drawingOfNode = static_cast<Index>(project_.nodeDrawings.size());
    project_.nodeDrawings.resize(project_.nodeDrawings.size() + skeleton.nodes.count);
    bindDrawings(sk->second, drawing, b.drawingOfNode);
    Index index = static_cast<Index>(project_.bindings.size());
    project_.bindings.push_back(b);
    bindingByKey_.emplace(key, index);
    return index;
  }

  void compileClips() {
    const std::string& file = docs_.stage.file;
    std::unordered_map<std::string, int> clipNames;
    for (const auto& doc : docs_.stage.clips) {
      if (clipNames[doc.name]++ > 0) {
        warn(file, doc.line, "duplicate clip name '" + doc.name + "': the first one is found by name");
      }
      Clip clip;
      clip.name = strings_.add(doc.name);
      clip.kind = doc.kind == xml::ClipKind::Props ? ClipKind::Props : ClipKind::Stage;
      clip.unitWidth = toFloat(doc.unitWidth.value_or(0));
      clip.unitHeight = toFloat(doc.unitHeight.value_or(0));
      clip.resolutionWidth = toFloat(doc.resolutionWidth.value_or(0));
      clip.resolutionHeight = toFloat(doc.resolutionHeight.value_or(0));

      clip.skins.first = static_cast<Index>(project_.skins.size());
      for (const auto& s : doc.skins) project_.skins.push_back({s.id, strings_.add(s.name)});
      clip.skins.count = static_cast<uint32_t>(doc.skins.size());
      clip.groups.first = static_cast<Index>(project_.groups.size());
      for (const auto& g : doc.groups) project_.groups.push_back({g.id, strings_.add(g.name)});
      clip.groups.count = static_cast<uint32_t>(doc.groups.size());
      std::unordered_map<std::string, Index> groupOfNodeName;
      for (const auto& n : doc.nodes) {
        if (n.groupId == 0) continue;
        Index g = kNoIndex;
        for (uint32_t i = 0; i < clip.groups.count; ++i) {
          if (project_.groups[clip.groups.first + i].id == n.groupId) g = clip.groups.first + i;
        }
        if (g == kNoIndex) {
          warn(file, n.line, "node '" + n.name + "' names skin group " + std::to_string(n.groupId) +
                                 ", which the clip does not declare");
          continue;
        }
        groupOfNodeName.emplace(n.name, g);
      }

      clip.plays.first = static_cast<Index>(project_.plays.size());
      float length = 0;
      for (const auto& p : doc.plays) {
        Index binding = bindingFor(p, file);
        if (binding == kNoIndex) continue;
        Play play;
        play.name = strings_.add(p.name);
        play.binding = binding;
        play.framerate = toFloat(p.framerate.value_or(0));
        play.markerLength = toFloat(p.markerLength.value_or(0));
        if (clip.framerate == 0) clip.framerate = play.framerate;
        const Binding& b = project_.bindings[binding];
        const Skeleton& sk = project_.skeletons[b.skeleton];
        play.groupOfNode = static_cast<Index>(project_.nodeGroups.size());
        for (uint32_t i = 0; i < sk.nodes.count; ++i) {
          auto it = groupOfNodeName.find(std::string(project_.str(project_.nodes[sk.nodes.first + i].name)));
          project_.nodeGroups.push_back(it == groupOfNodeName.end() ? kNoIndex : it->second);
          const Range r = project_.nodeDrawings[b.drawingOfNode + i];
          for (uint32_t k = 0; k < r.count; ++k) {
            const Exposure& e = project_.exposures[r.first + k];
            length = std::max(length, e.frame + e.repeat - 1.0f);
          }
        }
        project_.plays.push_back(play);
      }
      clip.plays.count = static_cast<uint32_t>(project_.plays.size() - clip.plays.first);
      clip.length = length;

      clip.sounds.first = static_cast<Index>(project_.sounds.size());
      for (const auto& s : doc.sounds) {
        // Like every path an export names, a sound's file stays inside the export.
        const std::optional<std::string> path = model::normalizeRelativePath("audio/" + s.name);
        if (!path || path->rfind("audio/", 0) != 0) {
          error(ErrorCode::Inconsistent, docs_.stage.file, s.line, "sound '" + s.name + "' names a file outside the export's audio folder");
          continue;
        }
        project_.sounds.push_back({strings_.add(s.name), strings_.add(*path), toFloat(s.time)});
      }
      clip.sounds.count = static_cast<uint32_t>(project_.sounds.size()) - clip.sounds.first;
      clip.anchors.first = static_cast<Index>(project_.anchors.size());
      for (const auto& a : doc.anchors) project_.anchors.push_back({strings_.add(a.node), strings_.add(a.play)});
      clip.anchors.count = static_cast<uint32_t>(doc.anchors.size());
      clip.metas.first = static_cast<Index>(project_.metas.size());
      for (const auto& m : doc.metas) {
        project_.metas.push_back({strings_.add(m.name), strings_.add(m.value), strings_.add(m.node), strings_.add(m.play)});
      }
      clip.metas.count = static_cast<uint32_t>(doc.metas.size());
      project_.clips.push_back(clip);
    }
  }

  void fillSpriteSlots() {
    const std::string& file = docs_.spriteSheets.file;
    for (Index g = 0; g < project_.sheetGroups.size(); ++g) {
      SheetGroup& group = project_.sheetGroups[g];
      group.sheets.first = static_cast<Index>(project_.sheets.size());
      for (const xml::SpriteSheetDoc* doc : groupSheetDocs_[g]) {
        Sheet sheet;
        sheet.resolution = strings_.add(doc->resolution);
        sheet.filename = strings_.add(doc->filename);
        sheet.width = doc->width.value_or(0);
        sheet.height = doc->height.value_or(0);
        const auto side = static_cast<int64_t>(limits_.maxImageSide);
        if (sheet.width < 0 || sheet.height < 0 || sheet.width > side || sheet.height > side) {
          error(ErrorCode::Limit, file, doc->line, "sheet '" + doc->name + "' (" + doc->resolution + ") is " +
                                     std::to_string(sheet.width) + "x" + std::to_string(sheet.height) +
                                     ", beyond the limit of " + std::to_string(side) + " pixels a side");
          sheet.width = sheet.height = 0;
        }
        sheet.packed = doc->packed ? 1 : 0;
        sheet.spriteOfKey = {static_cast<Index>(project_.spriteSlots.size()), group.keyCount};
        project_.spriteSlots.resize(project_.spriteSlots.size() + group.keyCount, kNoIndex);
        for (const auto& s : doc->sprites) {
          if (!s.rectValid) continue;
          const std::string& where = s.file.empty() ? file : s.file;
          if (s.x < 0 || s.y < 0 || s.w < 0 || s.h < 0 || s.w > side || s.h > side ||
              (sheet.width > 0 && int64_t{s.x} + s.w > sheet.width) ||
              (sheet.height > 0 && int64_t{s.y} + s.h > sheet.height)) {
            error(ErrorCode::Inconsistent, where, s.line, "sprite '" + s.name + "' rect " + std::to_string(s.x) + "," +
                                     std::to_string(s.y) + "," + std::to_string(s.w) + "," +
                                     std::to_string(s.h) + " lies outside its " +
                                     std::to_string(sheet.width) + "x" + std::to_string(sheet.height) +
                                     " sheet");
            continue;
          }
          Sprite sp{};
          sp.name = strings_.add(s.name);
          sp.x = s.x;
          sp.y = s.y;
          sp.w = s.w;
          sp.h = s.h;
          sp.offsetX = s.offsetX;
          sp.offsetY = s.offsetY;
          sp.scaleX = s.scaleX;
          sp.scaleY = s.scaleY;
          sp.angleDegrees = s.angleDegrees;
          sp.local = model::spriteLocal(s.offsetX, s.offsetY, s.scaleX, s.scaleY, s.angleDegrees);
          sp.sourceImage = strings_.add(s.sourceImage);
          sp.sourceX = s.sourceX;
          sp.sourceY = s.sourceY;
          Index key = groupKeys_[g].at(s.name);
          // A later duplicate overwrites an earlier one (reference §8).
          project_.spriteSlots[sheet.spriteOfKey.first + key] = static_cast<Index>(project_.sprites.size());
          project_.sprites.push_back(sp);
        }
        project_.sheets.push_back(sheet);
      }
      group.sheets.count = static_cast<uint32_t>(project_.sheets.size() - group.sheets.first);
    }
  }

  const ExportDocuments& docs_;
  const LoadLimits& limits_;
  Diagnostics& diagnostics_;
  ProjectData project_;
  StringTable strings_;
  PointPool points_;
  std::optional<Error> firstError_;
  std::unordered_map<std::string, Index> skeletonByName_, animationByName_, drawingAnimationByName_,
      sheetGroupByName_;
  std::vector<const xml::AnimationDoc*> animationDocs_;
  std::vector<const xml::DrawingAnimationDoc*> drawingAnimationDocs_;
  std::vector<std::unordered_map<std::string, Index>> groupKeys_;
  std::vector<std::vector<const xml::SpriteSheetDoc*>> groupSheetDocs_;
  std::map<std::tuple<Index, Index, Index>, Index> bindingByKey_;
};

}  // namespace

Result<ProjectData> compileProject(const ExportDocuments& docs, const LoadLimits& limits,
                               Diagnostics& diagnostics) {
  return Compiler(docs, limits, diagnostics).run();
}

}  // namespace hrt::compile
