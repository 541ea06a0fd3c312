// Node inspector window (inspector.hpp).
#include "inspector.hpp"

#include <imgui.h>

#include <cstdio>
#include <string>

#include "model_names.hpp"

namespace hrt::viewer {

namespace {

constexpr const char* kChannelNames[kChannelCount] = {
    "x", "y", "z", "xyz", "velocity", "scale.x", "scale.y", "scale.xy", "rotation.z", "skew", "pivot",
    "rest.offset.x", "rest.offset.y", "rest.length", "rest.rotation", "deform.offset.x", "deform.offset.y",
    "deform.length", "deform.rotation", "opacity"};

void drawDetails(const ClipPose& pose, Index i) {
  const Project& p = pose.project();
  const SkeletonNode& n = p.nodes[pose.skeletonNodeOf(i)];
  const NodePose& np = pose.nodes()[i];
  ImGui::Text("%.*s (%s)%s", static_cast<int>(p.str(n.name).size()), p.str(n.name).data(), tools::nodeKindName(n.kind),
              n.inMatte ? ", in a matte" : "");
  ImGui::Text("world  a %.3f b %.3f c %.3f d %.3f", np.world.a, np.world.b, np.world.c, np.world.d);
  ImGui::Text("       tx %.2f ty %.2f   z %.3f   opacity %.3f", np.world.tx, np.world.ty, np.z, np.opacity);
  if (np.sprite != kNoIndex) {
    const std::string_view s = p.str(p.sprites[np.sprite].name);
    ImGui::Text("sprite %.*s%s", static_cast<int>(s.size()), s.data(), pose.isDeformed(i) ? " (deformed by bones)" : "");
  }
  if (ImGui::BeginTable("channels", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    ImGui::TableSetupColumn("channel");
    ImGui::TableSetupColumn("value at this frame");
    ImGui::TableHeadersRow();
    for (int c = 0; c < kChannelCount; ++c) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(kChannelNames[c]);
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.4f", pose.channelValue(i, static_cast<Channel>(c)));
    }
    ImGui::EndTable();
  }
}

}  // namespace

void drawInspector(const ClipPose& pose, Index& selected) {
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x - 340, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(330, 560), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Inspector")) {
    ImGui::End();
    return;
  }
  const Project& p = pose.project();
  ImGui::BeginChild("nodes", ImVec2(0, 220), true);
  for (Index i = 0; i < pose.nodes().size(); ++i) {
    const SkeletonNode& n = p.nodes[pose.skeletonNodeOf(i)];
    const std::string_view name = p.str(n.name);
    ImGui::Indent(static_cast<float>(n.depth) * 8.0f);
    ImGui::PushID(static_cast<int>(i));
    // Names are not terminated in the string table: a small copy per visible row.
    char label[128];
    std::snprintf(label, sizeof label, "%.*s%s", static_cast<int>(name.size() > 100 ? 100 : name.size()), name.data(),
                  pose.nodes()[i].sprite != kNoIndex ? " *" : "");
    if (ImGui::Selectable(label, selected == i)) selected = i;
    ImGui::PopID();
    ImGui::Unindent(static_cast<float>(n.depth) * 8.0f);
  }
  ImGui::EndChild();
  ImGui::TextDisabled("* shows a drawing at this frame");
  if (selected < pose.nodes().size()) drawDetails(pose, selected);
  ImGui::End();
}

}  // namespace hrt::viewer
