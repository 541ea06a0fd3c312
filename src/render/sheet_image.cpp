#include "render/sheet_image.hpp"

#include <filesystem>
#include <string>

#include "binary/file_reader.hpp"
#include "model/relative_path.hpp"

namespace hrt::render {

Result<image::Image> sheetImage(const Project& project, Index sheet, const LoadLimits& limits) {
  const Sheet& s = project.sheets[sheet];
  const std::string name(project.str(s.filename));
  if (s.image.count) {
    const std::string_view png(reinterpret_cast<const char*>(project.imageBytes.data() + s.image.first), s.image.count);
    return image::decodePng(png, name, limits);
  }
  std::error_code ec;
  const bool folder = !project.origin.empty() && std::filesystem::is_directory(project.origin, ec);
  const std::optional<std::string> relative = model::normalizeRelativePath(name);
  if (s.packed || !folder || !relative || relative->empty()) {
    return makeError(ErrorCode::Unsupported, name, 0, std::string(s.packed ? "a sheet packed from loose sprites" : "a sheet inside an archive") +
                                  " has no image the runtime can read: open the project with the importer "
                                  "(hrt::loadSheetPixels, libhrt_import) or convert it with --embed-textures");
  }
  const std::string path = (std::filesystem::path(project.origin) / *relative).string();
  Result<std::string> bytes = binary::readFileBytes(path, name, limits.maxFileBytes);
  if (!bytes) return bytes.error();
  return image::decodePng(*bytes, name, limits);
}

}  // namespace hrt::render
