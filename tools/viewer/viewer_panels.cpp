// The viewer's ImGui windows (viewer_panels.hpp).
#include "viewer_panels.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace hrt::viewer {

namespace {

std::string text(std::string_view s) { return std::string(s); }

// The resolution names of the sheets the current clip's plays can use, in file order.
std::vector<std::string> resolutionsOf(const Project& p, Index clip) {
  std::vector<std::string> out;
  const Clip& c = p.clips[clip];
  for (Index k = 0; k < c.plays.count; ++k) {
    const Binding& b = p.bindings[p.plays[c.plays.first + k].binding];
    if (b.sheetGroup == kNoIndex) continue;
    const SheetGroup& g = p.sheetGroups[b.sheetGroup];
    for (Index s = g.sheets.first; s < g.sheets.end(); ++s) {
      std::string r = text(p.str(p.sheets[s].resolution));
      if (std::find(out.begin(), out.end(), r) == out.end()) out.push_back(r);
    }
  }
  return out;
}

void clipList(ViewerState& st, ClipKind kind) {
  const Project& p = *st.project;
  for (Index c = 0; c < p.clips.size(); ++c) {
    if (p.clips[c].kind != kind) continue;
    const std::string name = text(p.clipName(c));
    char label[256];
    std::snprintf(label, sizeof label, "%s  (%g frames)", name.c_str(), static_cast<double>(p.clips[c].length));
    const bool current = st.stage && st.stage->clip() == c;
    if (ImGui::Selectable(label, current) && kind == ClipKind::Stage && !current) {
      const std::string error = st.stage->setClip(c, st.crossfadeSeconds);
      if (!error.empty()) st.error = "clip: " + error;
      st.selectedNode = kNoIndex;
      st.requestTextures = true;
    }
  }
}

void propControls(ViewerState& st) {
  const Project& p = *st.project;
  std::vector<Index> propsClips;
  for (Index c = 0; c < p.clips.size(); ++c) {
    if (p.clips[c].kind == ClipKind::Props) propsClips.push_back(c);
  }
  const Clip& clip = p.clips[st.stage->clip()];
  if (propsClips.empty() || clip.anchors.count == 0) {
    ImGui::TextDisabled(propsClips.empty() ? "no props clips" : "this clip has no anchors");
    return;
  }
  st.propsChoice = std::clamp(st.propsChoice, 0, static_cast<int>(propsClips.size()) - 1);
  st.anchorChoice = std::clamp(st.anchorChoice, 0, static_cast<int>(clip.anchors.count) - 1);
  const std::string propName = text(p.clipName(propsClips[st.propsChoice]));
  if (ImGui::BeginCombo("prop", propName.c_str())) {
    for (int k = 0; k < static_cast<int>(propsClips.size()); ++k) {
      if (ImGui::Selectable(text(p.clipName(propsClips[k])).c_str(), k == st.propsChoice)) st.propsChoice = k;
    }
    ImGui::EndCombo();
  }
  const std::string anchorName = text(p.str(p.anchors[clip.anchors.first + st.anchorChoice].node));
  if (ImGui::BeginCombo("anchor", anchorName.c_str())) {
    for (int k = 0; k < static_cast<int>(clip.anchors.count); ++k) {
      if (ImGui::Selectable(text(p.str(p.anchors[clip.anchors.first + k].node)).c_str(), k == st.anchorChoice)) {
        st.anchorChoice = k;
      }
    }
    ImGui::EndCombo();
  }
  if (ImGui::Button("Attach")) {
    const std::string error = st.stage->attachProp(propsClips[st.propsChoice], static_cast<Index>(st.anchorChoice));
    if (!error.empty()) st.error = "prop: " + error;
    st.requestTextures = true;   // the prop's sheets
  }
  ImGui::SameLine();
  if (ImGui::Button("Detach all")) st.stage->detachProps();
  ImGui::SameLine();
  ImGui::Text("%zu attached", st.stage->propCount());
}

void looksControls(ViewerState& st) {
  const Project& p = *st.project;
  const Index clip = st.stage->clip();
  const std::vector<std::string> resolutions = resolutionsOf(p, clip);
  const std::string current = st.stage->resolution().empty() && !resolutions.empty() ? resolutions[0] : st.stage->resolution();
  if (ImGui::BeginCombo("resolution", current.c_str())) {
    for (const std::string& r : resolutions) {
      if (ImGui::Selectable(r.c_str(), r == current)) {
        st.stage->setResolution(r);
        st.requestTextures = true;
      }
    }
    ImGui::EndCombo();
  }
  const Clip& c = p.clips[clip];
  for (Index g = 0; g < c.groups.count; ++g) {
    const std::string group = text(p.str(p.groups[c.groups.first + g].name));
    const int32_t shown = st.stage->skin(g);
    std::string shownName = "(all skins)";
    for (Index s = c.skins.first; s < c.skins.end(); ++s) {
      if (p.skins[s].id == shown) shownName = text(p.str(p.skins[s].name));
    }
    if (ImGui::BeginCombo(group.c_str(), shownName.c_str())) {
      if (ImGui::Selectable("(all skins)", shown == kAllSkins)) st.stage->setSkin(g, kAllSkins);
      for (Index s = c.skins.first; s < c.skins.end(); ++s) {
        if (ImGui::Selectable(text(p.str(p.skins[s].name)).c_str(), p.skins[s].id == shown)) {
          st.stage->setSkin(g, p.skins[s].id);
        }
      }
      ImGui::EndCombo();
    }
  }
}

}  // namespace

