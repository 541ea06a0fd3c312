#include "report/pose_report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <unordered_set>

#include "hrt/deform.hpp"
#include "hrt/evaluate.hpp"
#include "hrt/render.hpp"
#include "report/json_writer.hpp"

namespace hrt::report {

std::vector<double> defaultFrames(double length) {
  std::vector<double> frames{0};
  const auto whole = static_cast<int>(std::floor(length));
  for (int f = 1; f <= whole; ++f) frames.push_back(f);
  for (int f = 1; f <= std::min(whole, 12); ++f) {
    frames.push_back(f + 0.25);
    frames.push_back(f + 0.5);
  }
  frames.push_back(length + 1);
  frames.push_back(length + 5);
  return frames;
}

Result<std::vector<double>> parseFrameList(const std::string& list) {
  std::vector<double> frames;
  size_t pos = 0;
  while (pos <= list.size()) {
    size_t comma = list.find(',', pos);
    if (comma == std::string::npos) comma = list.size();
    const std::string item = list.substr(pos, comma - pos);
    const size_t dots = item.find("..");
    auto bad = [&] { return makeError(ErrorCode::InvalidArgument, "--frames", 0, "'" + item + "' is not a frame or a range a..b"); };
    if (dots != std::string::npos) {
      long a = 0, b = 0;
      const std::string sa = item.substr(0, dots), sb = item.substr(dots + 2);
      auto ra = std::from_chars(sa.data(), sa.data() + sa.size(), a);
      auto rb = std::from_chars(sb.data(), sb.data() + sb.size(), b);
      if (ra.ec != std::errc{} || ra.ptr != sa.data() + sa.size() || rb.ec != std::errc{} ||
          rb.ptr != sb.data() + sb.size() || b < a || b - a > 1000000) {
        return bad();
      }
      for (long f = a; f <= b; ++f) frames.push_back(static_cast<double>(f));
    } else {
      // strtod reads the whole item or it is refused; it would also take leading spaces and
      // hexadecimal, which a frame list never means (the tools never set a locale: "C").
      char* end = nullptr;
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v) ||
          item.find_first_of(" \t\n\r\f\vxXpP") != std::string::npos) {
        return bad();
      }
      frames.push_back(v);
    }
    pos = comma + 1;
  }
  return frames;
}

namespace {

void matrix(JsonWriter& w, const Affine& m) {
  const double v[6] = {m.a, m.b, m.c, m.d, m.tx, m.ty};
  w.numbers(v, v + 6);
}

void point(JsonWriter& w, const Affine& m) {
  const double v[2] = {m.tx, m.ty};
  w.numbers(v, v + 2);
}

const char* maskName(MaskMode m) { return m == MaskMode::Cutter ? "cutter" : "inverseCutter"; }

}  // namespace

