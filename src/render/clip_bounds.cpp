// The bounds of a whole clip: every whole frame evaluated and drawn.
#include <cmath>

#include "hrt/render.hpp"

namespace hrt {

Bounds clipBounds(const Project& project, Index clip, std::string_view resolution, const DrawSettings& settings) {
  Bounds all;
  if (clip >= project.clips.size()) return all;
  ClipPose pose(project, clip);
  pose.setResolution(resolution);
  DrawDataBuilder builder(pose, settings);
  DrawData data;
  const auto last = static_cast<int64_t>(std::ceil(std::max(1.0f, project.clips[clip].length)));
  for (int64_t f = 1; f <= last; ++f) {
    pose.evaluate(static_cast<double>(f));
    builder.build(pose, data);
    all.add(boundsOf(data));
  }
  return all;
}

}  // namespace hrt