void drawExportPanel(ViewerState& st) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 470), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Export")) {
    ImGui::End();
    return;
  }
  ImGui::InputText("##path", st.pathInput, sizeof st.pathInput);
  ImGui::SameLine();
  if (ImGui::Button("Open")) st.requestOpen = true;
  ImGui::SameLine();
  if (ImGui::Button("Reload")) st.requestReload = true;
  ImGui::TextDisabled("or drop a folder, .tbg or .hrt on the window");
  if (!st.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
    ImGui::TextWrapped("%s", st.error.c_str());
    ImGui::PopStyleColor();
  }
  if (!st.project) {
    ImGui::End();
    return;
  }
  if (!st.warnings.empty() && ImGui::CollapsingHeader("Warnings")) {
    for (const Diagnostic& d : st.warnings) ImGui::TextWrapped("%s", d.toString().c_str());
  }
  if (!st.stage || st.stage->clip() == kNoIndex) {
    ImGui::TextDisabled("the export has no stage clip");
    ImGui::End();
    return;
  }
  if (ImGui::CollapsingHeader("Stages", ImGuiTreeNodeFlags_DefaultOpen)) {
    clipList(st, ClipKind::Stage);
    float fade = static_cast<float>(st.crossfadeSeconds);
    if (ImGui::SliderFloat("crossfade", &fade, 0.0f, 2.0f, fade > 0 ? "%.2f s" : "off")) st.crossfadeSeconds = fade;
  }
  if (ImGui::CollapsingHeader("Props", ImGuiTreeNodeFlags_DefaultOpen)) {
    clipList(st, ClipKind::Props);
    propControls(st);
  }
  if (ImGui::CollapsingHeader("Resolution and skins", ImGuiTreeNodeFlags_DefaultOpen)) looksControls(st);
  if (ImGui::CollapsingHeader("Sound")) {
    bool muted = st.sound.muted();
    if (ImGui::Checkbox("mute", &muted)) st.sound.setMuted(muted);
    const Clip& c = st.project->clips[st.stage->clip()];
    for (Index s = c.sounds.first; s < c.sounds.end(); ++s) {
      const Sound& snd = st.project->sounds[s];
      ImGui::BulletText("%s at frame %g", text(st.project->str(snd.name)).c_str(), static_cast<double>(snd.time));
    }
    if (!st.sound.lastMessage().empty()) ImGui::TextWrapped("%s", st.sound.lastMessage().c_str());
  }
  ImGui::End();
}

void drawPlaybackPanel(ViewerState& st) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(10, display.y - 130), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(display.x - 360, 120), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Playback") || !st.stage || st.stage->clip() == kNoIndex) {
    ImGui::End();
    return;
  }
  Stage& s = *st.stage;
  if (ImGui::Button(s.playing() ? "Pause" : "Play")) s.setPlaying(!s.playing());
  ImGui::SameLine();
  if (ImGui::Button("|<")) s.seek(1);
  ImGui::SameLine();
  if (ImGui::Button("<")) s.step(-1);
  ImGui::SameLine();
  if (ImGui::Button(">")) s.step(1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) s.seek(s.length());
  ImGui::SameLine();
  static const char* kModes[] = {"once", "loop", "ping-pong", "reverse"};
  int mode = static_cast<int>(s.mode());
  ImGui::SetNextItemWidth(110);
  if (ImGui::Combo("mode", &mode, kModes, 4)) s.setMode(static_cast<LoopMode>(mode));
  ImGui::SameLine();
  float speed = static_cast<float>(s.speed());
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("speed", &speed, 0.0f, 4.0f, "%.2fx")) s.setSpeed(speed);
  ImGui::SameLine();
  float fps = static_cast<float>(s.frameRate());
  ImGui::SetNextItemWidth(90);
  if (ImGui::InputFloat("fps", &fps, 1.0f, 5.0f, "%.1f") && fps > 0 && fps <= 240) s.setFrameRate(fps);

  float frame = static_cast<float>(s.frame());
  ImGui::SetNextItemWidth(-1);
  char label[64];
  std::snprintf(label, sizeof label, "frame %.2f / %g", static_cast<double>(frame), s.length());
  if (ImGui::SliderFloat("##timeline", &frame, 1.0f, static_cast<float>(s.length()), label)) s.seek(frame);
  ImGui::End();
}

void drawViewPanel(ViewerState& st) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(10, display.y - 330), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 190), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("View")) {
    ImGui::End();
    return;
  }
  float zoom = static_cast<float>(st.zoom);
  if (ImGui::SliderFloat("zoom", &zoom, 0.05f, 20.0f, "%.2f", ImGuiSliderFlags_Logarithmic)) st.zoom = zoom;
  ImGui::SameLine();
  if (ImGui::Button("Fit")) st.requestFit = true;
  ImGui::ColorEdit3("background", st.background);
  ImGui::Checkbox("skeleton", &st.overlays.skeleton);
  ImGui::SameLine();
  ImGui::Checkbox("bones", &st.overlays.bones);
  ImGui::SameLine();
  ImGui::Checkbox("anchors", &st.overlays.anchors);
  ImGui::Checkbox("bounding box", &st.overlays.bounds);
  ImGui::SameLine();
  ImGui::Checkbox("draw order", &st.overlays.drawOrder);
  if (ImGui::Checkbox("GPU skinning", &st.gpuSkinning)) st.requestDrawSettings = true;
  ImGui::End();
}

}  // namespace hrt::viewer