Result<std::string> poseReport(const Project& pr, Index clipIndex, const PoseReportOptions& options) {
  const Clip& clip = pr.clips[clipIndex];
  ClipPose pose(pr, clipIndex);
  if (Status s = pose.setResolution(options.resolution); !s) return makeError(s.error().code, "--resolution", 0, s.error().message);
  for (const auto& [groupName, skinName] : options.skins) {
    Index group = kNoIndex;
    for (Index g = 0; g < clip.groups.count; ++g) {
      if (pr.str(pr.groups[clip.groups.first + g].name) == groupName) group = g;
    }
    int32_t skin = kAllSkins - 1;
    for (Index s = 0; s < clip.skins.count; ++s) {
      if (pr.str(pr.skins[clip.skins.first + s].name) == skinName) skin = pr.skins[clip.skins.first + s].id;
    }
    if (group == kNoIndex) return makeError(ErrorCode::NotFound, "--skin", 0, "clip has no skin group '" + groupName + "'");
    if (skin == kAllSkins - 1) return makeError(ErrorCode::NotFound, "--skin", 0, "clip has no skin '" + skinName + "'");
    pose.setSkin(group, skin);
  }
  // Meshes come from the draw-data builder, so that they are the vertices a game draws (one
  // skinning path): each deformed draw is appended alone to `drawn`.
  const int32_t step = std::clamp(options.meshStep, kMinMeshStep, kMaxMeshStep);   // as the builder does
  DrawDataBuilder builder(pose, DrawSettings{step, Color{}, false});
  DrawData drawn;
  const std::vector<double> frames = options.frames.empty() ? defaultFrames(clip.length) : options.frames;
  const bool prefixed = clip.plays.count > 1;
  auto name = [&](Index poseIndex) {
    std::string n(pr.str(pr.nodes[pose.skeletonNodeOf(poseIndex)].name));
    if (!prefixed) return n;
    return std::string(pr.str(pr.plays[clip.plays.first + pose.playOfPose(poseIndex)].name)) + "/" + n;
  };

  // Names listed under "nodes" (first occurrence) and "locators" (normal children only).
  std::vector<Index> nodeList, locatorList;
  {
    std::unordered_set<std::string> seenNodes, seenLocators;
    for (Index i = 0; i < pose.nodes().size(); ++i) {
      const SkeletonNode& n = pr.nodes[pose.skeletonNodeOf(i)];
      if (seenNodes.insert(name(i)).second) nodeList.push_back(i);
      if (!n.inMatte && seenLocators.insert(std::string(pr.str(n.name))).second) locatorList.push_back(i);
    }
  }

  JsonWriter w;
  w.raw("{");
  w.key("export");
  w.string(options.exportName);
  w.raw(",");
  w.key("clip");
  w.string(pr.str(clip.name));
  w.raw(",");
  w.key("kind");
  w.string(clip.kind == ClipKind::Props ? "props" : "stage");
  w.raw(",");
  w.key("resolution");
  const Index firstSheet = clip.plays.count ? pose.sheetOfPlay(0) : kNoIndex;
  if (firstSheet == kNoIndex) {
    w.raw("null");
  } else {
    w.string(pr.str(pr.sheets[firstSheet].resolution));
  }
  w.raw(",");
  w.key("length");
  w.number(clip.length);
  w.raw(",");
  w.key("frames");
  w.raw("[\n");
  for (size_t fi = 0; fi < frames.size(); ++fi) {
    pose.evaluate(frames[fi]);
    if (fi) w.raw(",\n");
    w.raw("{");
    w.key("frame");
    w.number(frames[fi]);
    w.raw(",");
    w.key("draws");
    w.raw("[");
    for (size_t di = 0; di < pose.draws().size(); ++di) {
      const DrawItem& d = pose.draws()[di];
      if (di) w.raw(",");
      w.raw("\n {");
      w.key("play");
      w.string(pr.str(pr.plays[clip.plays.first + d.play].name));
      w.raw(",");
      w.key("node");
      w.string(pr.str(pr.nodes[d.node].name));
      w.raw(",");
      w.key("sprite");
      w.string(pr.str(pr.sprites[d.sprite].name));
      w.raw(",");
      w.key("w");
      w.number(pr.sprites[d.sprite].w);
      w.raw(",");
      w.key("h");
      w.number(pr.sprites[d.sprite].h);
      w.raw(",");
      w.key("z");
      w.number(d.z);
      w.raw(",");
      w.key("opacity");
      w.number(d.opacity);
      w.raw(",");
      w.key("matrix");
      matrix(w, d.matrix);
      w.raw(",");
      w.key("mask");
      if (d.mask == MaskMode::None) {
        w.raw("null");
      } else {
        w.raw("{");
        w.key("mode");
        w.string(maskName(d.mask));
        w.raw(",");
        w.key("matteNode");
        w.string(pr.str(pr.nodes[d.matteNode].name));
        w.raw(",");
        w.key("matteSprite");
        w.string(pr.str(pr.sprites[d.matteSprite].name));
        w.raw(",");
        w.key("matteMatrix");
        matrix(w, d.matteMatrix);
        w.raw("}");
      }
      w.raw(",");
      w.key("mesh");
      const Sprite& s = pr.sprites[d.sprite];
      const MeshGrid grid = meshGrid(s.w, s.h, step);
      if (d.bones.count != 0) {
        drawn.clear();
        builder.append(pose, di, 1, drawn);
      }
      // A deformed draw the builder could not draw (no triangles) has no mesh, as in a game.
      if (d.bones.count == 0 || drawn.positions.size() != static_cast<size_t>(grid.cols) * static_cast<size_t>(grid.rows)) {
        w.raw("null");
      } else {
        w.raw("{");
        w.key("step");
        w.number(step);
        w.raw(",");
        w.key("cols");
        w.number(grid.cols);
        w.raw(",");
        w.key("rows");
        w.number(grid.rows);
        w.raw(",");
        w.key("xy");
        w.raw("[");
        for (size_t k = 0; k < drawn.positions.size(); ++k) {
          if (k) w.raw(",");
          w.number(drawn.positions[k].x);
          w.raw(",");
          w.number(drawn.positions[k].y);
        }
        w.raw("]}");
      }
      w.raw("}");
    }
    w.raw("],\n");
    w.key("nodes");
    w.raw("{");
    for (size_t k = 0; k < nodeList.size(); ++k) {
      const Index i = nodeList[k];
      if (k) w.raw(",");
      w.key(name(i));
      w.raw("{");
      w.key("world");
      matrix(w, pose.nodes()[i].world);
      w.raw(",");
      w.key("z");
      w.number(pose.nodes()[i].z);
      w.raw("}");
    }
    w.raw("},\n");
    w.key("bones");
    w.raw("[");
    for (size_t k = 0; k < pose.bones().size(); ++k) {
      const BonePose& b = pose.bones()[k];
      if (k) w.raw(",");
      w.raw("{");
      w.key("node");
      std::string n(pr.str(pr.nodes[b.node].name));
      if (prefixed) n = std::string(pr.str(pr.plays[clip.plays.first + b.play].name)) + "/" + n;
      w.string(n);
      w.raw(",");
      w.key("restStart");
      point(w, b.restStart);
      w.raw(",");
      w.key("restEnd");
      point(w, b.restEnd);
      w.raw(",");
      w.key("deformStart");
      point(w, b.deformStart);
      w.raw(",");
      w.key("deformEnd");
      point(w, b.deformEnd);
      w.raw("}");
    }
    w.raw("],\n");
    w.key("locators");
    w.raw("{");
    for (size_t k = 0; k < locatorList.size(); ++k) {
      const Index i = locatorList[k];
      if (k) w.raw(",");
      w.key(pr.str(pr.nodes[pose.skeletonNodeOf(i)].name));
      const Locator l = pose.locatorOf(i);
      if (!l.valid) {
        w.raw("null");
        continue;
      }
      w.raw("{");
      w.key("position");
      const double p[3] = {l.x, l.y, l.z};
      w.numbers(p, p + 3);
      w.raw(",");
      w.key("rotationDeg");
      w.number(l.rotationDegrees);
      w.raw(",");
      w.key("scale");
      const double s[2] = {l.scaleX, l.scaleY};
      w.numbers(s, s + 2);
      w.raw("}");
    }
    w.raw("}}");
  }
  w.raw("]}\n");
  return std::move(w.out());
}

}  // namespace hrt::report
