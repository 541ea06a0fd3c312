// Every StringRef of the model, for code that rewrites the string table. A struct of
// include/hrt/project.hpp that gains a StringRef field must be added here.
#pragma once

#include "model/project_data.hpp"

namespace hrt::model {

template <class F>
void forEachStringRef(ProjectData& d, F&& f) {
  for (Clip& x : d.clips) f(x.name);
  for (Play& x : d.plays) f(x.name);
  for (Sound& x : d.sounds) f(x.name), f(x.path);
  for (Anchor& x : d.anchors) f(x.node), f(x.play);
  for (Meta& x : d.metas) f(x.name), f(x.value), f(x.node), f(x.play);
  for (Skin& x : d.skins) f(x.name);
  for (Group& x : d.groups) f(x.name);
  for (Skeleton& x : d.skeletons) f(x.name);
  for (SkeletonNode& x : d.nodes) f(x.name);
  for (Animation& x : d.animations) f(x.name);
  for (Curve& x : d.curves) f(x.name);
  for (DrawingAnimation& x : d.drawingAnimations) f(x.name);
  for (SheetGroup& x : d.sheetGroups) f(x.name);
  for (Sheet& x : d.sheets) f(x.resolution), f(x.filename);
  for (Sprite& x : d.sprites) f(x.name), f(x.sourceImage);
}

}  // namespace hrt::model
