// Option parsing and automatic framing shared by hrt render and hrt-viewer (render_framing.hpp).
#include "render_framing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hrt::tools {

bool parseSize(const std::string& s, int32_t& w, int32_t& h) {
  return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0 && w <= 16384 && h <= 16384;
}

bool parseView(const std::string& s, Bounds& b) {
  return std::sscanf(s.c_str(), "%lf,%lf,%lf,%lf", &b.x0, &b.y0, &b.x1, &b.y1) == 4 && b.x1 > b.x0 &&
         b.y1 > b.y0 && std::isfinite(b.x0 + b.x1 + b.y0 + b.y1);
}

bool parseBackground(const std::string& s, uint8_t rgba[4]) {
  if (s == "transparent") {
    rgba[0] = rgba[1] = rgba[2] = rgba[3] = 0;
    return true;
  }
  unsigned r, g, b;
  if (s.size() != 7 || std::sscanf(s.c_str(), "#%02x%02x%02x", &r, &g, &b) != 3) return false;
  rgba[0] = static_cast<uint8_t>(r);
  rgba[1] = static_cast<uint8_t>(g);
  rgba[2] = static_cast<uint8_t>(b);
  rgba[3] = 255;
  return true;
}

std::string applySkins(const Project& project, ClipPose& pose, const std::vector<std::string>& skins) {
  const Clip& c = project.clips[pose.clip()];
  for (const std::string& s : skins) {
    const size_t eq = s.find('=');
    bool found = false;
    for (Index g = 0; eq != std::string::npos && g < c.groups.count; ++g) {
      if (project.str(project.groups[c.groups.first + g].name) != s.substr(0, eq)) continue;
      for (Index k = c.skins.first; k < c.skins.end(); ++k) {
        if (project.str(project.skins[k].name) == s.substr(eq + 1)) {
          pose.setSkin(g, project.skins[k].id);
          found = true;
        }
      }
    }
    if (!found) return s;
  }
  return {};
}

Framing frameClip(ClipPose& pose, DrawDataBuilder& builder, DrawData& scratch, const Bounds* givenView,
                  const int32_t* givenSize) {
  Framing f;
  const Clip& c = pose.project().clips[pose.clip()];
  if (givenView != nullptr) {
    f.view = *givenView;
  } else {
    for (double frame = 1; frame <= std::max<double>(1, c.length); frame += 1) {
      pose.evaluate(frame);
      builder.build(pose, scratch);
      f.view.add(boundsOf(scratch));
    }
    if (f.view.empty()) f.view = Bounds{-100, -100, 100, 100};
    const double margin = 0.05 * std::max(f.view.x1 - f.view.x0, f.view.y1 - f.view.y0);
    f.view = Bounds{f.view.x0 - margin, f.view.y0 - margin, f.view.x1 + margin, f.view.y1 + margin};
  }
  if (givenSize != nullptr) {
    f.width = givenSize[0];
    f.height = givenSize[1];
  } else {
    const double aspect = (f.view.y1 - f.view.y0) / (f.view.x1 - f.view.x0);
    f.width = std::max(aspect > 1 ? static_cast<int32_t>(std::lround(512 / aspect)) : 512, 1);
    f.height = std::max(aspect > 1 ? 512 : static_cast<int32_t>(std::lround(512 * aspect)), 1);
  }
  if (givenView == nullptr) {
    // Grow the box to the image's aspect so that drawings are not stretched.
    const double sx = (f.view.x1 - f.view.x0) / f.width, sy = (f.view.y1 - f.view.y0) / f.height;
    const double s = std::max(sx, sy);
    const double cx = (f.view.x0 + f.view.x1) / 2, cy = (f.view.y0 + f.view.y1) / 2;
    f.view = Bounds{cx - s * f.width / 2, cy - s * f.height / 2, cx + s * f.width / 2, cy + s * f.height / 2};
  }
  return f;
}

}  // namespace hrt::tools
