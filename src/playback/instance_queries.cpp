// Queries on an instance's current frame: bounds, collider shapes, picking (outline polygons:
// render/outline/).
#include <filesystem>

#include "hrt/playback.hpp"
#include "model/clip_data_cache.hpp"
#include "playback/instance_parts.hpp"

namespace hrt {

Bounds ClipInstance::bounds() { return boundsOf(drawData()); }

void ClipInstance::convexHull(std::vector<Vec2>& out) { hrt::convexHull(drawData(), out); }

bool ClipInstance::drawingAt(double x, double y, DrawingHit& hit) {
  const DrawnItem* item = itemAt(drawData(), x, y);
  if (!item) return false;
  hit = {item->poseIndex, item->node, item->prop};
  return true;
}

namespace {

// The file of one sound on disk, or "" (see soundFilePath).
std::string soundFile(const Project& project, Index sound) {
  std::error_code ec;
  if (project.origin.empty() || !std::filesystem::is_directory(project.origin, ec)) return {};
  // Loading and verifying keep sound paths inside the export; checked again because a path
  // that escapes would hand a game any file on the machine.
  const std::filesystem::path relative(std::string(project.str(project.sounds[sound].path)));
  if (relative.empty() || relative.has_root_path()) return {};
  for (const auto& part : relative) {
    if (part == "..") return {};
  }
  return (std::filesystem::path(project.origin) / relative).string();
}

}  // namespace

std::string_view soundFilePath(const Project& project, Index sound) {
  if (sound >= project.sounds.size()) return {};
  const auto table = project.clipData.get().get<std::vector<std::string>>(ClipPart::SoundPaths, 0, {}, [&] {
    auto paths = std::make_shared<std::vector<std::string>>();
    paths->reserve(project.sounds.size());
    for (Index s = 0; s < project.sounds.size(); ++s) paths->push_back(soundFile(project, s));
    return paths;
  });
  // The cache keeps the table as long as the project lives.
  return (*table)[sound];
}

}  // namespace hrt
