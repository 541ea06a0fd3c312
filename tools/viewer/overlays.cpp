// Stage overlays (overlays.hpp).
#include "overlays.hpp"

#include <imgui.h>

#include <cstdio>


namespace hrt::viewer {

namespace {

ImVec2 screen(const Affine& m, double x, double y) {
  const Vec2 p = apply(m, {x, y});
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

void drawSkeleton(const ClipPose& pose, const Affine& m, ImDrawList* dl) {
  const Project& p = pose.project();
  const Clip& c = p.clips[pose.clip()];
  for (Index play = 0; play < c.plays.count; ++play) {
    const Binding& b = p.bindings[p.plays[c.plays.first + play].binding];
    if (b.skeleton == kNoIndex) continue;
    const Skeleton& sk = p.skeletons[b.skeleton];
    const Index offset = pose.playNodeOffset(play);
    for (Index k = 0; k < sk.nodes.count; ++k) {
      const SkeletonNode& n = p.nodes[sk.nodes.first + k];
      if (n.inMatte) continue;
      // At the pivots, where Harmony shows a node (most pegs keep their origin at 0, 0).
      const Locator l = pose.locatorOf(offset + k);
      const ImVec2 at = screen(m, l.x, l.y);
      if (n.parent != kNoIndex) {
        const Locator pl = pose.locatorOf(offset + (n.parent - sk.nodes.first));
        dl->AddLine(screen(m, pl.x, pl.y), at, IM_COL32(80, 220, 255, 160), 1.0f);
      }
      dl->AddCircleFilled(at, 2.5f, IM_COL32(80, 220, 255, 220));
    }
  }
}

void drawBones(const ClipPose& pose, const Affine& m, ImDrawList* dl) {
  for (const BonePose& b : pose.bones()) {
    dl->AddLine(screen(m, b.restStart.tx, b.restStart.ty), screen(m, b.restEnd.tx, b.restEnd.ty),
                IM_COL32(160, 160, 160, 140), 1.0f);
    const ImVec2 s = screen(m, b.deformStart.tx, b.deformStart.ty), e = screen(m, b.deformEnd.tx, b.deformEnd.ty);
    dl->AddLine(s, e, IM_COL32(255, 150, 40, 230), 3.0f);
    dl->AddCircleFilled(s, 4.0f, IM_COL32(255, 150, 40, 230));
  }
}

void drawAnchors(const ClipPose& pose, const Affine& m, ImDrawList* dl) {
  const Project& p = pose.project();
  const Clip& c = p.clips[pose.clip()];
  for (Index a = c.anchors.first; a < c.anchors.end(); ++a) {
    const std::string_view name = p.str(p.anchors[a].node);
    const Locator l = pose.locator(name);
    if (!l.valid) continue;
    const ImVec2 at = screen(m, l.x, l.y);
    const ImU32 colour = IM_COL32(120, 255, 120, 255);
    dl->AddLine(ImVec2(at.x - 8, at.y), ImVec2(at.x + 8, at.y), colour, 2.0f);
    dl->AddLine(ImVec2(at.x, at.y - 8), ImVec2(at.x, at.y + 8), colour, 2.0f);
    dl->AddText(ImVec2(at.x + 6, at.y + 4), colour, name.data(), name.data() + name.size());
  }
}

void drawBounds(const DrawData& data, const Affine& m, ImDrawList* dl) {
  const Bounds b = boundsOf(data);
  if (b.empty()) return;
  const ImVec2 p0 = screen(m, b.x0, b.y1), p1 = screen(m, b.x1, b.y0);
  dl->AddRect(p0, p1, IM_COL32(255, 255, 0, 200), 0.0f, 0, 1.0f);
  char label[96];
  std::snprintf(label, sizeof label, "%.1f, %.1f to %.1f, %.1f", b.x0, b.y0, b.x1, b.y1);
  dl->AddText(ImVec2(p0.x, p0.y - 16), IM_COL32(255, 255, 0, 220), label);
}

void drawOrder(const ClipPose& pose, const Affine& m, ImDrawList* dl) {
  int k = 0;
  for (const DrawItem& d : pose.draws()) {
    char label[16];
    std::snprintf(label, sizeof label, "%d", k++);
    const ImVec2 at = screen(m, d.matrix.tx, d.matrix.ty);
    const ImVec2 size = ImGui::CalcTextSize(label);
    dl->AddRectFilled(ImVec2(at.x - 2, at.y - 1), ImVec2(at.x + size.x + 2, at.y + size.y + 1), IM_COL32(0, 0, 0, 170));
    dl->AddText(at, IM_COL32(255, 255, 255, 255), label);
  }
}

}  // namespace

void drawOverlays(const ClipPose& pose, const DrawData& data, const OverlayFlags& flags, const Affine& m,
                  Index selectedNode) {
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  if (flags.bounds) drawBounds(data, m, dl);
  if (flags.skeleton) drawSkeleton(pose, m, dl);
  if (flags.bones) drawBones(pose, m, dl);
  if (flags.anchors) drawAnchors(pose, m, dl);
  if (flags.drawOrder) drawOrder(pose, m, dl);
  if (selectedNode < pose.nodes().size()) {
    const Affine& w = pose.nodes()[selectedNode].world;
    const Locator l = pose.locatorOf(selectedNode);
    const ImVec2 at = screen(m, l.x, l.y);
    dl->AddCircle(at, 9.0f, IM_COL32(255, 60, 200, 255), 0, 2.0f);
    // The node's local axes: x red, y green, 40 world units long.
    dl->AddLine(at, screen(m, l.x + 40 * w.a, l.y + 40 * w.b), IM_COL32(255, 60, 60, 255), 2.0f);
    dl->AddLine(at, screen(m, l.x + 40 * w.c, l.y + 40 * w.d), IM_COL32(60, 255, 60, 255), 2.0f);
  }
}

}  // namespace hrt::viewer
