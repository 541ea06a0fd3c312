#include "compile/clip_selection.hpp"

#include <algorithm>

namespace hrt::compile {

namespace {

constexpr size_t kListedClips = 20;     // an export with hundreds of clips gets a short message
constexpr size_t kQuotedChars = 80;     // the caller's name as given, cut

std::string quoted(const std::string& name) {
  return "'" + (name.size() <= kQuotedChars ? name : name.substr(0, kQuotedChars) + "...") + "'";
}

Error unknownClip(const xml::StageFile& stage, const std::string& name) {
  std::string known;
  for (size_t i = 0; i < stage.clips.size() && i < kListedClips; ++i) {
    known += (i == 0 ? "" : ", ") + quoted(stage.clips[i].name);
  }
  if (stage.clips.size() > kListedClips) known += ", ... (" + std::to_string(stage.clips.size()) + " in all)";
  return makeError(ErrorCode::NotFound, stage.file, 0,
                   "no clip named " + quoted(name) +
                       (stage.clips.empty() ? std::string("; the file has no clips") : "; its clips are " + known));
}

}  // namespace

Result<ClipSelection> selectClips(xml::StageFile& stage, const std::vector<std::string>& names) {
  const xml::NameSet wanted(names.begin(), names.end());
  for (const std::string& name : wanted) {
    const bool present = std::any_of(stage.clips.begin(), stage.clips.end(),
                                     [&](const xml::ClipDoc& clip) { return clip.name == name; });
    if (!present) return unknownClip(stage, name);
  }
  std::erase_if(stage.clips, [&](const xml::ClipDoc& clip) { return !wanted.contains(clip.name); });
  ClipSelection selection;
  for (const xml::ClipDoc& clip : stage.clips) {
    for (const xml::PlayDoc& play : clip.plays) {
      selection.skeletons.insert(play.skeleton);
      selection.animations.insert(play.animation);
      selection.drawingAnimations.insert(play.drawingAnimation);
    }
  }
  return selection;
}

xml::NameSet sheetsNamedBy(const xml::DrawingAnimationFile& drawingAnimations) {
  xml::NameSet sheets;
  for (const xml::DrawingAnimationDoc& doc : drawingAnimations.drawingAnimations) {
    if (doc.spriteSheet) sheets.insert(*doc.spriteSheet);
  }
  return sheets;
}

}  // namespace hrt::compile
